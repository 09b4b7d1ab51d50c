// test_authoring_window.cpp: a lecturer writes a three-step lesson from nothing in the real
// window (GLFW, GLX) under a virtual X server, with xdotool: the Lesson menu's rows (the table of
// actions), drags of the numbers, clicks that free one, the panel's fields and buttons. Killed
// with SIGKILL half-way, the window started again has the lesson being written, from the
// autosaved session. Then Save lesson; `gltutor lesson show FILE` passes the file, and
// `gltutor grade --lesson FILE` grades an answers file the test makes: the target's values pass,
// the untouched start fails. Screenshots: the panel with free marks and step pictures, the
// pass suggestion (in the test's directory).
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/lessons/lesson.h"
#include "core/state/state_json.h"
#include "running_tutor.h"

using namespace gt;
using namespace gt::test;

namespace {

json menu_rect(const json& l, const std::string& label) {
    for (const json& m : l["menus"])
        if (m["label"] == label) return m;
    return json();
}

// Runs a row of the Lesson menu by clicking: the menu, then the item drawn for the row.
bool run_lesson_row(RunningTutor& t, const std::string& row) {
    const json menu = menu_rect(t.layout(), "Lesson");
    if (menu.empty() || menu["folded"] == true) return false;
    json item;
    const bool opened = wait_until([&] {
        t.mouse(cx(menu["rect"]), cy(menu["rect"]));
        t.xdo("click 1");
        return t.wait_layout([&](const json& j) {
            for (const json& it : j["menu_items"])
                if (it["action"] == row && it["enabled"] == true) {
                    item = it;
                    return true;
                }
            return false;
        }, 3);
    });
    if (!opened) return false;
    t.mouse(cx(item["rect"]), cy(item["rect"]));
    t.xdo("click 1");
    return t.wait_layout([](const json& j) {
        for (const json& it : j["menu_items"])
            if (it["menu"] == "Lesson") return false;
        return true;
    });
}

float value_of(const json& span) { return span.empty() ? NAN : std::stof(span["text"].get<std::string>()); }

// Drags one number toward `target` until the code shows it within `tol` (as the lesson panel's
// window test does: each step moves by what is left, then waits for the frame that shows it).
bool drag_toward(RunningTutor& t, const std::string& path, int component, float target, float tol, float per_pixel) {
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
        dx += std::clamp((target - v) / per_pixel, -200.0f, 200.0f);
        t.mouse(x + dx, y);
        const std::string before = span_of(t.layout(), path, component)["text"];
        t.wait_layout([&](const json& j) { return span_of(j, path, component)["text"] != before; });
    }
    t.xdo("mouseup 1");
    return t.wait_layout([](const json& j) { return j["dragging"] == false; }) && reached;
}

// Clicks an item of the authoring panel until `done` holds for the layout.
bool click_item(RunningTutor& t, const std::string& id, const std::function<bool(const json&)>& done) {
    return wait_until([&] {
        const json item = t.layout()["authoring"]["items"][id];
        if (!item.is_array()) return false;
        t.mouse(cx(item), cy(item));
        t.xdo("click 1");
        return t.wait_layout(done, 3);
    });
}

size_t steps_of(const json& j) { return j.contains("authoring") ? j["authoring"]["steps"].size() : 0; }

}  // namespace

