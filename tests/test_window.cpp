// test_window.cpp: the real window (GLFW, GLX) under a virtual X server, driven with xdotool
// as a student drives it: drag a number and the picture and the saved state change; resize
// and the layout follows; click the other tutor's tab; press s in lightposition and the code's
// order and the lighting change; an idle window uses no CPU; screenshots at normal and lecture
// size. Each test starts its own Xvfb (-displayfd picks a free display), the tutor with
// GLTUTOR_LAYOUT_FILE so it reports where its numbers are, and reads back what it wrote.
// Every wait is for the event itself (the layout file saying so, a frame count reached, the
// pixels showing it) with a generous deadline, never a number of frames in a time: a busy
// machine makes these tests slower, not red.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/code/export.h"
#include "core/image/image.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "running_tutor.h"
#include "test_helpers.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;
using nlohmann::json;

namespace {

// Every tutor these tests start restores and saves its session under XDG_CONFIG_HOME: point it
// at this test's own directory, never at the real ~/.config (a RunningTutor has one of its own).
const bool kConfigIsolated = [] {
    ::setenv("XDG_CONFIG_HOME", (temp_dir() + "/xdg-config").c_str(), 1);
    return true;
}();

int changed_in(const Image& a, const Image& b, const json& rect) {
    int n = 0;
    const int x0 = rect[0].get<int>(), y0 = rect[1].get<int>();
    const int x1 = x0 + rect[2].get<int>(), y1 = y0 + rect[3].get<int>();
    for (int y = y0; y < y1 && y < a.height && y < b.height; ++y)
        for (int x = x0; x < x1 && x < a.width && x < b.width; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            n += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 6;
        }
    return n;
}

int near_colour_in(const Image& img, const json& rect, int r, int g, int b) {
    int n = 0;
    const int x0 = rect[0].get<int>(), y0 = rect[1].get<int>();
    for (int y = y0; y < y0 + rect[3].get<int>() && y < img.height; ++y)
        for (int x = x0; x < x0 + rect[2].get<int>() && x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            n += std::abs(p[0] - r) + std::abs(p[1] - g) + std::abs(p[2] - b) <= 6;
        }
    return n;
}

}  // namespace

TEST(Window, WithoutADisplayItSaysSoAndPointsToRender) {
    const RunResult r = run("env -u DISPLAY -u WAYLAND_DISPLAY " + gltutor());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("gltutor render"), std::string::npos) << r.err;
}

TEST(Window, DraggingANumberChangesThePictureAndTheState) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "drag");
    ASSERT_TRUE(t.started()) << t.err();
    json l = t.layout();
    const json kd = span_of(l, "material.front.diffuse", 0);
    ASSERT_FALSE(kd.empty()) << l.dump();
    EXPECT_EQ(kd["text"], "0.43");
    const Image before = t.screenshot("before");
    const float x = cx(kd["rect"]), y = cy(kd["rect"]);
    t.mouse(x, y);
    ASSERT_TRUE(t.wait_layout([](const json& j) {
        return j["help"].get<std::string>().find("diffuse RGBA reflectance") != std::string::npos;
    })) << "hovering a number shows its help line";
    // ImGui polls the pointer once a frame: the drag starts where a frame first sees the button
    // down, so wait for that frame (the number on its "dragging" background) before moving, and
    // for the last position's value before letting go.
    const auto dragging_bg = [&](const Image& img) { return near_colour_in(img, kd["rect"], 30, 75, 135); };
    t.xdo("mousedown 1");
    const Image pressed = t.screenshot_when("pressed", [&](const Image& img) { return dragging_bg(img) > 20; });
    EXPECT_GT(dragging_bg(pressed), 20) << "the press starts a drag";
    for (int d = 10; d <= 60; d += 10) t.mouse(x + static_cast<float>(d), y);
    const bool reached = t.wait_layout(
        [](const json& j) { return span_of(j, "material.front.diffuse", 0)["text"] == "0.73"; });
    t.xdo("mouseup 1");
    ASSERT_TRUE(reached) << t.layout()["code"];
    const json screen = t.layout()["screen"];
    const Image after =
        t.screenshot_when("after", [&](const Image& img) { return changed_in(before, img, screen) > 2000; });
    EXPECT_GT(changed_in(before, after, screen), 2000) << "the screen view changed";
    EXPECT_TRUE(t.wait_layout([](const json& j) { return j["undo_depth"] == 1; }))
        << "the release ends the drag: one undo step";
    EXPECT_EQ(t.quit(), 0);
    const json st = t.saved_state();
    EXPECT_NEAR(st["material"]["front"]["diffuse"][0].get<float>(), 0.427451f + 0.3f, 0.01f) << st.dump();
    EXPECT_EQ(st["material"]["front"]["diffuse"][1].get<float>(), 0.470588f) << "only the dragged number";
}

