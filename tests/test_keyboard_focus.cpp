// test_keyboard_focus.cpp: the command window from the keyboard alone, drawn offscreen (ImGui
// over OSMesa, tests/ui_harness.h) and driven through the keys' entry point (TutorApp::key, as
// the platform calls it for Tab, Shift+Tab, the arrows, Enter, Space and Esc): Tab walks the
// numbers, switches and swatches in reading order; Up and Down step the focused number by its
// step (Shift: a tenth, Ctrl: ten steps), clamped, one undo step per press; Space toggles;
// Enter types; a locked number refuses and says why; the help line is the focused number's;
// Esc leaves the focus before it closes anything; and the focus ring is drawn, at least 3:1
// against the code's background in both themes. Screenshots go to keyboard-shots/ in the
// build directory, to be looked at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/lessons/lesson.h"
#include "core/state/params.h"
#include "test_lesson_data.h"
#include "ui/edit.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

using Target = ui::CommandWindow::FocusTarget;

nlohmann::json layout(UiHarness& ui) { return nlohmann::json::parse(ui.app().layout_json()); }

void press(UiHarness& ui, ui::Key k) {
    ui.app().key(k);
    ui.frames(2);
}

// Tab until the focus is on `key` ("material.front.shininess#0"); fails after a whole round.
void focus_on(UiHarness& ui, const std::string& key) {
    const size_t n = ui.app().command_window().focus_targets().size();
    for (size_t i = 0; i <= n; ++i) {
        const Target* f = ui.app().command_window().focused();
        if (f && f->key == key) return;
        press(ui, ui::Key::FocusNext);
    }
    FAIL() << "Tab never reached " << key;
}

// Tab until the focus is on a target of this kind.
const Target& focus_kind(UiHarness& ui, ui::FocusKind kind) {
    const size_t n = ui.app().command_window().focus_targets().size();
    for (size_t i = 0; i <= n; ++i) {
        press(ui, ui::Key::FocusNext);
        if (ui.app().command_window().focus_kind() == kind) return *ui.app().command_window().focused();
    }
    throw std::runtime_error("Tab never reached a target of that kind");
}

float value(UiHarness& ui, const std::string& path, int k) { return ui::param_value(ui.scene(), *find_param(path), k); }

double channel(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double luminance(unsigned c) {
    const double r = (c >> IM_COL32_R_SHIFT & 0xff) / 255.0, g = (c >> IM_COL32_G_SHIFT & 0xff) / 255.0,
                 b = (c >> IM_COL32_B_SHIFT & 0xff) / 255.0;
    return 0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b);
}
double contrast(unsigned a, unsigned b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

// Pixels within 24 (sum of channels) of colour `c`, in the band around `r` where the ring lies.
int ring_pixels(const Image& img, const ui::Rect& r, unsigned c) {
    const int cr = c >> IM_COL32_R_SHIFT & 0xff, cg = c >> IM_COL32_G_SHIFT & 0xff, cb = c >> IM_COL32_B_SHIFT & 0xff;
    int n = 0;
    for (int y = static_cast<int>(r.y) - 6; y <= static_cast<int>(r.y + r.h) + 6; ++y)
        for (int x = static_cast<int>(r.x) - 6; x <= static_cast<int>(r.x + r.w) + 6; ++x) {
            if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
            const bool inside = x > r.x + 1 && x < r.x + r.w - 1 && y > r.y + 1 && y < r.y + r.h - 1;
            if (inside) continue;  // the number's own glyphs
            const uint8_t* p = img.at(x, y);
            n += std::abs(p[0] - cr) + std::abs(p[1] - cg) + std::abs(p[2] - cb) <= 24;
        }
    return n;
}

void shot(UiHarness& ui, const std::string& name) {
    const std::string dir = std::string(GLTUTOR_BINARY_DIR) + "/keyboard-shots";
    std::filesystem::create_directories(dir);
    write_png(dir + "/" + name + ".png", ui.pixels());
}

}  // namespace

