// test_a11y_mirror.cpp: the accessible mirror's data (ui/a11y/mirror_model.h), from the whole
// window drawn offscreen: every number the command window drew is an item with its drawn text,
// its value and range; the actions are the table's; diff() reports exactly what changed; a
// typed value is set or refused with one message naming the field and the legal range. And the
// portrait layout (ui/layout.h): at a phone's and a tablet's size the views and the code stack,
// none overlapping, the code fitting across.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/state/params.h"
#include "ui/a11y/mirror_model.h"
#include "ui/edit.h"
#include "ui/layout.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

ui::Mirror mirror_of(UiHarness &ui) {
    ui::Mirror m;
    m.items = ui::code_items(ui.app().command_window().hits(), ui.app().active().editor);
    const ui::ActionContext c = ui.app().action_context();
    for (ui::MirrorItem &it : ui::action_items(c))
        m.items.push_back(std::move(it));
    m.text.status = ui.app().status();
    return m;
}

const ui::MirrorItem *item(const ui::Mirror &m, const std::string &key) {
    for (const ui::MirrorItem &it : m.items)
        if (it.key == key)
            return &it;
    return nullptr;
}

} // namespace

TEST(A11yMirror, NamesEveryParameterInWords) {
    EXPECT_EQ(ui::param_words(*find_param("lights[0].position"), 0), "light 0 position, x");
    EXPECT_EQ(ui::param_words(*find_param("lights[3].spot_cutoff"), 0), "light 3 spot cutoff");
    EXPECT_EQ(ui::param_words(*find_param("material.front.diffuse"), 1),
              "front material diffuse, green");
    EXPECT_EQ(ui::param_words(*find_param("light_model.ambient"), 3), "light model ambient, alpha");
    EXPECT_EQ(ui::param_words(*find_param("light_model.two_side"), 0), "light model two side");
    EXPECT_EQ(ui::param_words(*find_param("camera.eye"), 2), "camera eye, z");
    // Every row has words of its own: no two parameters (or components) sound the same.
    std::set<std::string> seen;
    for (const ParamDesc &p : param_table())
        for (int k = 0; k < std::max(1, p.count); ++k) {
            const std::string w = ui::param_words(p, k);
            EXPECT_TRUE(seen.insert(w).second) << w << " twice (" << p.path << ")";
            EXPECT_EQ(w.find_first_of("[]._"), std::string::npos) << w;
        }
}

TEST(A11yMirror, HoldsEveryDrawnNumberWithItsTextValueAndRange) {
    UiHarness ui(1280, 800);
    const ui::Mirror m = mirror_of(ui);
    int numbers = 0;
    for (const ui::SpanHit &h : ui.app().command_window().hits()) {
        const ParamDesc *p = find_param(h.param_path);
        if (!p)
            continue;
        const ui::MirrorItem *it = item(m, h.param_path + "#" + std::to_string(h.component));
        ASSERT_TRUE(it) << h.param_path;
        EXPECT_EQ(it->text, h.text);
        EXPECT_FLOAT_EQ(it->value, ui::param_value(ui.scene(), *p, h.component));
        EXPECT_EQ(it->min, p->min);
        EXPECT_EQ(it->max, p->max);
        EXPECT_EQ(it->step, p->step);
        numbers += it->role == ui::MirrorRole::Number;
    }
    EXPECT_GE(numbers, 20); // the Material page's light and material numbers
    const ui::MirrorItem *kd = item(m, "material.front.diffuse#0");
    ASSERT_TRUE(kd);
    EXPECT_EQ(kd->name, "front material diffuse, red");
    EXPECT_EQ(kd->group, "Code");
}

