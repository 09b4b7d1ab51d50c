// test_lesson_panel.cpp: the lesson panel in the window (ImGui over OSMesa), driven as a student
// drives it: Next/Prev and PageDown, a locked number that does not move when dragged (and the
// status saying why), each compare mode's pixels, the live score falling toward the target and
// Check passing with the target's values, a failed Check naming the term, progress through a
// session save and load, Save answers read back by core/lessons/answers.h. It also writes
// screenshots (build dir, lesson-shots/) to be looked at.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "core/state/params.h"
#include "ui/lessons/lesson_panel.h"
#include "test_lesson_data.h"
#include "ui_harness.h"

using namespace gt;
using namespace gt::test;

namespace {

Lesson test_lesson() { return parse_lesson(kTestLesson, "test-lesson.json"); }

ui::AppOptions lesson_options(int step) {
    ui::AppOptions o;
    o.lesson = LessonOpen{test_lesson(), step};
    return o;
}

ui::LessonPanel& panel(UiHarness& ui) { return ui.app().lesson_panel(); }

nlohmann::json layout(UiHarness& ui) { return nlohmann::json::parse(ui.app().layout_json()); }

const ui::Rect& item(UiHarness& ui, const std::string& id) {
    const auto& items = panel(ui).items();
    const auto it = items.find(id);
    if (it == items.end()) throw std::runtime_error("the lesson panel drew no " + id);
    return it->second;
}

const ParamDesc& param(const char* path) { return *find_param(path); }

void shot(UiHarness& ui, const std::string& name) {
    const std::string dir = std::string(GLTUTOR_BINARY_DIR) + "/lesson-shots";
    std::filesystem::create_directories(dir);
    write_png(dir + "/" + name + ".png", ui.pixels());
}

// The mean colour of a rectangle's pixels that are not the clear colour (0.2 grey: 51).
std::array<double, 3> model_colour(const Image& img, const ui::Rect& r) {
    std::array<double, 3> sum{};
    int n = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x) {
            const uint8_t* p = img.at(x, y);
            if (std::abs(p[0] - 51) + std::abs(p[1] - 51) + std::abs(p[2] - 51) < 12) continue;
            for (int c = 0; c < 3; ++c) sum[static_cast<size_t>(c)] += p[c];
            ++n;
        }
    if (n) for (double& s : sum) s /= n;
    return sum;
}

ui::Rect left_half(const ui::Rect& r) { return {r.x + 2, r.y + 24, r.w / 2 - 4, r.h - 48}; }
ui::Rect right_half(const ui::Rect& r) { return {r.x + r.w / 2 + 2, r.y + 24, r.w / 2 - 4, r.h - 48}; }

bool bluish(const std::array<double, 3>& c) { return c[2] > c[0] + 20; }
bool orange(const std::array<double, 3>& c) { return c[0] > c[2] + 20; }

// Sets the diffuse colour as a drag would, through the Editor.
void set_diffuse(UiHarness& ui, float r, float g, float b) {
    Editor& ed = ui.app().active().editor;
    ed.begin("test diffuse");
    ed.set(param("material.front.diffuse"), 0, r);
    ed.set(param("material.front.diffuse"), 1, g);
    ed.set(param("material.front.diffuse"), 2, b);
    ed.end();
    ui.frames(2);
}

}  // namespace

TEST(LessonPanel, NextPrevAndPageDown) {
    UiHarness ui(1280, 800, lesson_options(1));
    EXPECT_EQ(panel(ui).step(), 1);
    EXPECT_EQ(layout(ui)["lesson"]["steps"], 3);
    ui.click(UiHarness::centre(item(ui, "next")));
    ui.frames(2);
    EXPECT_EQ(panel(ui).step(), 2);
    EXPECT_TRUE(panel(ui).in_exercise());
    EXPECT_FLOAT_EQ(ui.scene().front.diffuse[2], 0.9f);  // the step's start
    ui.app().key(ui::Key::PageDown);
    ui.frames(2);
    EXPECT_EQ(panel(ui).step(), 3);
    ui.app().key(ui::Key::PageDown);  // the last step: stays
    ui.frames(2);
    EXPECT_EQ(panel(ui).step(), 3);
    ui.app().key(ui::Key::PageUp);
    ui.frames(2);
    EXPECT_EQ(panel(ui).step(), 2);
    ui.click(UiHarness::centre(item(ui, "prev")));
    ui.frames(2);
    EXPECT_EQ(panel(ui).step(), 1);
    EXPECT_EQ(layout(ui)["lesson"]["step"], 1);
}

