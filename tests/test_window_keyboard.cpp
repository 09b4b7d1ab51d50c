// test_window_keyboard.cpp: the real window (GLFW, GLX) under a virtual X server, driven from
// the keyboard alone with xdotool: Tab puts a focus on a number of the code and Up changes that
// number, and only it, by its step (the layout JSON's spans and the state saved at exit say so);
// Shift+Tab goes back; F10 and Alt give the menu bar the keyboard and the arrows walk it; and a
// screenshot of the focus ring in both themes (F5 is lecture mode), kept in keyboard-shots/ of
// the build directory to be looked at. Keys the window takes itself (Tab, the arrows for the
// code, F10, F5) arrive through GLFW's callback and need no holding; keys that only ImGui reads
// (the arrows in a menu) are held until the window shows their effect, since ImGui 1.86 reads
// the keys' state once per frame. Every wait is for the event itself (running_tutor.h).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <filesystem>

#include "core/image/image.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "running_tutor.h"
#include <imgui.h>

#include "ui/command_window.h"
#include "ui/edit.h"
#include "ui/theme.h"

using namespace gt;
using namespace gt::test;

namespace {

// Every tutor these tests start keeps its session under XDG_CONFIG_HOME: this test's own.
const bool kConfigIsolated = [] {
    ::setenv("XDG_CONFIG_HOME", (temp_dir() + "/xdg-config").c_str(), 1);
    return true;
}();

bool alive(RunningTutor& t) { return ::waitpid(t.pid(), nullptr, WNOHANG) == 0; }

std::string focus_key(const json& j) {
    const json& f = j["focus"];
    return f.is_null() ? "" : f["path"].get<std::string>() + "#" + std::to_string(f["component"].get<int>());
}

std::map<std::string, std::string> span_texts(const json& j) {
    std::map<std::string, std::string> m;
    for (const json& s : j["spans"]) m[s["path"].get<std::string>() + "#" + std::to_string(s["component"].get<int>())] = s["text"];
    return m;
}

bool menu_open(const json& j, const std::string& label) {
    for (const json& m : j["menus"])
        if (m["label"] == label) return m["open"].get<bool>();
    return false;
}

// Which menu of the bar the keyboard's highlight is on, -1 when none.
int nav_index(const json& j) {
    for (size_t i = 0; i < j["menus"].size(); ++i)
        if (j["menus"][i].value("nav", false)) return static_cast<int>(i);
    return -1;
}

int nav_index_of(const json& j, const std::string& label) {
    for (size_t i = 0; i < j["menus"].size(); ++i)
        if (j["menus"][i]["label"] == label) return static_cast<int>(i);
    return -1;
}

bool any_menu_open(const json& j) {
    for (const json& m : j["menus"])
        if (m["open"].get<bool>()) return true;
    return false;
}

// Pixels of colour `c` (within 24 of it, summed over the channels) in the band around `rect`
// where the focus ring lies, outside the number's own glyphs.
int ring_pixels(const Image& img, const json& rect, unsigned c) {
    const int cr = c >> IM_COL32_R_SHIFT & 0xff, cg = c >> IM_COL32_G_SHIFT & 0xff, cb = c >> IM_COL32_B_SHIFT & 0xff;
    const float x0 = rect[0], y0 = rect[1], w = rect[2], h = rect[3];
    int n = 0;
    for (int y = static_cast<int>(y0) - 6; y <= static_cast<int>(y0 + h) + 6; ++y)
        for (int x = static_cast<int>(x0) - 6; x <= static_cast<int>(x0 + w) + 6; ++x) {
            if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
            if (x > x0 + 1 && x < x0 + w - 1 && y > y0 + 1 && y < y0 + h - 1) continue;
            const uint8_t* p = img.at(x, y);
            n += std::abs(p[0] - cr) + std::abs(p[1] - cg) + std::abs(p[2] - cb) <= 24;
        }
    return n;
}

void keep(const Image& img, const std::string& name) {
    const std::string dir = std::string(GLTUTOR_BINARY_DIR) + "/keyboard-shots";
    std::filesystem::create_directories(dir);
    write_png(dir + "/" + name + ".png", img);
}

}  // namespace

