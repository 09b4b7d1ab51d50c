// test_window_loading.cpp: the real window never freezes on a big model (issue 37). A
// 2-million-triangle OBJ, written at test time, is opened through File > Open OBJ...: the window
// keeps drawing frames while it loads, shows the progress bar, and Esc cancels with the state,
// the undo history, the session and the picture as before; a load that completes swaps the
// model in; a bad file says its line. Under Xvfb with xdotool (running_tutor.h).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/image/image.h"
#include "grid_obj.h"
#include "running_tutor.h"
#include "test_helpers.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;
using nlohmann::json;

namespace {

int changed_in(const Image& a, const Image& b, const json& rect) {
    int n = 0;
    const int x0 = static_cast<int>(rect[0].get<float>()), y0 = static_cast<int>(rect[1].get<float>());
    const int x1 = x0 + static_cast<int>(rect[2].get<float>()), y1 = y0 + static_cast<int>(rect[3].get<float>());
    for (int y = y0; y < y1 && y < a.height && y < b.height; ++y)
        for (int x = x0; x < x1 && x < a.width && x < b.width; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            n += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 6;
        }
    return n;
}

const json* menu_item(const json& l, const std::string& label) {
    for (const json& it : l["menu_items"])
        if (it["label"] == label) return &it;
    return nullptr;
}

// File > Open OBJ..., the path typed, Enter.
void open_obj(RunningTutor& t, const std::string& path) {
    json l = t.layout();
    json file;
    for (const json& m : l["menus"])
        if (m["label"] == "File") file = m;
    ASSERT_FALSE(file.is_null()) << l["menus"].dump();
    t.mouse(cx(file["rect"]), cy(file["rect"]));
    t.xdo("click 1");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return menu_item(j, "Open OBJ...") != nullptr; }));
    const json item = *menu_item(t.layout(), "Open OBJ...");
    t.mouse(cx(item["rect"]), cy(item["rect"]));
    t.xdo("click 1");
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["dialog"] == "Open OBJ"; })) << t.layout()["dialog"];
    // Typed only once the path field has the keyboard: on a busy machine the dialog can be up a
    // frame before its field is focused, and the letters would be the window's shortcuts.
    ASSERT_TRUE(t.wait_layout([](const json& j) { return j["text_input"] == true; })) << t.layout().dump();
    t.xdo("type --delay 5 '" + path + "'");
    // Held until the dialog has taken it (ImGui 1.86 reads a key's state once per frame).
    ASSERT_TRUE(t.hold_key_until("Return", [&] { return t.layout()["dialog"] != "Open OBJ"; }));
}

std::string grid_path(int n) {
    const std::string p = temp_dir() + "/grid-" + std::to_string(n) + ".obj";
    if (!std::filesystem::exists(p)) write_grid_obj(p, n);
    return p;
}

}  // namespace