TEST(KeyboardFocus, TabWalksTheCodeInReadingOrderAndShiftTabGoesBack) {
    UiHarness ui(1280, 800);
    EXPECT_FALSE(ui.app().command_window().has_focus());
    EXPECT_TRUE(layout(ui)["focus"].is_null());
    const std::vector<Target> targets = ui.app().command_window().focus_targets();
    // Every number that names a parameter, and a swatch per colour declaration.
    size_t numbers = 0, swatches = 0;
    for (const ui::SpanHit& h : ui.app().command_window().hits()) numbers += !h.param_path.empty();
    for (const Target& t : targets) swatches += t.kind == ui::FocusKind::Swatch;
    EXPECT_EQ(targets.size(), numbers + swatches);
    EXPECT_GE(swatches, 4u) << "the light's and the material's colours";
    // Reading order: down the lines, along each; a swatch ends its line.
    for (size_t i = 1; i < targets.size(); ++i) {
        const ui::Rect &a = targets[i - 1].rect, &b = targets[i].rect;
        if (std::abs(a.y - b.y) < 1)
            EXPECT_LT(a.x, b.x) << targets[i].key;
        else
            EXPECT_LT(a.y, b.y) << targets[i].key;
    }
    for (size_t i = 0; i < targets.size(); ++i) {
        press(ui, ui::Key::FocusNext);
        const Target* f = ui.app().command_window().focused();
        ASSERT_TRUE(f);
        EXPECT_EQ(f->key, targets[i].key) << "Tab " << i + 1;
        const nlohmann::json j = layout(ui)["focus"];
        EXPECT_EQ(j["path"], targets[i].path);
        EXPECT_EQ(j["component"], targets[i].component);
    }
    press(ui, ui::Key::FocusNext);  // past the last: the first again
    EXPECT_EQ(ui.app().command_window().focused()->key, targets.front().key);
    press(ui, ui::Key::FocusPrev);  // and back round to the last
    EXPECT_EQ(ui.app().command_window().focused()->key, targets.back().key);
    press(ui, ui::Key::FocusPrev);
    EXPECT_EQ(ui.app().command_window().focused()->key, targets[targets.size() - 2].key);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 0u) << "moving the focus edits nothing";
}

TEST(KeyboardFocus, UpAndDownStepTheFocusedNumberByItsStepOnePressOneUndoStep) {
    UiHarness ui(1280, 800);
    const ParamDesc& p = *find_param("material.front.shininess");
    focus_on(ui, "material.front.shininess#0");
    const Scene start = ui.scene();
    const float v0 = start.front.shininess;
    struct Press {
        ui::Key key;
        float steps;
    };
    float expected = v0;
    size_t depth = 0;
    for (const Press& k : {Press{ui::Key::StepUp, 1}, Press{ui::Key::StepUp, 1}, Press{ui::Key::StepDown, -1},
                           Press{ui::Key::StepUpFine, 0.1f}, Press{ui::Key::StepDownFine, -0.1f},
                           Press{ui::Key::StepUpTen, 10}, Press{ui::Key::StepDownTen, -10}, Press{ui::Key::StepUpTen, 10}}) {
        press(ui, k.key);
        expected += k.steps * p.step;
        EXPECT_NEAR(ui.scene().front.shininess, expected, 1e-4f);
        EXPECT_EQ(ui.app().active().editor.undo_depth(), ++depth) << "one press, one undo step";
        // Exactly the focused number changed.
        Scene s = start;
        s.front.shininess = ui.scene().front.shininess;
        EXPECT_EQ(ui.scene(), s);
    }
    // Each undo takes back one press.
    for (size_t i = depth; i > 0; --i) press(ui, ui::Key::Undo);
    EXPECT_EQ(ui.scene(), start);
    // Clamped to the parameter's range, as a drag is.
    Editor& ed = ui.app().active().editor;
    ed.set(p, 0, p.max - p.step);
    ui.frames(2);
    press(ui, ui::Key::StepUpTen);
    EXPECT_FLOAT_EQ(ui.scene().front.shininess, p.max);
    press(ui, ui::Key::StepUp);
    EXPECT_FLOAT_EQ(ui.scene().front.shininess, p.max);
    // The code shows it: the span's text is the new value.
    EXPECT_EQ(std::stof(ui.span("material.front.shininess", 0).text), p.max);
}