TEST(AuthoringWindow, AThreeStepLessonFromNothingSavedShownAndGraded) {
    REQUIRE_X();
    const std::string dir = temp_dir() + "/authoring-window";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/xdg");
    const std::string file = dir + "/written.json";
    {
        RunningTutor t(xserver, "", "authoring-1", "", dir + "/xdg");
        ASSERT_TRUE(t.started()) << t.err();
        ASSERT_TRUE(run_lesson_row(t, "New lesson")) << t.layout().dump();
        ASSERT_TRUE(t.wait_layout([](const json& j) { return j.contains("authoring") && j["authoring"]["shown"] == true; }));
        // Step 1: a text step, the torus as it opens.
        ASSERT_TRUE(run_lesson_row(t, "Add step"));
        ASSERT_TRUE(t.wait_layout([](const json& j) { return steps_of(j) == 1; }));
        // Step 2: an exercise, from the bluish torus to a red one (two drags, then Set target here).
        ASSERT_TRUE(run_lesson_row(t, "Add exercise here"));
        ASSERT_TRUE(t.wait_layout([](const json& j) { return steps_of(j) == 2; }));
        ASSERT_TRUE(drag_toward(t, "material.front.diffuse", 1, 0.2f, 0.03f, 0.005f)) << t.layout()["code"];
        ASSERT_TRUE(drag_toward(t, "material.front.diffuse", 2, 0.2f, 0.03f, 0.005f)) << t.layout()["code"];
        ASSERT_TRUE(run_lesson_row(t, "Set target here"));
        ASSERT_TRUE(t.wait_layout([](const json& j) {
            return j["authoring"]["steps"][1]["free"] == json::array({"material.front.diffuse"});
        })) << t.layout()["authoring"].dump();
        // Step 3: an exercise whose light moves; then a click frees the shininess as well.
        ASSERT_TRUE(run_lesson_row(t, "Add exercise here"));
        ASSERT_TRUE(t.wait_layout([](const json& j) { return steps_of(j) == 3; }));
        ASSERT_TRUE(drag_toward(t, "lights[0].position", 0, 1.0f, 0.05f, 0.01f)) << t.layout()["code"];
        ASSERT_TRUE(run_lesson_row(t, "Set target here"));
        ASSERT_TRUE(t.wait_layout([](const json& j) {
            return j["authoring"]["steps"][2]["free"] == json::array({"lights[0].position"});
        })) << t.layout()["authoring"].dump();
        const json shininess = span_of(t.layout(), "material.front.shininess", 0);
        ASSERT_FALSE(shininess.empty()) << t.layout()["code"];
        t.mouse(cx(shininess["rect"]), cy(shininess["rect"]));
        t.xdo("click 1");
        ASSERT_TRUE(t.wait_layout([](const json& j) {
            return span_of(j, "material.front.shininess", 0)["free"] == true && span_of(j, "lights[0].position", 0)["free"] == true;
        })) << t.layout()["authoring"].dump();
        // The pass suggested from the measurements, and the pictures of both targets.
        ASSERT_TRUE(t.wait_layout([](const json& j) {
            return j["authoring"].contains("suggested") && j["authoring"]["picture_renders"].get<int>() >= 2;
        })) << t.layout()["authoring"].dump();
        t.screenshot("authoring-panel");
        ASSERT_TRUE(click_item(t, "suggest", [](const json& j) {
            return j["authoring"]["steps"][2]["pass"] == j["authoring"]["suggested"];
        })) << t.layout()["authoring"].dump();
        t.screenshot("pass-suggestion");
        // The session holds the lesson being written: killed now, nothing of it is lost.
        ASSERT_TRUE(wait_until([&] {
            const std::string s = t.session_text();
            return s.find("\"authoring\"") != std::string::npos && s.find("lights[0].position") != std::string::npos &&
                   s.find("material.front.shininess") != std::string::npos;
        })) << t.session_text();
        EXPECT_EQ(t.kill_with(SIGKILL), -1);
    }
    RunningTutor t(xserver, "", "authoring-2", "", dir + "/xdg");
    ASSERT_TRUE(t.started()) << t.err();
    ASSERT_TRUE(t.wait_layout([](const json& j) { return steps_of(j) == 3; })) << t.layout().dump();
    const json restored = t.layout()["authoring"];
    EXPECT_EQ(restored["steps"][2]["free"], json::array({"lights[0].position", "material.front.shininess"}));
    // The lesson's title, typed into its field; then Save lesson.
    ASSERT_TRUE(click_item(t, "title", [](const json& j) { return j["text_input"] == true; }));
    t.xdo("key --delay 20 ctrl+a");
    t.xdo("type --delay 20 'Red and a moving light'");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["authoring"]["title"] == "Red and a moving light"; }))
        << t.layout()["authoring"]["title"];
    ASSERT_TRUE(click_item(t, "save", [](const json& j) { return j["dialog"] == "Save lesson"; }));
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["text_input"] == true; }, 60));
    t.xdo("type --delay 5 '" + file + "'");
    ASSERT_TRUE(t.hold_key_until("Return", [&] { return std::filesystem::exists(file); })) << t.layout()["status"];
    ASSERT_TRUE(t.wait_layout([&](const json& j) { return j["authoring"]["path"] == file; }));

    // Opened again: `lesson show` reads it, as every lesson file is read.
    const RunResult show = run(gltutor() + " lesson show " + file);
    ASSERT_EQ(show.status, 0) << show.err;
    EXPECT_NE(show.out.find("Red and a moving light"), std::string::npos) << show.out;
    EXPECT_NE(show.out.find("3 steps, 2 exercises"), std::string::npos) << show.out;
    // Graded: step 2 answered with its target (passes), step 3 left at its start (fails).
    const Lesson l = load_lesson(file);
    ASSERT_EQ(l.steps.size(), 3u);
    ASSERT_TRUE(l.steps[1].target && l.steps[2].target);
    const std::string answers = dir + "/answers.json";
    write_text(answers, "{\"gltutor_answers\": 1, \"lesson\": \"Red and a moving light\", \"answers\": [{\"step\": 2, \"state\": " +
                            scene_to_json(*l.steps[1].target) + "}, {\"step\": 3, \"state\": " +
                            scene_to_json(l.steps[2].state) + "}]}");
    const RunResult grade = run(gltutor() + " grade --lesson " + file + " --format json " + answers);
    ASSERT_EQ(grade.status, 0) << grade.err;
    const json g = json::parse(grade.out);
    ASSERT_EQ(g["results"].size(), 1u) << grade.out;
    const json& steps = g["results"][0]["steps"];
    ASSERT_EQ(steps.size(), 2u) << grade.out;
    EXPECT_EQ(steps[0]["step"], 2);
    EXPECT_EQ(steps[0]["passed"], true) << grade.out;
    EXPECT_EQ(steps[1]["passed"], false) << grade.out;
    EXPECT_EQ(g["results"][0]["passed"], 1);
}