// On software GL the window draws only what changed and copies just that to the screen
// (app/window_present.h). After a drag, a hover and the highlight's fade, what the X server
// shows is pixel for pixel what the same session shows when every frame is drawn whole and
// swapped (GLTUTOR_PRESENT=swap).
TEST(Window, APartlyRedrawnWindowShowsWhatWholeFramesShow) {
    REQUIRE_X();
    std::array<Image, 2> shown;
    std::array<json, 2> states;
    for (int swap = 0; swap < 2; ++swap) {
        RunningTutor t(xserver, "--window-size 880x587", swap ? "present-swap" : "present-copy",
                       swap ? "GLTUTOR_PRESENT=swap" : "");
        ASSERT_TRUE(t.started()) << t.err();
        const json l = t.layout();
        const json kd = span_of(l, "material.front.diffuse", 0), ks = span_of(l, "material.front.specular", 2);
        ASSERT_FALSE(kd.empty() || ks.empty()) << l.dump();
        const float x = cx(kd["rect"]), y = cy(kd["rect"]);
        t.mouse(x, y);
        ASSERT_TRUE(t.wait_layout([](const json& j) {
            return j["help"].get<std::string>().find("diffuse RGBA reflectance") != std::string::npos;
        }));
        t.xdo("mousedown 1");
        ASSERT_TRUE(t.wait_layout([](const json& j) { return j["dragging"] == true; })) << "the press starts a drag";
        // One move: the value is then the same float in both runs (moves that frames took in
        // other batches would sum other floats, a last bit apart: a pixel 1/255 apart).
        t.mouse(x + 60, y);
        const bool reached = t.wait_layout(
            [](const json& j) { return span_of(j, "material.front.diffuse", 0)["text"] == "0.73"; });
        t.xdo("mouseup 1");
        ASSERT_TRUE(reached) << t.layout()["code"];
        // Wait for a frame to see the release before moving on: ImGui's GLFW backend reads the
        // pointer from X at once (XQueryPointer) but the button from the event queue, so a frame
        // that ran between the release and the move could take the move as more drag.
        ASSERT_TRUE(t.wait_layout([](const json& j) { return j["dragging"] == false; })) << "the release ends the drag";
        t.mouse(cx(ks["rect"]), cy(ks["rect"]));
        ASSERT_TRUE(t.wait_layout([](const json& j) {
            return j["help"].get<std::string>().find("specular") != std::string::npos;
        }));
        ASSERT_TRUE(t.wait_idle()) << "the highlight faded and the window went idle";
        const json end = t.layout();
        if (swap)
            EXPECT_EQ(end["partial_frames"], 0) << "swapped frames are drawn whole";
        else
            EXPECT_GT(end["partial_frames"].get<int>(), 10) << "frames drew only what changed";
        shown[static_cast<size_t>(swap)] = t.screenshot("shown");
        EXPECT_EQ(t.quit(), 0);
        states[static_cast<size_t>(swap)] = t.saved_state();
    }
    ASSERT_EQ(states[0], states[1]) << "the same session in both";
    ASSERT_EQ(shown[0].width, shown[1].width);
    ASSERT_EQ(shown[0].height, shown[1].height);
    int differ = 0;
    for (int yy = 0; yy < shown[0].height; ++yy)
        for (int xx = 0; xx < shown[0].width; ++xx)
            differ += std::memcmp(shown[0].at(xx, yy), shown[1].at(xx, yy), 3) != 0;
    EXPECT_EQ(differ, 0) << "pixels that differ between the two windows";
}