TEST(WindowKeyboard, TabThenUpChangesExactlyTheFocusedNumberByItsStepAndShiftTabGoesBack) {
    REQUIRE_X();
    RunningTutor tutor(xserver, "--fresh --window-size 1280x800", "kbd_step");
    ASSERT_TRUE(tutor.started()) << tutor.err();
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return !j["spans"].empty(); }));
    // The pointer over the world view: nothing in the code is hovered.
    const json start = tutor.layout();
    tutor.mouse(cx(start["world"]), cy(start["world"]));
    EXPECT_TRUE(start["focus"].is_null());
    // Tab: a key sent before the window has the keyboard is lost, so again until one arrives.
    ASSERT_TRUE(tutor.press_until("Tab", [&] { return !tutor.layout()["focus"].is_null(); }));
    const json focused = tutor.layout();
    const std::string key = focus_key(focused);
    const std::string path = focused["focus"]["path"];
    const int component = focused["focus"]["component"];
    ASSERT_EQ(focused["focus"]["kind"], "number") << key;
    const ParamDesc& p = *find_param(path);
    const std::map<std::string, std::string> before = span_texts(focused);
    ASSERT_TRUE(before.count(key)) << key << " is a span of the code";
    // Up: one step, one undo step, and that number's text alone changes.
    tutor.key("Up");
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return j["undo_depth"] == 1; })) << tutor.err();
    ASSERT_TRUE(tutor.wait_layout([&](const json& j) { return span_texts(j).at(key) != before.at(key); }));
    const json after = tutor.layout();
    EXPECT_EQ(focus_key(after), key) << "the focus stays";
    for (const auto& [k, text] : span_texts(after)) {
        if (k != key) {
            EXPECT_EQ(text, before.at(k)) << k << " changed too";
        }
    }
    EXPECT_NEAR(std::stof(span_texts(after).at(key)) - std::stof(before.at(key)), p.step, 1e-3f) << key;
    // Tab on, Shift+Tab back to it.
    tutor.key("Tab");
    ASSERT_TRUE(tutor.wait_layout([&](const json& j) { return !focus_key(j).empty() && focus_key(j) != key; }));
    tutor.key("shift+Tab");
    ASSERT_TRUE(tutor.wait_layout([&](const json& j) { return focus_key(j) == key; })) << "Shift+Tab goes back";
    EXPECT_EQ(tutor.layout()["undo_depth"], 1) << "moving the focus edits nothing";
    // Esc leaves the focus (and does not quit); the next Esc quits, and the state it saved has
    // that number, and only it, one step up.
    tutor.key("Escape");
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return j["focus"].is_null(); }));
    EXPECT_TRUE(alive(tutor));
    EXPECT_EQ(tutor.quit(), 0);
    const Scene saved = scene_from_json(tutor.saved_state().dump(), "saved", Tutor::LightMaterial);
    const Scene initial = default_scene(Tutor::LightMaterial);
    int changed = 0;
    for (const ParamDesc& q : param_table()) {
        if (q.kind == ParamKind::String) continue;
        for (int k = 0; k < (q.kind == ParamKind::Float ? q.count : 1); ++k) {
            const float a = ui::param_value(initial, q, k), b = ui::param_value(saved, q, k);
            if (a == b) continue;
            ++changed;
            EXPECT_EQ(q.path, path);
            EXPECT_EQ(k, component);
            EXPECT_NEAR(b - a, p.step, 1e-5f) << q.path << "[" << k << "]";
        }
    }
    EXPECT_EQ(changed, 1);
}

