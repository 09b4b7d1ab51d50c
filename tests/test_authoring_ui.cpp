// test_authoring_ui.cpp: writing a lesson with real pictures. The pass advice measured on OSMesa
// (the start's score, a four-pixel drag of each free number): a colour exercise gets about the
// documented default, and each measured check fires where it should. Then the whole window
// offscreen (tests/ui_harness.h): a click on a number frees it and marks it, a second click locks
// it; each target's picture is rendered once and again only when the target changes; Ctrl+Z
// takes back the authoring changes and the edits in the order they came; Try it plays the step
// under its lock and comes back to the same state and history; the session holds the draft, and
// a tutor started from it shows the same lesson being written.
#include <gtest/gtest.h>

#include "core/lessons/authoring_checks.h"
#include "core/lessons/lesson_writer.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

LessonStep colour_exercise() {
    LessonStep s;
    s.title = "Colour";
    s.state = default_scene(Tutor::LightMaterial);
    s.state.model.name = "teapot";
    s.state.model.tessellation = 8;
    s.state.front.diffuse = {0.8f, 0.8f, 0.8f, 1};
    s.target = s.state;
    s.target->front.diffuse = {0.8f, 0.15f, 0.1f, 1};
    s.free = {*parse_free_path("material.front.diffuse")};
    return s;
}

const ParamDesc& param(const std::string& p) { return *find_param(p); }

}  // namespace

TEST(AuthoringMeasure, TheSuggestedPassAndTheMeasuredChecksOnOsMesa) {
    OffscreenContext ctx{kScoreSize, kScoreSize};
    Renderer r;
    LessonStep s = colour_exercise();
    const StepMeasurements m = measure_step(screen_view_of(r), s);
    ASSERT_EQ(m.nudges.size(), 1u);
    EXPECT_GT(m.start_score, 30);  // grey to red: plain to see
    // Four drag steps (0.02) of each channel: about docs' "0.02 lower scores 2.2".
    EXPECT_GT(m.nudges[0].score, 1.0);
    EXPECT_LT(m.nudges[0].score, 3.5);
    PassAdvice a = advise_pass(m, s.pass, 1);
    EXPECT_GE(a.suggested, 2.0f);
    EXPECT_LE(a.suggested, 4.0f);
    EXPECT_TRUE(a.problems.empty()) << a.problems.front().what;
    // Too loose: the start passes; too tight: an unseen change fails.
    EXPECT_EQ(advise_pass(m, static_cast<float>(m.start_score) + 1, 1).problems.at(0).level, ProblemLevel::Error);
    EXPECT_NE(advise_pass(m, 0.5f, 1).problems.at(0).what.find("so tight"), std::string::npos);
    // A target a student cannot tell from the start: the start already passes.
    s.target->front.diffuse = {0.8f, 0.79f, 0.8f, 1};
    const StepMeasurements close = measure_step(screen_view_of(r), s);
    const PassAdvice ca = advise_pass(close, s.pass, 1);
    ASSERT_FALSE(ca.problems.empty());
    EXPECT_NE(ca.problems[0].what.find("the start already passes"), std::string::npos) << ca.problems[0].what;
    // A free switch has no nudge; a free position its x, y and z, not w.
    s = colour_exercise();
    s.free.push_back(*parse_free_path("lights[0].enabled"));
    s.free.push_back(*parse_free_path("lights[0].position"));
    std::string change;
    const auto moved = nudged(*s.target, s.free.back(), &change);
    ASSERT_TRUE(moved);
    EXPECT_EQ(moved->lights[0].position[3], s.target->lights[0].position[3]);
    EXPECT_NE(moved->lights[0].position[0], s.target->lights[0].position[0]);
    EXPECT_FALSE(nudged(*s.target, s.free[1], &change));
    EXPECT_EQ(measure_step(screen_view_of(r), s).nudges.size(), 2u);
}