TEST(Window, ResizingRelaysOutTheThreeParts) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "resize");
    ASSERT_TRUE(t.started()) << t.err();
    const json a = t.layout();
    EXPECT_EQ(a["window"], json::parse("[1280, 800]"));
    t.xdo("windowsize " + t.window() + " 1700 1000");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["window"] == json::parse("[1700, 1000]"); }))
        << t.layout()["window"];
    const json b = t.layout();
    auto area = [](const json& r) { return r[2].get<float>() * r[3].get<float>(); };
    EXPECT_GT(area(b["screen"]), area(a["screen"]));
    EXPECT_GT(area(b["world"]), area(a["world"]));
    EXPECT_EQ(b["menu"][2].get<float>(), 1700);
    // The parts tile the window below the menu bar.
    EXPECT_NEAR(area(b["screen"]) + area(b["world"]) + area(b["command"]),
                1700 * (1000 - b["menu"][3].get<float>()), 1.0);
    // The numbers moved with the command window and are still where the layout says.
    const json kd = span_of(b, "material.front.shininess", 0);
    ASSERT_FALSE(kd.empty());
    t.mouse(cx(kd["rect"]), cy(kd["rect"]));
    EXPECT_TRUE(t.wait_layout([](const json& j) {
        return j["help"].get<std::string>().find("specular exponent") != std::string::npos;
    }));
    const Image img = t.screenshot("resized");
    EXPECT_EQ(img.width, 1700);
    EXPECT_EQ(img.height, 1000);
    EXPECT_EQ(t.quit(), 0);
}

TEST(Window, ClickingTheOtherTutorsTabSwitchesAndEachKeepsItsState) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "tabs");
    ASSERT_TRUE(t.started()) << t.err();
    json l = t.layout();
    EXPECT_EQ(l["tutor"], "lightmaterial");
    const json tab = l["tabs"]["lightposition"];
    t.mouse(cx(tab), cy(tab));
    pause_ms(100);
    t.xdo("click 1");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["tutor"] == "lightposition"; })) << t.layout().dump();
    l = t.layout();
    EXPECT_NE(l["code"].get<std::string>().find("gluLookAt("), std::string::npos);
    EXPECT_NE(l["code"].get<std::string>().find("1.50 , 1.00 , 1.00 , 0.00"), std::string::npos) << l["code"];
    // t goes back, to the same state.
    t.mouse(cx(l["screen"]), cy(l["screen"]));
    t.key("t");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["tutor"] == "lightmaterial"; }));
    EXPECT_NE(t.layout()["code"].get<std::string>().find("-2.00 , 2.00 , 2.00 , 1.00"), std::string::npos);
    EXPECT_EQ(t.quit(), 0);
}

TEST(Window, LightPositionSSwapsTheOrderAndTheLighting) {
    REQUIRE_X();
    // From the side, so that eye and world coordinates differ visibly.
    const std::string state = temp_dir() + "/side.json";
    write_text(state, R"({"tutor": "lightposition", "camera": {"eye": [2, 0, 1]}})");
    RunningTutor t(xserver, "--state " + state, "swap");
    ASSERT_TRUE(t.started()) << t.err();
    const json a = t.layout();
    const std::string code_a = a["code"];
    EXPECT_LT(code_a.find("gluLookAt("), code_a.find("glLightfv(GL_LIGHT0, GL_POSITION, light_pos);")) << code_a;
    const Image before = t.screenshot("before");
    t.mouse(cx(a["screen"]), cy(a["screen"]));
    t.key("s");
    ASSERT_TRUE(t.wait_layout([&](const json& j) { return j["code"] != code_a; }));
    const std::string code_b = t.layout()["code"];
    EXPECT_EQ(t.layout()["screen"], a["screen"]) << "the views stay put when the code changes";
    EXPECT_GT(code_b.find("gluLookAt("), code_b.find("glLightfv(GL_LIGHT0, GL_POSITION, light_pos);")) << code_b;
    const Image after =
        t.screenshot_when("after", [&](const Image& img) { return changed_in(before, img, a["screen"]) > 2000; });
    EXPECT_GT(changed_in(before, after, a["screen"]), 2000) << "the light moved with the eye";
    // m hides the model in the world view (the screen view stays).
    t.key("m");
    const Image no_model =
        t.screenshot_when("no_model", [&](const Image& img) { return changed_in(after, img, a["world"]) > 200; });
    EXPECT_GT(changed_in(after, no_model, a["world"]), 200);
    EXPECT_EQ(changed_in(after, no_model, a["screen"]), 0);
    EXPECT_EQ(t.quit(), 0);
    EXPECT_EQ(t.saved_state()["light_space"], "eye");
}

