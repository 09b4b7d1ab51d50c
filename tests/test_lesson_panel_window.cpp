// test_lesson_panel_window.cpp: an exercise in the real window (GLFW, GLX) under a virtual X
// server, driven with xdotool: the session opens the lesson on its exercise, the student drags
// the free numbers toward the target, watching the code, then clicks Check until it passes.
// A locked number does not move. Every wait is for the event itself (the layout file the
// tutor writes each frame, GLTUTOR_LAYOUT_FILE, saying so) with a generous deadline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/state/state_json.h"
#include "running_tutor.h"
#include "test_lesson_data.h"

using namespace gt;
using namespace gt::test;

namespace {

// A session that has the lesson open on step 2, in an XDG_CONFIG_HOME of its own: the tutor
// started with it restores the exercise.
std::string lesson_session(const std::string& name) {
    const std::string dir = temp_dir() + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/gltutor");
    const std::string lesson = dir + "/lesson.json";
    std::ofstream(lesson) << kTestLesson;
    Session ses;
    ses.lesson = LessonProgress{lesson, 2, {}, {}};
    save_session_file(dir + "/gltutor/session.json", ses);
    return dir;
}

float value_of(const json& span) { return span.empty() ? NAN : std::stof(span["text"].get<std::string>()); }

// Drags one number toward `target` until the code shows it within `tol`: each step moves by what
// is left (a drag is 0.005 a pixel), then waits for the frame that shows the new value.
// Waits for the frame that sees the press before moving, and for the release before going on.
bool drag_toward(RunningTutor& t, const std::string& path, int component, float target, float tol) {
    json span = span_of(t.layout(), path, component);
    if (span.empty()) return false;
    const float x = cx(span["rect"]), y = cy(span["rect"]);
    t.mouse(x, y);
    if (!t.wait_layout([](const json& j) { return !j["help"].get<std::string>().empty(); })) return false;
    t.xdo("mousedown 1");
    if (!t.wait_layout([](const json& j) { return j["dragging"] == true; })) return false;
    float dx = 0;
    bool reached = false;
    for (int i = 0; i < 40 && !reached; ++i) {
        const float v = value_of(span_of(t.layout(), path, component));
        if (std::fabs(v - target) <= tol) {
            reached = true;
            break;
        }
        dx += std::clamp((target - v) / 0.005f, -200.0f, 200.0f);
        t.mouse(x + dx, y);
        const std::string before = span_of(t.layout(), path, component)["text"];
        t.wait_layout([&](const json& j) { return span_of(j, path, component)["text"] != before; });
    }
    t.xdo("mouseup 1");
    return t.wait_layout([](const json& j) { return j["dragging"] == false; }) && reached;
}

}  // namespace

TEST(LessonPanelWindow, DraggingTowardTheTargetUntilCheckPasses) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "lesson-window", "", lesson_session("lesson-window-config"));
    ASSERT_TRUE(wait_until([&] { return !t.window().empty(); })) << t.err();
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j.contains("lesson") && j["lesson"]["step"] == 2; }))
        << t.layout().dump() << t.err();
    // A locked number does not move, and the status says why.
    const json ambient = span_of(t.layout(), "material.front.ambient", 0);
    ASSERT_FALSE(ambient.empty());
    EXPECT_TRUE(ambient["locked"].get<bool>());
    const std::string ambient_text = ambient["text"];
    t.mouse(cx(ambient["rect"]), cy(ambient["rect"]));
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["help"].get<std::string>().find("locked") != std::string::npos; }));
    t.xdo("mousedown 1");
    for (int d = 10; d <= 60; d += 10) t.mouse(cx(ambient["rect"]) + static_cast<float>(d), cy(ambient["rect"]));
    t.xdo("mouseup 1");
    EXPECT_TRUE(t.wait_layout([](const json& j) { return j["error"].get<std::string>().find("locked") != std::string::npos; }))
        << t.layout()["error"];
    EXPECT_EQ(span_of(t.layout(), "material.front.ambient", 0)["text"], ambient_text);

    const double start = t.layout()["lesson"]["live_mean"];
    ASSERT_TRUE(drag_toward(t, "material.front.diffuse", 0, 0.9f, 0.03f)) << t.layout()["code"];
    ASSERT_TRUE(drag_toward(t, "material.front.diffuse", 1, 0.5f, 0.03f)) << t.layout()["code"];
    ASSERT_TRUE(drag_toward(t, "material.front.diffuse", 2, 0.1f, 0.03f)) << t.layout()["code"];
    ASSERT_TRUE(t.wait_layout([&](const json& j) { return j["lesson"]["live_mean"].get<double>() < start / 4; }))
        << t.layout()["lesson"].dump();
    // Check, clicked until the frame that handles the click says it passed.
    const json check = t.layout()["lesson"]["items"]["check"];
    ASSERT_TRUE(check.is_array());
    t.mouse(cx(check), cy(check));
    const bool passed = wait_until([&] {
        t.xdo("click 1");
        return t.wait_layout([](const json& j) { return j["lesson"]["passed"] == true; }, 3);
    });
    EXPECT_TRUE(passed) << t.layout()["lesson"].dump();
    EXPECT_NE(t.layout()["lesson"]["verdict"].get<std::string>().find("Passed"), std::string::npos);
}