TEST(KeyboardFocus, SpaceTogglesASwitchAndEnterTypesANumber) {
    UiHarness ui(1280, 800);
    press(ui, ui::Key::L);  // the light model page: GL_TRUE / GL_FALSE
    const Target sw = focus_kind(ui, ui::FocusKind::Toggle);
    const float before = value(ui, sw.path, sw.component);
    press(ui, ui::Key::Toggle);
    EXPECT_FLOAT_EQ(value(ui, sw.path, sw.component), 1 - before) << sw.key;
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 1u);
    press(ui, ui::Key::StepUp);  // Up moves a switch too
    EXPECT_FLOAT_EQ(value(ui, sw.path, sw.component), before);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 2u);
    // Enter on a number: the field a double-click opens, then Enter sets it.
    const Target num = focus_kind(ui, ui::FocusKind::Number);
    press(ui, ui::Key::TypeValue);
    ASSERT_TRUE(ui.app().command_window().typing());
    ui.frames(2);
    EXPECT_TRUE(layout(ui)["text_input"]) << "the field has the keyboard";
    press(ui, ui::Key::StepUp);  // keys are the field's text now: no step
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 2u);
    ui.type("0.25");
    ui.key(kEnterKey);
    ui.frames(2);
    EXPECT_FALSE(ui.app().command_window().typing());
    EXPECT_FLOAT_EQ(value(ui, num.path, num.component), find_param(num.path)->clamp(0.25f)) << num.key;
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 3u);
    ASSERT_TRUE(ui.app().command_window().focused()) << "the focus stays on the number typed";
    EXPECT_EQ(ui.app().command_window().focused()->key, num.key);
}

TEST(KeyboardFocus, SpaceOrEnterOnASwatchOpensItsPicker) {
    UiHarness ui(1280, 800);
    const Target sw = focus_kind(ui, ui::FocusKind::Swatch);
    press(ui, ui::Key::StepUp);  // a swatch has no step
    EXPECT_EQ(ui.app().active().editor.undo_depth(), 0u);
    press(ui, ui::Key::Toggle);
    EXPECT_TRUE(ui.app().command_window().picking_colour()) << sw.key;
    shot(ui, "swatch_picker");
}

TEST(KeyboardFocus, ALockedNumberRefusesAndSaysWhy) {
    ui::AppOptions o;
    o.lesson = LessonOpen{parse_lesson(kTestLesson, "test-lesson.json"), 2};  // only the diffuse colour is free
    UiHarness ui(1280, 800, o);
    focus_on(ui, "material.front.ambient#0");
    const Scene before = ui.scene();
    EXPECT_NE(ui.app().command_window().help().find("locked in this exercise"), std::string::npos)
        << "the help line says why before a key is pressed: " << ui.app().command_window().help();
    for (ui::Key k : {ui::Key::StepUp, ui::Key::StepDownTen, ui::Key::TypeValue}) {
        press(ui, k);
        EXPECT_EQ(ui.scene(), before);
        EXPECT_FALSE(ui.app().command_window().typing());
        const std::string why = ui.app().command_window().error();
        EXPECT_NE(why.find("locked in this exercise"), std::string::npos) << why;
        EXPECT_NE(why.find("material.front.ambient"), std::string::npos) << why;
    }
    // The free colour does step.
    focus_on(ui, "material.front.diffuse#0");
    press(ui, ui::Key::StepUp);
    EXPECT_NEAR(ui.scene().front.diffuse[0], before.front.diffuse[0] + find_param("material.front.diffuse")->step, 1e-5f);
}