TEST(Window, AnIdleWindowUsesNoCpu) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "idle");
    ASSERT_TRUE(t.started()) << t.err();
    // Measured once the start-up frames are over, however long they take on this machine.
    ASSERT_TRUE(t.wait_idle()) << "the window settles and sleeps";
    auto cpu_ticks = [&] {
        std::ifstream in("/proc/" + std::to_string(t.pid()) + "/stat");
        std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::istringstream ss(s.substr(s.rfind(')') + 2));
        std::string field;
        long utime = 0, stime = 0;
        for (int i = 3; i <= 15 && ss >> field; ++i) {
            if (i == 14) utime = std::stol(field);
            if (i == 15) stime = std::stol(field);
        }
        return utime + stime;
    };
    const long t0 = cpu_ticks();
    pause_ms(2000);
    const long used = cpu_ticks() - t0;
    // The process is `sh -c exec gltutor`, so the pid is the tutor's. A clock tick is 10 ms:
    // allow 5 ticks in 2 s (2.5 %).
    EXPECT_LE(used, 5) << "an idle window should sleep in glfwWaitEvents";
    EXPECT_EQ(t.quit(), 0);
}

TEST(Window, ScreenshotsAtNormalAndLectureSize) {
    REQUIRE_X();
    for (const bool lecture : {false, true}) {
        const std::string name = lecture ? "lecture" : "normal";
        const std::string png = temp_dir() + "/window-" + name + ".png";
        const std::string layout = temp_dir() + "/window-" + name + ".json";
        std::filesystem::remove(png);
        const RunResult r = run("env DISPLAY=" + xserver.display() + " GLTUTOR_LAYOUT_FILE=" + layout +
                                " " + gltutor() + (lecture ? " --lecture --window-size 1920x1080" : "") +
                                " --screenshot " + png + " --frames 3");
        ASSERT_EQ(r.status, 0) << r.err;
        const Image img = read_png(png);
        EXPECT_EQ(img.width, lecture ? 1920 : 1280);
        EXPECT_EQ(img.height, lecture ? 1080 : 800);
        const json l = json::parse(slurp(layout));
        EXPECT_EQ(l["lecture"], lecture);
        if (lecture) {
            EXPECT_GE(l["code_font_px"].get<float>(), 32) << "code at least 32 px at 1920x1080";
        }
        // The command window has text in it (not one flat colour), and the screen view a model.
        for (const char* part : {"command", "screen"}) {
            const json rect = l[part];
            const uint8_t* c0 = img.at(rect[0].get<int>() + 2, rect[1].get<int>() + rect[3].get<int>() - 3);
            int differ = 0;
            for (int y = rect[1].get<int>(); y < rect[1].get<int>() + rect[3].get<int>(); y += 3)
                for (int x = rect[0].get<int>(); x < rect[0].get<int>() + rect[2].get<int>(); x += 3)
                    differ += std::abs(img.at(x, y)[0] - c0[0]) > 30;
            EXPECT_GT(differ, 500) << name << " " << part;
        }
    }
}