TEST(AuthoringPanel, ClicksFreeNumbersPicturesRenderOnceUndoIsOneHistory) {
    UiHarness ui(1280, 800);
    ui::TutorApp& app = ui.app();
    ui::AuthoringPanel& ap = app.authoring_panel();
    ap.start_new();
    ui.frames(3);
    ap.add_exercise();
    ui.frames(3);
    // A click on a number frees it (marked), a second one locks it again.
    ui.click(UiHarness::centre(ui.span("material.front.diffuse", 0).rect));
    ui.frames(2);
    EXPECT_TRUE(ui.span("material.front.diffuse", 0).free_mark);
    EXPECT_TRUE(ap.is_free(param("material.front.diffuse"), 0));
    EXPECT_FALSE(ui.span("material.front.diffuse", 0).locked) << "authoring locks nothing";
    const Scene before_drag = ui.scene();
    // A drag changes the number and frees nothing.
    const ImVec2 c = UiHarness::centre(ui.span("material.front.diffuse", 1).rect);
    ui.move(c);
    ui.button(true);
    ui.move(ImVec2(c.x - 60, c.y));
    ui.button(false);
    ui.frames(2);
    EXPECT_NE(ui.scene().front.diffuse[1], before_drag.front.diffuse[1]);
    EXPECT_FALSE(ap.is_free(param("material.front.diffuse"), 1));
    // Set target here: the picture of the target, rendered once, and again only when it changes.
    ap.set_target();
    ui.frames(5);
    const int renders = ap.pictures().renders();
    EXPECT_GE(renders, 1);
    ui.frames(10);
    EXPECT_EQ(ap.pictures().renders(), renders) << "not re-rendered while the target stays";
    EXPECT_TRUE(ap.is_free(param("material.front.diffuse"), 1)) << "set target freed what differs";
    EXPECT_TRUE(ap.advice().has_value()) << "the exercise measured";
    app.active().editor.set(param("material.front.diffuse"), 2, 0.05f);
    ap.set_target();
    ui.frames(5);
    EXPECT_EQ(ap.pictures().renders(), renders + 1);
    // Ctrl+Z: the second Set target, the edit, the first Set target, the drag, the click...
    const LessonDraft after_first_target = [&] {
        app.undo(false);  // the second set target
        return ap.authoring()->draft();
    }();
    EXPECT_EQ(ui.scene().front.diffuse[2], 0.05f);
    app.undo(false);  // the edit of the scene
    EXPECT_NE(ui.scene().front.diffuse[2], 0.05f);
    EXPECT_EQ(ap.authoring()->draft(), after_first_target);
    app.undo(false);  // the first set target
    EXPECT_FALSE(ap.is_free(param("material.front.diffuse"), 1));
    app.undo(false);  // the drag
    EXPECT_EQ(ui.scene().front.diffuse[1], before_drag.front.diffuse[1]);
    app.undo(false);  // the click that freed red
    EXPECT_FALSE(ap.is_free(param("material.front.diffuse"), 0));
    app.undo(true);
    EXPECT_TRUE(ap.is_free(param("material.front.diffuse"), 0));
}

TEST(AuthoringPanel, TryItPlaysTheStepAndComesBackTheSessionHoldsTheDraft) {
    Session saved;
    {
        UiHarness ui(1280, 800);
        ui::TutorApp& app = ui.app();
        ui::AuthoringPanel& ap = app.authoring_panel();
        ap.start_new();
        ap.add_step();
        ap.set_step_title("Look at it");
        app.active().editor.set(param("material.front.shininess"), 0, 5);
        ap.add_exercise();
        app.active().editor.set(param("material.front.shininess"), 0, 90);
        ap.set_target();
        ui.frames(3);
        const Scene here = ui.scene();
        const size_t depth = app.active().editor.undo_depth();
        ASSERT_TRUE(ap.try_step());
        ui.frames(3);
        ASSERT_TRUE(app.lesson_panel().is_open());
        EXPECT_EQ(ui.scene().front.shininess, 5) << "from the step's start";
        EXPECT_TRUE(app.active().editor.is_locked(param("material.front.diffuse"), 0)) << "as a student plays it";
        EXPECT_FALSE(ap.draft()->steps.empty());
        // The session of a trial keeps the states from before it, and no lesson.
        EXPECT_EQ(app.session().scenes[0], here);
        EXPECT_FALSE(app.session().lesson);
        ap.back();
        ui.frames(2);
        EXPECT_FALSE(app.lesson_panel().is_open());
        EXPECT_EQ(ui.scene(), here);
        EXPECT_EQ(app.active().editor.undo_depth(), depth);
        EXPECT_FALSE(app.active().editor.lock());
        saved = session_from_json(session_to_json(app.session()), "session.json");
        ASSERT_TRUE(saved.authoring);
        EXPECT_EQ(*saved.authoring, *ap.draft());
    }
    ui::AppOptions o;
    o.session = saved;
    UiHarness again(1280, 800, o);
    ASSERT_TRUE(again.app().authoring_panel().active());
    EXPECT_EQ(*again.app().authoring_panel().draft(), *saved.authoring);
    EXPECT_EQ(again.app().authoring_panel().draft()->steps[0].title, "Look at it");
}