TEST(KeyboardFocus, TheHelpLineIsTheFocusedNumbersHelp) {
    UiHarness ui(1280, 800);
    ui.move(ImVec2(2, 790));  // the mouse over nothing: its help would win
    focus_on(ui, "material.front.shininess#0");
    const std::string help = layout(ui)["help"];
    EXPECT_EQ(help.rfind(find_param("material.front.shininess")->help, 0), 0u) << help;
    EXPECT_NE(help.find("Legal: [0, 128]"), std::string::npos) << help;
}

TEST(KeyboardFocus, EscLeavesTheFocusFirstAndLettersStillWork) {
    UiHarness ui(1280, 800);
    press(ui, ui::Key::Help);
    press(ui, ui::Key::FocusNext);
    ASSERT_TRUE(ui.app().command_window().has_focus());
    press(ui, ui::Key::Escape);
    EXPECT_FALSE(ui.app().command_window().has_focus()) << "Esc leaves the focus first";
    EXPECT_TRUE(ui.app().shortcuts().open) << "and closes nothing yet";
    press(ui, ui::Key::Escape);
    EXPECT_FALSE(ui.app().shortcuts().open);
    EXPECT_FALSE(ui.app().take_requests().quit);
    // Without a focus the arrows, Enter and Space do nothing to the code...
    const Scene s = ui.scene();
    for (ui::Key k : {ui::Key::StepUp, ui::Key::StepDownTen, ui::Key::Toggle, ui::Key::TypeValue}) press(ui, k);
    EXPECT_EQ(ui.scene(), s);
    EXPECT_FALSE(ui.app().command_window().typing());
    // ... and the letters are shortcuts, focus or not: l changes the page (and the code, whose
    // focus goes with it).
    press(ui, ui::Key::FocusNext);
    press(ui, ui::Key::L);
    EXPECT_EQ(ui.app().active().page, ui::Page::LightModel);
    EXPECT_FALSE(ui.app().command_window().has_focus());
    press(ui, ui::Key::Escape);
    EXPECT_TRUE(ui.app().take_requests().quit) << "with nothing open, Esc quits as before";
}

TEST(KeyboardFocus, AClickElsewhereTakesTheFocusAway) {
    UiHarness ui(1280, 800);
    press(ui, ui::Key::FocusNext);
    ASSERT_TRUE(ui.app().command_window().has_focus());
    const ui::Rect& w = ui.app().layout().world;
    ui.click(ImVec2(w.x + w.w / 2, w.y + w.h / 2));
    ui.frames(2);
    EXPECT_FALSE(ui.app().command_window().has_focus());
}

// A drag of a number in the code is the code's own: the focus stays where Tab put it, and Up
// steps that number afterwards (a press used to be taken for a click elsewhere).
TEST(KeyboardFocus, ADragOfANumberInTheCodeKeepsTheFocus) {
    UiHarness ui(1280, 800);
    ui.frames(3);
    focus_on(ui, "material.front.shininess#0");
    ImVec2 at(0, 0);
    for (const auto& h : ui.app().command_window().hits())
        if (h.param_path == "lights[0].position" && h.component == 0) at = ImVec2(h.rect.x + h.rect.w / 2, h.rect.y + h.rect.h / 2);
    ASSERT_GT(at.x, 0);
    const float x0 = value(ui, "lights[0].position", 0);
    ui.drag(at, 30, 0);
    ui.frames(2);
    EXPECT_NE(value(ui, "lights[0].position", 0), x0);  // the drag took
    const ui::CommandWindow::FocusTarget* f = ui.app().command_window().focused();
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->key, "material.front.shininess#0");
    const float shine = value(ui, "material.front.shininess", 0);
    press(ui, ui::Key::StepUp);
    EXPECT_GT(value(ui, "material.front.shininess", 0), shine);
}

