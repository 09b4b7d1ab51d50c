// running_tutor.h: the real window under a test's own X server, driven as a student drives it.
//
// A RunningTutor starts build/gltutor in an XServer with GLTUTOR_LAYOUT_FILE (where its
// numbers, menus and dialogs are), its own XDG_CONFIG_HOME (the session it keeps), and
// --save-state-on-exit; xdotool sends it keys and the pointer. Every wait is for the event
// itself with a generous deadline (x_server.h). Shared by the window test files.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "core/image/image.h"
#include "test_helpers.h"
#include "x_server.h"

namespace gt::test {

using nlohmann::json;

inline void pause_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// The tutor running in the virtual server.
class RunningTutor {
public:
    // env: more VAR=value settings for the tutor's environment.
    // config_dir: its XDG_CONFIG_HOME when two tutors share one (else its own).
    RunningTutor(const XServer& x, const std::string& args, const std::string& name, const std::string& env = "",
                 const std::string& config_dir = "")
        : x_(x) {
        dir_ = temp_dir() + "/" + name;
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
        layout_path_ = dir_ + "/layout.json";
        state_path_ = dir_ + "/state.json";
        // Its own XDG_CONFIG_HOME: the session one tutor saves is never another's to restore.
        config_dir_ = config_dir.empty() ? dir_ + "/xdg-config" : config_dir;
        const std::string cmd = "exec env " + env + " DISPLAY=" + x.display() + " XDG_CONFIG_HOME=" + config_dir_ +
                                " GLTUTOR_LAYOUT_FILE=" + layout_path_ +
                                " " + gltutor() + " --save-state-on-exit " + state_path_ + " " + args +
                                " >" + dir_ + "/out.txt 2>" + dir_ + "/err.txt";
        pid_ = ::fork();
        if (pid_ == 0) {
            ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
            ::_exit(127);
        }
    }
    ~RunningTutor() {
        if (pid_ > 0 && !exited_) {
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
        }
    }

    bool started() {
        return wait_until([&] { return std::filesystem::exists(layout_path_) && !window().empty(); });
    }
    json layout() {
        try {
            return json::parse(slurp(layout_path_));
        } catch (...) {
            return json::object();
        }
    }
    bool wait_layout(const std::function<bool(const json&)>& pred, double seconds = kEventDeadlineSeconds) {
        return wait_until([&] {
            const json j = layout();
            return !j.empty() && pred(j);
        }, seconds);
    }
    std::string window() {
        if (window_.empty()) {
            RunResult r = run("DISPLAY=" + x_.display() + " xdotool search --name '^gltutor$'");
            if (r.status == 0 && !r.out.empty()) window_ = r.out.substr(0, r.out.find('\n'));
        }
        return window_;
    }
    void xdo(const std::string& args) {
        const RunResult r = run("DISPLAY=" + x_.display() + " xdotool " + args);
        EXPECT_EQ(r.status, 0) << "xdotool " << args << ": " << r.err;
    }
    void mouse(float x, float y) { xdo("mousemove --window " + window() + " " + std::to_string(static_cast<int>(x)) + " " + std::to_string(static_cast<int>(y))); }
    void key(const std::string& k) { xdo("key " + k); }
    Image screenshot(const std::string& name) {
        const std::string path = dir_ + "/" + name + ".png";
        const RunResult r = run("DISPLAY=" + x_.display() + " import -window " + window() + " png:" + path);
        EXPECT_EQ(r.status, 0) << r.err;
        return read_png(path);
    }
    // The window's pixels once `pred` holds for them: the frame a change asked for has been
    // drawn and swapped (the layout file is written before the swap, so it can be ahead).
    Image screenshot_when(const std::string& name, const std::function<bool(const Image&)>& pred) {
        Image img;
        wait_until([&] {
            img = screenshot(name);
            return pred(img);
        });
        return img;
    }
    // Holds a key down until `pred` holds, then releases it. ImGui 1.86 reads a key's state
    // once per frame, so a press and release between two frames of a busy tutor would be lost;
    // held, it cannot be, however slow the frames.
    bool hold_key_until(const std::string& k, const std::function<bool()>& pred) {
        xdo("keydown " + k);
        const bool ok = wait_until(pred);
        xdo("keyup " + k);
        return ok;
    }
    // Presses a shortcut again until `pred` holds: a key that arrives before the window has
    // the focus is lost, and one that arrives while ImGui still counts a text field as active
    // (up to a frame after a dialog closed) is text, not a command. Only for keys that are
    // harmless to press twice.
    bool press_until(const std::string& k, const std::function<bool()>& pred) {
        return wait_until([&] {
            key(k);
            return wait_until(pred, 2);
        });
    }
    // The window is idle: no frame for a second and the process asleep (in glfwWaitEvents).
    bool wait_idle() {
        int last = -1;
        auto since = std::chrono::steady_clock::now();
        return wait_until([&] {
            const int f = layout().value("frame", -1);
            const auto now = std::chrono::steady_clock::now();
            if (f != last) {
                last = f;
                since = now;
                return false;
            }
            return now - since >= std::chrono::seconds(1) && process_state() == 'S';
        });
    }
    char process_state() {
        std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
        const std::string st((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const size_t p = st.rfind(')');
        return p == std::string::npos || p + 2 >= st.size() ? '?' : st[p + 2];
    }
    // Esc with the inspector open closes it, and the window stays.
    bool escape_closes_inspector() {
        key("Escape");
        return wait_layout([](const json& j) { return j["inspector"][2].get<float>() == 0; }) &&
               ::waitpid(pid_, nullptr, WNOHANG) == 0;
    }
    // Esc, then the exit status and the saved state.
    int quit() {
        key("Escape");
        int status = -1;
        wait_until([&] { return ::waitpid(pid_, &status, WNOHANG) == pid_; });
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    // Sends a signal (SIGKILL: a crash; SIGTERM: a shutdown), then the exit status, or -1 when
    // the signal killed it.
    int kill_with(int sig) {
        ::kill(pid_, sig);
        int status = -1;
        wait_until([&] { return ::waitpid(pid_, &status, WNOHANG) == pid_; });
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    // The session file it keeps (under its XDG_CONFIG_HOME), "" while there is none.
    std::string session_text(const std::string& name = "session.json") {
        const std::string p = config_dir_ + "/gltutor/" + name;
        return std::filesystem::exists(p) ? slurp(p) : "";
    }
    json saved_state() { return json::parse(slurp(state_path_)); }
    pid_t pid() const { return pid_; }
    std::string err() { return slurp(dir_ + "/err.txt"); }
    const std::string& config_dir() const { return config_dir_; }

private:
    const XServer& x_;
    pid_t pid_ = -1;
    bool exited_ = false;
    std::string dir_, layout_path_, state_path_, window_, config_dir_;
};

#define REQUIRE_X()                                                                          \
    if (!on_path("Xvfb") || !on_path("xdotool") || !on_path("import"))                        \
        GTEST_SKIP() << "needs Xvfb, xdotool and ImageMagick's import (apt-get install xvfb "   \
                        "xdotool imagemagick)";                                               \
    XServer xserver;                                                                          \
    ASSERT_TRUE(xserver.ok()) << "Xvfb did not start"

inline json span_of(const json& layout, const std::string& path, int component) {
    for (const json& s : layout["spans"])
        if (s["path"] == path && s["component"] == component) return s;
    return json();
}

inline float cx(const json& rect) { return rect[0].get<float>() + rect[2].get<float>() / 2; }
inline float cy(const json& rect) { return rect[1].get<float>() + rect[3].get<float>() / 2; }

}  // namespace gt::test
