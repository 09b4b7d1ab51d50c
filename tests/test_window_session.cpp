// test_window_session.cpp: nothing lost, in the real window under Xvfb. A drag is in the
// session file a moment later (the test waits for the file to say so, not for a time), so a
// kill -9 keeps it; SIGTERM and SIGHUP save and exit cleanly; a failed autosave keeps the last
// good file byte for byte and says so; two windows on one session file each keep their work.
#include <gtest/gtest.h>

#include <signal.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include <imgui.h>

#include "core/state/state_json.h"
#include "running_tutor.h"
#include "ui/theme.h"

using namespace gt;
using namespace gt::test;

namespace {

const char* const kShininess = "material.front.shininess";

std::string shininess_text(const json& layout) { return span_of(layout, kShininess, 0).value("text", ""); }

// Drags GL_SHININESS to the right as a student does, and returns the number it shows after the
// release (the release ended the drag: one more undo step).
std::string drag_shininess(RunningTutor& t, int pixels) {
    const json l = t.layout();
    const json sp = span_of(l, kShininess, 0);
    EXPECT_FALSE(sp.empty()) << l.dump();
    if (sp.empty()) return "";
    const std::string before = sp["text"];
    const int depth = l.value("undo_depth", 0);
    const float x = cx(sp["rect"]), y = cy(sp["rect"]);
    t.mouse(x, y);
    EXPECT_TRUE(t.wait_layout([](const json& j) {
        return j["help"].get<std::string>().find("specular exponent") != std::string::npos;
    }))
        << "hovering the number shows its help";
    // ImGui polls the pointer once a frame: move only once a frame has seen the press (the
    // number on its "dragging" background), let go only once the value has moved.
    t.xdo("mousedown 1");
    const json rect = sp["rect"];
    // The number's dragging background (the theme's; an old colour here waited out the whole
    // deadline at every drag).
    const unsigned bg = ui::code_palette(false).number_active_bg;
    const int br = bg >> IM_COL32_R_SHIFT & 0xff, bgr = bg >> IM_COL32_G_SHIFT & 0xff, bb = bg >> IM_COL32_B_SHIFT & 0xff;
    t.screenshot_when("pressed", [&](const Image& img) {
        int n = 0;
        for (int yy = rect[1].get<int>(); yy < rect[1].get<int>() + rect[3].get<int>() && yy < img.height; ++yy)
            for (int xx = rect[0].get<int>(); xx < rect[0].get<int>() + rect[2].get<int>() && xx < img.width; ++xx) {
                const uint8_t* p = img.at(xx, yy);
                n += std::abs(p[0] - br) + std::abs(p[1] - bgr) + std::abs(p[2] - bb) <= 6;
            }
        return n > 20;
    });
    for (int d = 10; d <= pixels; d += 10) t.mouse(x + static_cast<float>(d), y);
    const bool moved = t.wait_layout([&](const json& j) { return shininess_text(j) != before; });
    t.xdo("mouseup 1");
    EXPECT_TRUE(moved) << t.layout()["code"];
    EXPECT_TRUE(t.wait_layout([&](const json& j) { return j["undo_depth"] == depth + 1; }))
        << "the release ends the drag";
    return shininess_text(t.layout());
}

// The shininess the session file keeps for lightmaterial, as the code prints it; nullopt while
// the file does not exist or does not read.
std::optional<std::string> saved_shininess(const std::string& session_text) {
    if (session_text.empty()) return std::nullopt;
    try {
        const Session s = session_from_json(session_text, "session.json");
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(s.scenes[0].front.shininess));
        return std::string(buf);
    } catch (...) {
        return std::nullopt;
    }
}

// Waits for the session file to hold `text` as lightmaterial's shininess: the autosave itself.
bool wait_saved(RunningTutor& t, const std::string& text, const std::string& file = "session.json") {
    return wait_until([&] { return saved_shininess(t.session_text(file)) == text; });
}

}  // namespace

TEST(WindowSession, AKill9AfterTheAutosaveKeepsTheEdit) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "kill9");
    ASSERT_TRUE(t.started()) << t.err();
    EXPECT_EQ(shininess_text(t.layout()), "9.85");
    const std::string dragged = drag_shininess(t, 60);
    ASSERT_NE(dragged, "9.85");
    ASSERT_TRUE(wait_saved(t, dragged)) << "the session file never said " << dragged << ":\n" << t.session_text();
    EXPECT_EQ(t.kill_with(SIGKILL), -1);
    // Started again on the same session file: the edit is there.
    RunningTutor again(xserver, "", "kill9-again", "", t.config_dir());
    ASSERT_TRUE(again.started()) << again.err();
    EXPECT_EQ(shininess_text(again.layout()), dragged);
    EXPECT_EQ(again.layout()["status"], "") << "the crashed window's lock died with it";
    EXPECT_EQ(again.kill_with(SIGHUP), 0) << "SIGHUP: a clean exit";
    EXPECT_EQ(saved_shininess(again.session_text()), dragged);
}