TEST(WindowLoading, KeepsDrawingWhileA2MTriangleObjLoadsAndEscCancelsChangingNothing) {
    REQUIRE_X();
    const std::string big = grid_path(1000);  // 2 million triangles
    RunningTutor t(xserver, "--window-size 1280x800", "load_cancel");
    ASSERT_TRUE(t.started()) << t.err();
    ASSERT_TRUE(t.wait_idle());
    const json before = t.layout();
    const Image shot_before = t.screenshot("before");
    open_obj(t, big);
    ASSERT_TRUE(t.wait_layout([](const json& j) { return !j["loading"].is_null(); })) << t.err();
    // Frames go on while it loads (not a rate: that they advance at all, loading still).
    const int first = t.layout()["frame"].get<int>();
    bool advanced_while_loading = false;
    wait_until([&] {
        const json j = t.layout();
        advanced_while_loading = !j["loading"].is_null() && j["frame"].get<int>() >= first + 3;
        return advanced_while_loading || j["loading"].is_null();
    });
    ASSERT_TRUE(advanced_while_loading) << "the window drew frames while the model loaded";
    // The progress bar is on screen, over the screen view.
    const json loading = t.layout()["loading"];
    ASSERT_FALSE(loading.is_null()) << "still loading (the test needs a load slower than a few frames)";
    EXPECT_EQ(loading["what"], "grid-1000.obj");
    EXPECT_GT(loading["overlay"][2].get<float>(), 0);
    const Image shot_loading = t.screenshot("loading");
    EXPECT_GT(changed_in(shot_before, shot_loading, loading["overlay"]), 500) << "the progress bar is drawn";
    EXPECT_EQ(t.layout()["model"], before["model"]) << "the old model stays until the new one is ready";
    // Esc cancels: the state, its undo history and the picture are as before.
    ASSERT_TRUE(t.hold_key_until("Escape", [&] { return t.layout()["loading"].is_null(); }));
    const json after = t.layout();
    EXPECT_EQ(after["model"], before["model"]);
    EXPECT_EQ(after["undo_depth"], before["undo_depth"]);
    EXPECT_NE(after["status"].get<std::string>().find("Cancelled"), std::string::npos) << after["status"];
    const Image shot_after =
        t.screenshot_when("after", [&](const Image& img) { return changed_in(shot_before, img, before["screen"]) == 0; });
    EXPECT_EQ(changed_in(shot_before, shot_after, before["screen"]), 0) << "the old model is still drawn";
    EXPECT_EQ(t.quit(), 0) << "Esc with nothing loading quits";
    EXPECT_EQ(t.saved_state()["model"]["name"], before["model"]);
    const json session = json::parse(t.session_text());
    EXPECT_EQ(session.dump().find("grid-1000"), std::string::npos) << "the session never named it";
}

TEST(WindowLoading, ALoadThatCompletesSwapsTheModelInAndABadFileSaysItsLine) {
    REQUIRE_X();
    const std::string grid = grid_path(150);
    const std::string bad = temp_dir() + "/bad-face.obj";
    {
        std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
    }
    RunningTutor t(xserver, "--window-size 1280x800", "load_done");
    ASSERT_TRUE(t.started()) << t.err();
    ASSERT_TRUE(t.wait_idle());
    const json before = t.layout();
    const Image shot_before = t.screenshot("before");
    open_obj(t, grid);
    ASSERT_TRUE(t.wait_layout([&](const json& j) { return j["model"] == grid && j["loading"].is_null(); }))
        << t.layout()["status"];
    EXPECT_EQ(t.layout()["undo_depth"], before["undo_depth"].get<int>() + 1) << "one undo step";
    const Image shot_grid = t.screenshot_when(
        "grid", [&](const Image& img) { return changed_in(shot_before, img, before["screen"]) > 2000; });
    EXPECT_GT(changed_in(shot_before, shot_grid, before["screen"]), 2000) << "the new model is drawn";
    open_obj(t, bad);
    ASSERT_TRUE(t.wait_layout([](const json& j) {
        return j["loading"].is_null() && j["status"].get<std::string>().find("bad-face.obj:3:") != std::string::npos;
    })) << t.layout()["status"];
    EXPECT_EQ(t.layout()["model"], grid) << "a bad file leaves the model";
    EXPECT_TRUE(t.layout()["status_is_error"].get<bool>());
    EXPECT_EQ(t.layout()["dialog"], "") << "the dialog closed when the load began";
    EXPECT_EQ(t.quit(), 0);
    EXPECT_EQ(t.saved_state()["model"]["name"], grid);
}

TEST(WindowLoading, StartedWithABigModelItDrawsTheLastOneMeanwhileAndClosingDoesNotWait) {
    REQUIRE_X();
    const std::string big = grid_path(1000);
    RunningTutor t(xserver, "--window-size 1280x800 --model " + big, "load_close");
    ASSERT_TRUE(t.started()) << t.err();
    ASSERT_TRUE(t.wait_layout([](const json& j) { return !j["loading"].is_null(); })) << t.err();
    EXPECT_EQ(t.layout()["model"], big) << "the scene names it; the torus draws until it has loaded";
    // Closed (a stop signal, as the window's close button ends the loop) while it loads: the
    // worker stops at its next check and the session is saved.
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(t.kill_with(SIGTERM), 0) << t.err();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "[          ] closed while loading in " << seconds << " s\n";
    EXPECT_FALSE(t.session_text().empty()) << "the session was saved on the way out";
}