TEST(LessonPanel, UndoStopsAtTheStartOfAStep) {
    UiHarness ui(1280, 800, lesson_options(2));
    ui.app().key(ui::Key::PageDown);
    ui.frames(2);
    ASSERT_EQ(panel(ui).step(), 3);
    const Scene start = ui.scene();
    EXPECT_FLOAT_EQ(start.front.shininess, 5.0f);
    // Undo would otherwise revert entering the step and bring back step 2's shininess, which
    // is free here.
    ui.app().key(ui::Key::Undo);
    ui.frames(2);
    EXPECT_EQ(ui.scene(), start);
}

TEST(LessonPanel, LockedNumberDoesNotMoveAndSaysWhy) {
    UiHarness ui(1280, 800, lesson_options(2));
    const Scene before = ui.scene();
    const ui::SpanHit locked = ui.span("material.front.ambient", 0);
    EXPECT_TRUE(locked.locked);
    EXPECT_FALSE(ui.span("material.front.diffuse", 0).locked);
    ui.drag(UiHarness::centre(locked.rect), 120, 0);
    ui.frames(2);
    EXPECT_EQ(ui.scene(), before);
    const std::string status = ui.app().command_window().error();
    EXPECT_NE(status.find("locked in this exercise"), std::string::npos) << status;
    EXPECT_NE(status.find("material.front.ambient"), std::string::npos) << status;
    // A key on a locked thing (f: flat shading) says so in the status line and changes nothing.
    ui.app().key(ui::Key::Flat);
    ui.frames(2);
    EXPECT_EQ(ui.scene(), before);
    EXPECT_NE(ui.app().status().find("locked"), std::string::npos) << ui.app().status();
    // The free number does move.
    ui.drag(UiHarness::centre(ui.span("material.front.diffuse", 0).rect), 60, 0);
    ui.frames(2);
    EXPECT_GT(ui.scene().front.diffuse[0], before.front.diffuse[0]);
    shot(ui, "locked");
}

TEST(LessonPanel, CompareModesDrawWhatTheyShould) {
    UiHarness ui(1280, 800, lesson_options(2));
    ui::LessonPanel& lp = panel(ui);
    const ui::Rect screen = ui.app().layout().screen;
    // Side by side: the student's blue torus on the left half, the target's orange on the right.
    lp.set_mode(ui::CompareMode::SideBySide);
    ui.frames(3);
    Image img = ui.pixels();
    EXPECT_TRUE(bluish(model_colour(img, left_half(screen))));
    EXPECT_TRUE(orange(model_colour(img, right_half(screen))));
    shot(ui, "compare-side-by-side");
    // The slider dragged to 45%: left of it the student's, right of it the target's (the torus,
    // in the middle, spans both).
    lp.set_mode(ui::CompareMode::Slider);
    ui.frames(3);
    const ui::Rect handle = item(ui, "slider");
    ui.drag(UiHarness::centre(handle), -0.05f * screen.w, 0);
    ui.frames(2);
    img = ui.pixels();
    const float split = screen.x + 0.45f * screen.w;
    EXPECT_NEAR(lp.compare_key()->slider, 0.45, 0.02);
    EXPECT_TRUE(bluish(model_colour(img, {screen.x, screen.y + 24, split - screen.x - 8, screen.h - 48})));
    EXPECT_TRUE(orange(model_colour(img, {split + 8, screen.y + 24, screen.x + screen.w - split - 8, screen.h - 48})));
    shot(ui, "compare-slider");
    // Onion skin at 50%: between the two everywhere.
    lp.set_mode(ui::CompareMode::Onion);
    lp.set_blend(0.5f);
    ui.frames(3);
    img = ui.pixels();
    const auto onion = model_colour(img, screen);
    EXPECT_NEAR(onion[0], onion[2], 60);  // neither blue nor orange
    shot(ui, "compare-onion");
    lp.set_blend(1.0f);
    ui.frames(3);
    EXPECT_TRUE(orange(model_colour(ui.pixels(), screen)));
    // Difference: bright where the pictures differ, black once they match.
    lp.set_mode(ui::CompareMode::Difference);
    ui.frames(3);
    img = ui.pixels();
    int differing = 0;  // red and blue differ most (0.1 -> 0.9, 0.9 -> 0.1): bright magenta
    for (int y = static_cast<int>(screen.y + 24); y < static_cast<int>(screen.y + screen.h - 30); ++y)
        for (int x = static_cast<int>(screen.x); x < static_cast<int>(screen.x + screen.w); ++x)
            differing += img.at(x, y)[0] > 150 && img.at(x, y)[2] > 150;
    EXPECT_GT(differing, 5000);
    shot(ui, "compare-difference");
    set_diffuse(ui, 0.9f, 0.5f, 0.1f);
    img = ui.pixels();
    int bright = 0;
    for (int y = static_cast<int>(screen.y + 24); y < static_cast<int>(screen.y + screen.h - 30); ++y)
        for (int x = static_cast<int>(screen.x); x < static_cast<int>(screen.x + screen.w); ++x)
            bright += img.at(x, y)[0] > 40 || img.at(x, y)[2] > 40;
    EXPECT_EQ(bright, 0);
    // The target was rendered once per size (side by side draws it at half the width), not per frame.
    EXPECT_LE(ui.app().views().compare_view().target_renders(), 2);
}