TEST(A11yMirror, ActionsAreTheTablesRowsWithTheirState) {
    UiHarness ui(1280, 800);
    ui::Mirror m = mirror_of(ui);
    const ui::MirrorItem *undo =
        item(m, "action:" + std::to_string(static_cast<int>(ui::Key::Undo)));
    ASSERT_TRUE(undo);
    EXPECT_EQ(undo->role, ui::MirrorRole::Button);
    EXPECT_EQ(undo->group, "Edit");
    EXPECT_EQ(undo->text, "Ctrl+Z");
    EXPECT_TRUE(undo->disabled); // nothing to undo yet
    // The command window's own walk and Quit are not buttons; every other row of this tutor is.
    EXPECT_FALSE(item(m, "action:" + std::to_string(static_cast<int>(ui::Key::StepUp))));
    EXPECT_FALSE(item(m, "action:" + std::to_string(static_cast<int>(ui::Key::Quit))));
    EXPECT_TRUE(item(m, "action:" + std::to_string(static_cast<int>(ui::Key::LessonCheck))));
    const ui::MirrorItem *flat =
        item(m, "action:" + std::to_string(static_cast<int>(ui::Key::Flat)));
    ASSERT_TRUE(flat);
    EXPECT_TRUE(flat->checkable);
    EXPECT_FALSE(flat->checked);

    // A step up by the keyboard path: one item changes (the number), Undo becomes possible.
    const ui::Mirror before = m;
    ASSERT_TRUE(ui.app().command_window().focus_key("material.front.diffuse#0"));
    ui.app().command_window().step_focused(ui.app().active().editor, 1);
    ui.frames(2);
    m = mirror_of(ui);
    const ui::MirrorDiff d = ui::diff(before, m);
    EXPECT_FALSE(d.structure);
    std::set<std::string> changed;
    for (size_t i : d.changed)
        changed.insert(m.items[i].key);
    EXPECT_TRUE(changed.count("material.front.diffuse#0"));
    EXPECT_TRUE(changed.count("action:" + std::to_string(static_cast<int>(ui::Key::Undo))));
    EXPECT_LE(changed.size(), 4u) << "only what changed";
    EXPECT_NEAR(item(m, "material.front.diffuse#0")->value,
                item(before, "material.front.diffuse#0")->value + 0.005f, 1e-5);
    EXPECT_TRUE(ui::diff(m, m).empty());
    // Another page: the items are others.
    ui.app().set_page(ui::Page::LightModel);
    ui.frames(3);
    EXPECT_TRUE(ui::diff(m, mirror_of(ui)).structure);
}

TEST(A11yMirror, ATypedValueIsSetOrRefusedWithTheFieldAndItsRange) {
    UiHarness ui(1280, 800);
    ui::CommandWindow &cw = ui.app().command_window();
    Editor &ed = ui.app().active().editor;
    const ParamDesc &shininess = *find_param("material.front.shininess");
    const size_t depth = ed.undo_depth();
    EXPECT_TRUE(cw.type_value(ed, shininess, 0, " 64 "));
    EXPECT_EQ(ui.scene().front.shininess, 64);
    EXPECT_EQ(ed.undo_depth(), depth + 1);
    EXPECT_TRUE(cw.type_value(ed, shininess, 0, "500")); // clamped, as a drag is
    EXPECT_EQ(ui.scene().front.shininess, 128);
    EXPECT_FALSE(cw.type_value(ed, shininess, 0, "6x"));
    EXPECT_EQ(cw.error(), "'6x' is not a number for material.front.shininess; legal: [0, 128]");
    EXPECT_EQ(ui.scene().front.shininess, 128);
    EXPECT_EQ(ed.undo_depth(), depth + 2);
}

TEST(A11yMirror, DescribesWhatTheCanvasShows) {
    ui::Shown s;
    s.tutor = Tutor::LightPosition;
    s.page = "Position";
    s.model = "teapot";
    s.lights_on = {0, 2};
    EXPECT_EQ(ui::describe_canvas(s).substr(0, 44), "The lightposition tutor, Position page: the ");
    EXPECT_NE(ui::describe_canvas(s).find("Lights on: GL_LIGHT0, GL_LIGHT2."), std::string::npos);
    s.lesson = "Lecture 11";
    s.step = 5;
    s.steps = 23;
    s.step_title = "Shininess";
    s.exercise = true;
    s.score = "difference 3.1/255, passes at 3.0";
    const std::string t = ui::describe_canvas(s);
    EXPECT_NE(t.find("Lesson Lecture 11, step 5 of 23: Shininess."), std::string::npos) << t;
    EXPECT_NE(t.find("Score: difference 3.1/255, passes at 3.0."), std::string::npos) << t;
}

TEST(PortraitLayout, StacksTheViewsAndTheCodeAtAPhonesAndATabletsSize) {
    for (const auto &[w, h] : {std::pair{412.0f, 915.0f}, std::pair{820.0f, 1180.0f}}) {
        ui::LayoutInput in;
        in.width = w;
        in.height = h;
        in.menu_height = 20;
        in.code_width = 520;
        in.code_height = 360;
        in.chrome_width = 30;
        in.chrome_height = 90;
        const ui::Layout l = ui::compute_layout(in);
        EXPECT_TRUE(l.stacked) << w << "x" << h;
        for (const ui::Rect *r : {&l.screen, &l.world, &l.command}) {
            EXPECT_EQ(r->x, 0);
            EXPECT_EQ(r->w, w);
        }
        EXPECT_EQ(l.world.y, l.screen.y + l.screen.h);
        EXPECT_EQ(l.command.y, l.world.y + l.world.h);
        EXPECT_EQ(l.command.y + l.command.h, h);
        EXPECT_LE(in.code_width * l.code_scale + in.chrome_width, w) << "the code fits across";
    }
    // A landscape window keeps the classic arrangement.
    ui::LayoutInput wide;
    EXPECT_FALSE(ui::compute_layout(wide).stacked);
}
