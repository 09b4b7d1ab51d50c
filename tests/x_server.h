// x_server.h: a virtual X server owned by one test, and waiting for an event with a deadline.
//
// Each test that needs X starts its own Xvfb; -displayfd lets the server pick a free display
// number itself, atomically, so tests running in parallel never share or race for one (as
// xvfb-run -a can, between looking for a free number and taking it).
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <thread>

namespace gt::test {

inline bool on_path(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// Waits for the event itself, never for a time: polls until pred() holds. The deadline is
// generous (a loaded machine under a sanitizer is slow) and only ends a wait that failed.
constexpr double kEventDeadlineSeconds = 60;
inline bool wait_until(const std::function<bool()>& pred, double seconds = kEventDeadlineSeconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (pred()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
    return pred();
}

class XServer {
  public:
    XServer() {
        int fds[2];
        if (::pipe(fds) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            ::close(fds[0]);
            const std::string fd = std::to_string(fds[1]);
            ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24",
                     "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
            ::_exit(127);
        }
        ::close(fds[1]);
        char buf[32] = {};
        size_t n = 0;
        while (n < sizeof buf - 1) {  // Xvfb writes "N\n" when it is ready
            const ssize_t r = ::read(fds[0], buf + n, sizeof buf - 1 - n);
            if (r <= 0) break;
            n += static_cast<size_t>(r);
            if (std::memchr(buf, '\n', n)) break;
        }
        ::close(fds[0]);
        if (n > 0) display_ = ":" + std::string(buf, std::strcspn(buf, "\n"));
    }
    ~XServer() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    XServer(const XServer&) = delete;
    XServer& operator=(const XServer&) = delete;
    bool ok() const { return !display_.empty(); }
    const std::string& display() const { return display_; }

  private:
    pid_t pid_ = -1;
    std::string display_;
};

}  // namespace gt::test