// Ctrl+S asks where the first time, then the file is there; Ctrl+C puts the exact snippet on the
// X clipboard (through GLFW); in a text field Ctrl+C copies the field's text instead; quitting
// saves the session under XDG_CONFIG_HOME.
TEST(Window, CtrlSSavesTheSessionAndCtrlCCopiesTheCode) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "keys");
    ASSERT_TRUE(t.started()) << t.err();
    const std::string path = temp_dir() + "/keys/lesson.json";
    // Ctrl+S with the dialog open does nothing, so it may be pressed again.
    t.mouse(100, 100);
    ASSERT_TRUE(t.press_until("ctrl+s", [&] { return t.layout()["dialog"] == "Save session"; }))
        << t.layout().dump();
    // The dialog's field takes the keyboard on the frame after the one that opened it: type
    // once it has (characters that arrive before are not the field's).
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["text_input"] == true; }, 60)) << t.layout().dump();
    t.xdo("type --delay 5 '" + path + "'");
    ASSERT_TRUE(t.hold_key_until("Return", [&] { return std::filesystem::exists(path); }))
        << t.layout()["status"];
    const Session saved = load_session_file(path);
    EXPECT_TRUE(saved.scenes[0] == default_scene(Tutor::LightMaterial));
    ASSERT_TRUE(t.wait_layout([&](const json& j) { return j["session_path"] == path && j["dialog"] == ""; }));

    ASSERT_TRUE(t.press_until("ctrl+c", [&] {
        return t.layout()["status"].get<std::string>().find("lines to the clipboard") != std::string::npos;
    })) << t.layout()["status"];
    if (!on_path("xclip")) {
        std::cout << "[ SKIPPED  ] the clipboard's contents: xclip is not installed (apt-get install xclip)\n";
    } else {
        const json l = t.layout();
        ExportOptions eo;
        eo.width = static_cast<int>(std::lround(l["screen"][2].get<float>()));
        eo.height = static_cast<int>(std::lround(l["screen"][3].get<float>()));
        const std::string clip_cmd = "DISPLAY=" + xserver.display() + " timeout 5 xclip -o -selection clipboard";
        RunResult clip = run(clip_cmd);
        EXPECT_EQ(clip.status, 0) << clip.err;
        EXPECT_EQ(clip.out, export_snippet(default_scene(Tutor::LightMaterial), eo));
        // In a text field, Ctrl+C is the field's: the path, not the code.
        t.key("ctrl+o");
        ASSERT_TRUE(t.wait_layout([](const json& j) { return j["dialog"] == "Open session or state"; }));
        // Ctrl+A then Ctrl+C, each held over a few frames (ImGui 1.86 reads key state per
        // frame), again until the clipboard has the path: on a busy machine one try may fall
        // between frames, and selecting and copying again is harmless.
        const bool copied = wait_until([&] {
            for (const char* k : {"ctrl+a", "ctrl+c"}) {
                t.xdo(std::string("keydown ") + k);
                pause_ms(120);
                t.xdo(std::string("keyup ") + k);
            }
            return wait_until([&] { return run(clip_cmd).out == path; }, 2);
        });
        ASSERT_TRUE(copied) << run(clip_cmd).out;
        ASSERT_TRUE(t.hold_key_until("Escape", [&] { return t.layout()["dialog"] == ""; }));
    }
    // A second Ctrl+S writes the same file without asking.
    std::filesystem::remove(path);
    EXPECT_TRUE(t.press_until("ctrl+s", [&] { return std::filesystem::exists(path); })) << t.layout()["status"];
    EXPECT_EQ(t.layout()["dialog"], "");
    EXPECT_EQ(t.quit(), 0);
    // Quitting kept the session for next time.
    const std::string last = t.config_dir() + "/gltutor/session.json";
    ASSERT_TRUE(std::filesystem::exists(last));
    EXPECT_TRUE(load_session_file(last) == saved);
}

// At start the window restores the last session (from XDG_CONFIG_HOME), unless --fresh.
TEST(Window, RestoresTheLastSessionUnlessFresh) {
    REQUIRE_X();
    const std::string dir = temp_dir() + "/restore";
    std::filesystem::remove_all(dir);
    Session ses;
    ses.active = Tutor::LightPosition;
    ses.pages = {"light_model", "all_code"};
    ses.scenes[0].front = *find_preset("Obsidian");
    ses.scenes[1].camera.eye = {2.5f, 1.25f, 3};
    ses.scenes[1].light_space = LightSpace::Eye;
    save_session_file(dir + "/config/gltutor/session.json", ses);
    for (const bool fresh : {false, true}) {
        const std::string st = dir + (fresh ? "/fresh.json" : "/restored.json");
        const std::string lay = dir + (fresh ? "/fresh-layout.json" : "/restored-layout.json");
        const RunResult r = run("env DISPLAY=" + xserver.display() + " XDG_CONFIG_HOME=" + dir + "/config" +
                                " GLTUTOR_LAYOUT_FILE=" + lay + " " + gltutor() + (fresh ? " --fresh" : "") +
                                " --screenshot " + dir + "/shot.png --save-state-on-exit " + st);
        ASSERT_EQ(r.status, 0) << r.err;
        const Scene got = load_scene_file(st, Tutor::LightMaterial);
        const json l = json::parse(slurp(lay));
        if (fresh) {
            EXPECT_TRUE(got == default_scene(Tutor::LightMaterial)) << slurp(st);
            EXPECT_EQ(l["page"], "Material");
        } else {
            EXPECT_TRUE(got == ses.scenes[1]) << slurp(st);
            EXPECT_EQ(l["tutor"], "lightposition");
            EXPECT_EQ(l["page"], "All code");
        }
    }
    // A --screenshot run is a picture, not a session: the file is as it was.
    EXPECT_TRUE(load_session_file(dir + "/config/gltutor/session.json") == ses);
    // A broken session file is kept aside and the window says so.
    write_text(dir + "/config/gltutor/session.json", "{\"gltutor_session\": 1,\n  \"active\": 7}\n");
    const RunResult r = run("env DISPLAY=" + xserver.display() + " XDG_CONFIG_HOME=" + dir + "/config" +
                            " GLTUTOR_LAYOUT_FILE=" + dir + "/broken-layout.json " + gltutor() +
                            " --screenshot " + dir + "/shot.png");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string status = json::parse(slurp(dir + "/broken-layout.json"))["status"];
    EXPECT_NE(status.find("not restored"), std::string::npos) << status;
    EXPECT_NE(status.find("session.json:2:"), std::string::npos) << status;
    EXPECT_TRUE(std::filesystem::exists(dir + "/config/gltutor/session.json.broken"));
}