TEST(WindowKeyboard, F10AndAltOpenTheMenuBarAndTheArrowsWalkIt) {
    REQUIRE_X();
    RunningTutor tutor(xserver, "--fresh --window-size 1280x800", "kbd_menu");
    ASSERT_TRUE(tutor.started()) << tutor.err();
    ASSERT_TRUE(tutor.press_until("F10", [&] { return tutor.layout().value("menu_keyboard", false); }));
    EXPECT_FALSE(any_menu_open(tutor.layout())) << "F10 highlights the bar; no menu opens yet";
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return nav_index(j) == 0; })) << "on File, as desktops start";
    // ImGui's keyboard navigation reads these: held until the window shows their effect (a held
    // key repeats, so it may go further than one menu).
    ASSERT_TRUE(tutor.hold_key_until("Right", [&] { return nav_index(tutor.layout()) > 0; })) << "Right walks the bar";
    const std::string walked_to = tutor.layout()["menus"][nav_index(tutor.layout())]["label"];
    ASSERT_TRUE(tutor.hold_key_until("Down", [&] { return any_menu_open(tutor.layout()); })) << "Down opens it";
    EXPECT_TRUE(menu_open(tutor.layout(), walked_to)) << walked_to;
    // Left, in an open menu: the menu before it (ImGui 1.86 closes the one open and highlights
    // the one before; Down opens that).
    const int at = nav_index_of(tutor.layout(), walked_to);
    ASSERT_TRUE(tutor.hold_key_until("Left", [&] {
        const json j = tutor.layout();
        return !any_menu_open(j) && nav_index(j) != at;
    })) << "Left walks back";
    if (nav_index(tutor.layout()) < 0) {  // past File, onto a tutor's tab: back onto the menus
        ASSERT_TRUE(tutor.hold_key_until("Right", [&] { return nav_index(tutor.layout()) >= 0; }));
    }
    const std::string back_to = tutor.layout()["menus"][nav_index(tutor.layout())]["label"];
    ASSERT_TRUE(tutor.hold_key_until("Down", [&] { return menu_open(tutor.layout(), back_to); })) << back_to;
    // The open menu's items are the table's rows.
    int rows = 0;
    const json open_menu = tutor.layout();
    for (const json& it : open_menu["menu_items"]) rows += it["menu"] == back_to && !it["action"].get<std::string>().empty();
    EXPECT_GT(rows, 0) << back_to << "'s items are the table's rows";
    // Esc closes the menu and gives the keyboard back; it does not quit.
    ASSERT_TRUE(tutor.hold_key_until("Escape", [&] { return !any_menu_open(tutor.layout()); })) << "Esc closes it";
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return !j.value("menu_keyboard", true); }));
    EXPECT_TRUE(alive(tutor)) << "Esc in a menu does not quit";
    // On the bar with no menu open, Esc leaves it, and does not quit either.
    tutor.key("F10");
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return j.value("menu_keyboard", false); }));
    ASSERT_TRUE(tutor.hold_key_until("Escape", [&] { return !tutor.layout().value("menu_keyboard", true); }));
    EXPECT_TRUE(alive(tutor)) << "Esc on the menu bar does not quit";
    // Alt alone, as desktop toolkits do; again: back.
    tutor.key("alt");
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return j.value("menu_keyboard", false); })) << "Alt";
    tutor.key("alt");
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return !j.value("menu_keyboard", true); })) << "Alt again";
    EXPECT_TRUE(alive(tutor));
}

TEST(WindowKeyboard, TheFocusRingShowsInBothThemes) {
    REQUIRE_X();
    RunningTutor tutor(xserver, "--fresh --window-size 1280x800", "kbd_ring");
    ASSERT_TRUE(tutor.started()) << tutor.err();
    ASSERT_TRUE(tutor.wait_layout([](const json& j) { return !j["spans"].empty(); }));
    const json start = tutor.layout();
    tutor.mouse(cx(start["world"]), cy(start["world"]));
    for (const bool lecture : {false, true}) {
        SCOPED_TRACE(lecture ? "lecture" : "desk");
        const unsigned ring = ui::focus_ring_colour(ui::code_palette(lecture));
        ASSERT_TRUE(tutor.wait_idle());
        const Image plain = tutor.screenshot(lecture ? "lecture_plain" : "desk_plain");
        ASSERT_TRUE(tutor.press_until("Tab", [&] { return !tutor.layout()["focus"].is_null(); }));
        const json rect = tutor.layout()["focus"]["rect"];
        // Half the perimeter at least, in pixels of the ring's own colour (its antialiased edges
        // are not counted).
        const int threshold = static_cast<int>(rect[2].get<double>() + rect[3].get<double>());
        // The frame with the ring is on screen once its pixels are there.
        const Image shot = tutor.screenshot_when(lecture ? "lecture_focus" : "desk_focus", [&](const Image& img) {
            return ring_pixels(img, rect, ring) - ring_pixels(plain, rect, ring) > threshold;
        });
        EXPECT_GT(ring_pixels(shot, rect, ring) - ring_pixels(plain, rect, ring), threshold);
        keep(shot, lecture ? "window_focus_ring_lecture" : "window_focus_ring_desk");
        if (!lecture) {
            tutor.key("Escape");  // the focus goes; then F5: lecture mode
            ASSERT_TRUE(tutor.wait_layout([](const json& j) { return j["focus"].is_null(); }));
            tutor.key("F5");
            ASSERT_TRUE(tutor.wait_layout([](const json& j) { return j["lecture"].get<bool>(); }));
        }
    }
}