TEST(LessonPanel, LiveScoreFallsAndCheckPasses) {
    UiHarness ui(1280, 800, lesson_options(2));
    ui::LessonPanel& lp = panel(ui);
    ASSERT_TRUE(lp.live_mean());
    double last = *lp.live_mean();
    const int scores = lp.live_scores();
    ui.frames(5);
    EXPECT_EQ(lp.live_scores(), scores);  // each edit, not each frame
    for (float t : {0.25f, 0.5f, 0.75f, 1.0f}) {
        set_diffuse(ui, 0.1f + 0.8f * t, 0.2f + 0.3f * t, 0.9f - 0.8f * t);
        ASSERT_TRUE(lp.live_mean());
        EXPECT_LT(*lp.live_mean(), last) << t;
        last = *lp.live_mean();
    }
    EXPECT_LT(last, 0.5);
    ui.click(UiHarness::centre(item(ui, "check")));
    ui.frames(2);
    ASSERT_TRUE(lp.last_check());
    EXPECT_TRUE(lp.last_check()->passed);
    EXPECT_TRUE(lp.passed(2));
    EXPECT_NE(lp.verdict().find("Passed"), std::string::npos);
}

TEST(LessonPanel, FailedCheckNamesTheTermThenHints) {
    UiHarness ui(1280, 800, lesson_options(2));
    ui::LessonPanel& lp = panel(ui);
    ui.click(UiHarness::centre(item(ui, "check")));
    ui.frames(2);
    ASSERT_TRUE(lp.last_check());
    EXPECT_FALSE(lp.last_check()->passed);
    ASSERT_TRUE(lp.last_check()->diagnosis.term);
    EXPECT_EQ(*lp.last_check()->diagnosis.term, Term::Diffuse);
    EXPECT_NE(lp.verdict().find("diffuse"), std::string::npos) << lp.verdict();
    EXPECT_FALSE(lp.passed(2));
    EXPECT_EQ(lp.hints_shown(), 0);
    ui.click(UiHarness::centre(item(ui, "hint")));
    ui.frames(2);
    EXPECT_EQ(lp.hints_shown(), 1);
    // The last hint, then only the frames the window itself would draw (it draws on input and
    // while the tutor is settling): the verdict's two lines must end up whole inside the panel.
    ui.click(UiHarness::centre(item(ui, "hint")));
    ui.settle();
    EXPECT_EQ(lp.hints_shown(), 2);
    EXPECT_EQ(panel(ui).items().count("hint"), 0u);  // no more hints
    EXPECT_FALSE(ui.app().settling());
    const ui::Rect h = item(ui, "hint 2"), t = item(ui, "text");
    EXPECT_LE(h.y + h.h, t.y + t.h + 1) << "the second hint is below the words' region";
    const ui::Rect v = item(ui, "verdict"), p = panel(ui).panel_rect();
    EXPECT_GT(v.h, ImGui::GetTextLineHeight() * 1.5f) << "the verdict wraps to two lines at this width";
    EXPECT_LE(v.y + v.h, p.y + p.h - ImGui::GetStyle().WindowPadding.y + 1) << "the verdict is cut off";
    shot(ui, "check-failed");
}