// The lecture's keys in the real window: f, w, 3 and a reach the tutor through GLFW, the echo
// shows their code, the orbit redraws by itself until a stops it, and a click on the model
// opens the inspector (ui/lecture_panel.h, ui/inspector_panel.h).
TEST(Window, LectureKeysAndTheInspectorClick) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "lecture_keys");
    ASSERT_TRUE(t.started()) << t.err();
    const json a = t.layout();
    t.mouse(cx(a["screen"]), cy(a["screen"]) - 40);
    t.key("f");
    ASSERT_TRUE(t.wait_layout([](const json& j) {
        return j["code"].get<std::string>().find("glShadeModel(GL_FLAT);") != std::string::npos;
    })) << t.layout()["code"];
    t.key("w");
    ASSERT_TRUE(t.wait_layout([](const json& j) {
        return j["code"].get<std::string>().find("glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);") != std::string::npos;
    }));
    t.key("w");
    t.key("w");  // back to fill
    t.key("3");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["light"] == 3; }));
    t.key("0");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["light"] == 0; }));
    // The orbit: frames keep coming (the layout's frame count rises) and the light's position
    // in the code keeps changing, with no input at all. Counted in frames, not per second: a
    // busy machine draws fewer of them, but they come.
    const std::string still = t.layout()["code"];
    t.key("a");
    ASSERT_TRUE(t.wait_layout([&](const json& j) { return j["code"] != still; })) << "the light moves";
    const json moving = t.layout();
    const int f0 = moving["frame"];
    EXPECT_TRUE(t.wait_layout([&](const json& j) { return j["frame"].get<int>() >= f0 + 10; }))
        << "the orbit redraws by itself";
    EXPECT_TRUE(t.wait_layout([&](const json& j) { return j["code"] != moving["code"] && j["code"] != still; }))
        << "and the light goes on moving";
    t.key("a");
    // Stopped: the changed numbers' highlight fades, then no frame comes and the tutor sleeps.
    EXPECT_TRUE(t.wait_idle()) << "stopped: idle again (frame " << t.layout()["frame"] << ")";
    const json stopped = t.layout();
    EXPECT_TRUE(t.wait_idle());
    EXPECT_EQ(t.layout()["code"], stopped["code"]) << "the light stays where the orbit left it";
    // A click (no drag) on the model inspects it.
    t.mouse(cx(a["screen"]) + a["screen"][2].get<float>() * 0.1f, cy(a["screen"]));
    pause_ms(150);
    t.xdo("mousedown 1");
    pause_ms(120);  // a hand's click
    t.xdo("mouseup 1");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["inspector"][2].get<float>() > 100; }))
        << t.layout().dump();
    EXPECT_TRUE(t.escape_closes_inspector()) << "Esc closes the inspector first; it does not quit";
    EXPECT_EQ(t.quit(), 0);
}