TEST(WindowSession, SigtermSavesWhatTheAutosaveHadNotYet) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "sigterm");
    ASSERT_TRUE(t.started()) << t.err();
    const std::string first = drag_shininess(t, 40);
    ASSERT_TRUE(wait_saved(t, first)) << t.session_text();
    // A second edit, then SIGTERM at once, before its autosave: the exit saves it.
    const std::string second = drag_shininess(t, 40);
    ASSERT_NE(second, first);
    EXPECT_EQ(t.kill_with(SIGTERM), 0) << t.err();
    EXPECT_EQ(saved_shininess(t.session_text()), second);
    RunningTutor again(xserver, "", "sigterm-again", "", t.config_dir());
    ASSERT_TRUE(again.started()) << again.err();
    EXPECT_EQ(shininess_text(again.layout()), second);
    EXPECT_EQ(again.kill_with(SIGINT), 0) << "SIGINT (Ctrl+C in its terminal): a clean exit";
}

TEST(WindowSession, AFailedAutosaveKeepsTheLastFileByteForByte) {
    REQUIRE_X();
    RunningTutor t(xserver, "", "failed_save");
    ASSERT_TRUE(t.started()) << t.err();
    const std::string first = drag_shininess(t, 40);
    ASSERT_TRUE(wait_saved(t, first)) << t.session_text();
    const std::string good = t.session_text();
    // The save's temporary file cannot be made: a directory has its name (what a full disk or
    // a read-only directory would do, and root is not stopped by permissions).
    const std::string tmp = t.config_dir() + "/gltutor/session.json.tmp-" + std::to_string(t.pid());
    std::filesystem::create_directories(tmp);
    const std::string second = drag_shininess(t, 40);
    ASSERT_TRUE(t.wait_layout([](const json& j) {
        return j["status"].get<std::string>().find("The session was not saved") != std::string::npos;
    })) << t.layout()["status"];
    EXPECT_NE(t.layout()["status"].get<std::string>().find("session.json"), std::string::npos);
    EXPECT_EQ(t.session_text(), good) << "the last good session, byte for byte";
    // Saving works again: the next change is saved.
    std::filesystem::remove(tmp);
    const std::string third = drag_shininess(t, 40);
    EXPECT_TRUE(wait_saved(t, third)) << t.session_text();
    EXPECT_EQ(t.quit(), 0);
    EXPECT_EQ(saved_shininess(t.session_text()), third);
}

// Two windows on one session file (two X servers, so that neither covers the other): the
// second says so at start and keeps its work beside the first's; closing both loses neither.
TEST(WindowSession, TwoWindowsKeepEachItsOwnWork) {
    REQUIRE_X();
    XServer second_server;
    ASSERT_TRUE(second_server.ok());
    const std::string config = temp_dir() + "/two-windows-config";
    std::filesystem::remove_all(config);
    RunningTutor a(xserver, "", "two_a", "", config);
    ASSERT_TRUE(a.started()) << a.err();
    ASSERT_TRUE(a.wait_layout([](const json& j) { return j.contains("status"); }));
    EXPECT_EQ(a.layout()["status"], "");
    RunningTutor b(second_server, "", "two_b", "", config);
    ASSERT_TRUE(b.started()) << b.err();
    const std::string note = b.layout()["status"];
    EXPECT_NE(note.find("Another gltutor window owns"), std::string::npos) << note;
    EXPECT_NE(note.find("session-2.json"), std::string::npos) << note;
    const std::string in_a = drag_shininess(a, 30);
    const std::string in_b = drag_shininess(b, 70);
    ASSERT_NE(in_a, in_b);
    EXPECT_TRUE(wait_saved(a, in_a, "session.json")) << a.session_text();
    EXPECT_TRUE(wait_saved(b, in_b, "session-2.json")) << b.session_text("session-2.json");
    EXPECT_EQ(a.quit(), 0);
    EXPECT_EQ(b.quit(), 0);
    EXPECT_EQ(saved_shininess(a.session_text("session.json")), in_a) << "the first window's work";
    EXPECT_EQ(saved_shininess(a.session_text("session-2.json")), in_b) << "the second window's work";
}