TEST(LessonPanel, ProgressSurvivesASession) {
    const std::string path = std::string(GLTUTOR_BINARY_DIR) + "/lesson-session-test.json";
    Scene kept;
    {
        UiHarness ui(1280, 800, lesson_options(2));
        set_diffuse(ui, 0.9f, 0.5f, 0.1f);
        ui::PanelContext pc = ui.app().panel_context();
        panel(ui).check(pc);
        ASSERT_TRUE(panel(ui).passed(2));
        panel(ui).next();
        ui.frames(2);
        Editor& ed = ui.app().active().editor;
        ed.set(param("material.front.shininess"), 0, 40);
        ui.frames(2);
        kept = ui.scene();
        ASSERT_TRUE(ui.app().save_session(path));
    }
    const Session ses = load_session_file(path);
    ASSERT_TRUE(ses.lesson);
    EXPECT_EQ(ses.lesson->step, 3);
    ui::AppOptions o;
    o.session = ses;
    // The lesson is a file the test wrote: the session names it by path.
    EXPECT_EQ(ses.lesson->lesson, "test-lesson.json");
    const std::string lesson_path = std::string(GLTUTOR_BINARY_DIR) + "/test-lesson.json";
    {
        std::ofstream(lesson_path) << kTestLesson;
    }
    o.session->lesson->lesson = lesson_path;
    UiHarness ui(1280, 800, o);
    EXPECT_EQ(panel(ui).step(), 3);
    EXPECT_TRUE(panel(ui).passed(2));
    EXPECT_FALSE(panel(ui).passed(3));
    EXPECT_FLOAT_EQ(ui.scene().front.shininess, 40);
    panel(ui).prev();
    ui.frames(2);
    EXPECT_FLOAT_EQ(ui.scene().front.diffuse[0], 0.9f);  // step 2 as it was left
    // An old session without a lesson still reads.
    Session old = ses;
    old.lesson.reset();
    EXPECT_FALSE(session_from_json(session_to_json(old), "old.json").lesson);
    std::filesystem::remove(path);
    std::filesystem::remove(lesson_path);
}

TEST(LessonPanel, ResetProgressAsksThenStartsTheLessonOver) {
    UiHarness ui(1280, 800, lesson_options(2));
    set_diffuse(ui, 0.9f, 0.5f, 0.1f);
    ui::PanelContext pc = ui.app().panel_context();
    panel(ui).check(pc);
    ASSERT_TRUE(panel(ui).passed(2));
    panel(ui).next();
    ui.frames(2);
    ui.click(UiHarness::centre(item(ui, "reset progress")));
    ui.frames(2);
    EXPECT_TRUE(panel(ui).asking_reset_progress());
    EXPECT_EQ(panel(ui).step(), 3);  // asked, not yet done
    ui.click(UiHarness::centre(item(ui, "keep")));
    ui.frames(2);
    EXPECT_FALSE(panel(ui).asking_reset_progress());
    EXPECT_TRUE(panel(ui).passed(2));
    ui.click(UiHarness::centre(item(ui, "reset progress")));
    ui.frames(2);
    ui.click(UiHarness::centre(item(ui, "start over")));
    ui.frames(2);
    EXPECT_EQ(panel(ui).step(), 1);
    EXPECT_TRUE(panel(ui).passed_steps().empty());
    panel(ui).next();
    ui.frames(2);
    EXPECT_FLOAT_EQ(ui.scene().front.diffuse[2], 0.9f);  // step 2 from its start again
    ASSERT_TRUE(panel(ui).progress());
    EXPECT_EQ(panel(ui).progress()->states.count(3), 0u);  // step 3's state went with the rest
}