// A click on the model, then no input at all: the inspector appears on screen by itself (the
// loop builds frames until the UI has settled, not a fixed count).
TEST(Window, AClickOnTheModelShowsTheInspectorWithoutFurtherInput) {
    REQUIRE_X();
    RunningTutor t(xserver, "--fresh", "click_inspector");
    ASSERT_TRUE(t.started()) << t.err();
    const json a = t.layout();
    t.mouse(cx(a["screen"]) + a["screen"][2].get<float>() * 0.1f, cy(a["screen"]));
    pause_ms(300);
    const Image before = t.screenshot("before");
    t.xdo("mousedown 1");
    pause_ms(100);
    t.xdo("mouseup 1");
    // Outside the screen view (the panel sits over the world view or the command window).
    const json outside = a["command"];
    const json world = a["world"];
    Image now;
    const bool shown = wait_until([&] {
        now = t.screenshot("after");
        return changed_in(before, now, outside) + changed_in(before, now, world) > 2000;
    }, 30);
    EXPECT_TRUE(shown) << "the inspector is drawn without the mouse moving again; layout: "
                       << t.layout()["inspector"];
    EXPECT_GT(t.layout()["inspector"][2].get<float>(), 100);
    EXPECT_TRUE(t.escape_closes_inspector()) << "Esc closes the inspector first; it does not quit";
    EXPECT_EQ(t.quit(), 0);
}

// A tap: the pointer jumps to the screen view and presses in one go (a touch screen, a pen,
// a presenter's remote). The model does not turn; a real drag still turns it.
TEST(Window, ATapLeavesTheRotationAtZeroADragTurnsTheModel) {
    REQUIRE_X();
    {
        RunningTutor t(xserver, "--fresh", "tap");
        ASSERT_TRUE(t.started()) << t.err();
        const json a = t.layout();
        t.mouse(cx(a["command"]), cy(a["command"]));
        pause_ms(200);
        t.xdo("mousemove --window " + t.window() + " " + std::to_string(static_cast<int>(cx(a["screen"]))) + " " +
              std::to_string(static_cast<int>(cy(a["screen"]))) + " click 1");
        // The click opens the inspector: by then the press has been handled.
        ASSERT_TRUE(t.wait_layout([](const json& j) { return j["inspector"][2].get<float>() > 0; }, 30))
            << t.layout().dump();
        EXPECT_TRUE(t.escape_closes_inspector()) << "Esc closes the inspector first; it does not quit";
        EXPECT_EQ(t.quit(), 0);
        const json st = t.saved_state();
        EXPECT_EQ(st["rotation"], json::parse("[0.0, 0.0, 0.0]")) << st["rotation"];
    }
    {
        RunningTutor t(xserver, "--fresh", "drag_rotates");
        ASSERT_TRUE(t.started()) << t.err();
        const json a = t.layout();
        const float x = cx(a["screen"]), y = cy(a["screen"]);
        t.mouse(x, y);
        pause_ms(150);
        t.xdo("mousedown 1");
        pause_ms(80);
        for (int d = 10; d <= 60; d += 10) {
            t.mouse(x + static_cast<float>(d), y);
            pause_ms(40);
        }
        t.xdo("mouseup 1");
        pause_ms(300);
        EXPECT_EQ(t.quit(), 0);
        const json st = t.saved_state();
        EXPECT_GT(std::abs(st["rotation"][1].get<float>()), 5) << st["rotation"];
    }
}

// An orbiting light animates by itself, paced to the display (Xvfb reports no refresh rate, so
// 60 Hz): never more than one frame per refresh, however fast the machine. Only an upper
// bound is asserted, so a slow machine cannot fail it; the progress itself is waited for.
TEST(Window, AnOrbitingLightDrawsAtMostOneFramePerRefresh) {
    REQUIRE_X();
    RunningTutor t(xserver, "--fresh", "orbit_pacing");
    ASSERT_TRUE(t.started()) << t.err();
    const json a = t.layout();
    t.mouse(cx(a["command"]), cy(a["command"]));
    t.key("a");
    const int start = t.layout()["frame"];
    ASSERT_TRUE(t.wait_layout([&](const json& j) { return j["frame"].get<int>() >= start + 5; }, 60))
        << "the orbit draws frames with no input";
    const auto t0 = std::chrono::steady_clock::now();
    const int f0 = t.layout()["frame"];
    pause_ms(1500);
    const int f1 = t.layout()["frame"];
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(f1 - f0, static_cast<int>(seconds * 60) + 3) << (f1 - f0) << " frames in " << seconds << " s";
    t.key("a");
    EXPECT_EQ(t.quit(), 0);
}