TEST(KeyboardFocus, TheRingIsDrawnAndContrastsInBothThemes) {
    for (const bool lecture : {false, true}) {
        const ui::CodePalette pal = ui::code_palette(lecture);
        const unsigned ring = ui::focus_ring_colour(pal);
        EXPECT_GE(contrast(ring, pal.background), 3.0) << (lecture ? "lecture" : "desk");
        ui::AppOptions o;
        o.lecture = lecture;
        UiHarness ui(1280, 800, o);
        ui.frames(3);
        focus_on(ui, "material.front.shininess#0");
        press(ui, ui::Key::FocusNext);
        press(ui, ui::Key::FocusPrev);  // the same number again, drawn now with the mouse away
        ui.move(ImVec2(2, 790));
        ui.frames(2);
        const ui::Rect r = ui.app().command_window().focused()->rect;
        const Image with = ui.pixels();
        shot(ui, lecture ? "focus_ring_lecture" : "focus_ring_desk");
        press(ui, ui::Key::Escape);
        const Image without = ui.pixels();
        const int ring_px = ring_pixels(with, r, ring) - ring_pixels(without, r, ring);
        // Half the perimeter at least, in pixels of the ring's own colour (its antialiased edges
        // are not counted).
        EXPECT_GT(ring_px, static_cast<int>(r.w + r.h)) << (lecture ? "lecture" : "desk");
    }
}

// Past the code's last number Tab goes into the open panels, where ImGui's own keyboard
// navigation walks the buttons (Space presses one), and on round to the code again.
TEST(KeyboardFocus, TabGoesOnIntoTheOpenPanelsAndRoundToTheCode) {
    UiHarness ui(1280, 800);
    // The keys ImGui's navigation reads, as a platform maps them (the harness maps Enter and Esc).
    ImGuiIO& io = ImGui::GetIO();
    io.KeyMap[ImGuiKey_Space] = 32;
    io.KeyMap[ImGuiKey_DownArrow] = 40;
    ui.frames(2);
    ASSERT_TRUE(io.ConfigFlags & ImGuiConfigFlags_NavEnableKeyboard) << "the tutor turns it on once Space is mapped";
    press(ui, ui::Key::LecturePanel);
    ui.frames(3);
    const std::vector<Target> targets = ui.app().command_window().focus_targets();
    for (size_t i = 0; i < targets.size(); ++i) press(ui, ui::Key::FocusNext);
    ASSERT_EQ(ui.app().command_window().focused()->key, targets.back().key);
    press(ui, ui::Key::FocusNext);
    EXPECT_FALSE(ui.app().command_window().has_focus());
    EXPECT_EQ(layout(ui)["keyboard_panel"], "Lecture (F6)");
    // Space presses the panel's first control (its scene presets: a list opens).
    ui.key(32);
    ui.frames(2);
    EXPECT_TRUE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) << "Space pressed the panel's control";
    ui.app().key(ui::Key::Escape);  // the platform gives Esc to both: the popup's
    ui.key(kEscapeKey);
    ui.frames(2);
    EXPECT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
    EXPECT_TRUE(ui.app().lecture_panel().panel_open) << "Esc closed the list, not the panel";
    // Tab: round to the code's first; Shift+Tab: back into the panel.
    press(ui, ui::Key::FocusNext);
    ASSERT_TRUE(ui.app().command_window().has_focus());
    EXPECT_EQ(ui.app().command_window().focused()->key, targets.front().key);
    EXPECT_EQ(layout(ui)["keyboard_panel"], "");
    press(ui, ui::Key::FocusPrev);
    EXPECT_EQ(layout(ui)["keyboard_panel"], "Lecture (F6)");
    EXPECT_FALSE(ui.app().command_window().has_focus());
}