TEST(LessonPanel, SaveAnswersReadsBack) {
    const std::string path = std::string(GLTUTOR_BINARY_DIR) + "/lesson-answers-test.json";
    UiHarness ui(1280, 800, lesson_options(2));
    set_diffuse(ui, 0.8f, 0.5f, 0.2f);
    ASSERT_TRUE(panel(ui).save_answers(path));
    const Answers a = load_answers(path, test_lesson());
    EXPECT_EQ(a.lesson, "Test lesson");
    ASSERT_EQ(a.states.count(2), 1u);
    EXPECT_FLOAT_EQ(a.states.at(2).front.diffuse[0], 0.8f);
    EXPECT_EQ(a.states.count(1), 0u);  // not an exercise
    std::filesystem::remove(path);
}

TEST(LessonPanel, LectureModeShot) {
    ui::AppOptions o = lesson_options(2);
    o.lecture = true;
    UiHarness ui(1920, 1080, o);
    ui.frames(3);
    const ui::Rect r = panel(ui).panel_rect();
    EXPECT_GT(r.w, 0);
    shot(ui, "lecture-1920x1080");
}

// Lecture mode at 1920x1080 with a step of many lines: the words scroll in a region of their
// own, and Check, Prev and Next stay inside the panel, on screen, below the words.
TEST(LessonPanel, LectureModeKeepsCheckInViewUnderALongText) {
    Lesson lesson = test_lesson();
    std::string text;
    for (int i = 0; i < 40; ++i) text += "A sentence of the step that the lecturer reads out to the room. ";
    lesson.steps[1].text = text;
    ui::AppOptions o;
    o.lesson = LessonOpen{lesson, 2};
    o.lecture = true;
    UiHarness ui(1920, 1080, o);
    ui.frames(3);
    const ui::Rect p = panel(ui).panel_rect();
    ASSERT_GT(p.h, 0);
    EXPECT_LE(p.y + p.h, 1080);
    const ui::Rect& words = item(ui, "text");
    for (const char* id : {"check", "prev", "next"}) {
        const ui::Rect& b = item(ui, id);
        EXPECT_GE(b.y, words.y + words.h) << id;
        EXPECT_LE(b.y + b.h, p.y + p.h) << id;
    }
    // The words did not fit: their region is shorter than they are (lecture letters, 40 lines
    // and more), and the panel is as tall as the world view lets it be.
    EXPECT_LT(words.h, 40 * ImGui::GetTextLineHeight());
    EXPECT_GT(p.h, 0.8f * ui.app().layout().world.h);
    shot(ui, "lecture-long-text-1920x1080");
}

// While a free number is dragged, the compared screen view is drawn only where the student's
// picture changes (the model's part; side by side, of the left half), and that frame is the
// same, pixel for pixel, as the frame drawn whole.
TEST(LessonPanel, ADragInAnExerciseDrawsInPartAndEqualsAWholeFrame) {
    for (int mode = 0; mode < ui::kCompareModes; ++mode) {
        ui::AppOptions o = lesson_options(2);
        o.preserved_framebuffer = true;
        UiHarness ui(1280, 800, o);
        panel(ui).set_mode(static_cast<ui::CompareMode>(mode));
        ui.frames(3);
        const int parts = ui.app().compositor().counters().view_parts;
        const ImVec2 at = UiHarness::centre(ui.span("material.front.diffuse", 0).rect);
        ui.move(at);
        ui.button(true);
        for (int i = 1; i <= 6; ++i) ui.move(ImVec2(at.x + 10.0f * static_cast<float>(i), at.y));
        const Image part = ui.pixels();
        EXPECT_GT(ui.app().compositor().counters().view_parts, parts) << "mode " << mode;
        ui.app().redraw_whole();
        const Image whole = ui.pixels();
        EXPECT_EQ(pixels_changed(part, whole, {0, 0, 1280, 800}), 0) << "mode " << mode;
        ui.button(false);
    }
}
