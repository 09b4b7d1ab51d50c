// window_signals.h: SIGTERM, SIGINT and SIGHUP (a shutdown, Ctrl+C, a logout or a closed
// terminal) end the window's event loop cleanly, so that it saves the session and exits.
//
// Touches the process's signal mask and one thread of its own. No handler runs inside the
// interrupted code: the three signals are blocked in every thread and taken by a thread that
// waits for them (sigwait), which notes the signal and wakes the event loop through `wake`
// (glfwPostEmptyEvent, which GLFW lets any thread call). Nothing async-signal-unsafe can then
// run at a signal's moment.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

namespace gt {

class StopSignals {
public:
    // Blocks the signals in this thread and in every thread started after it (so construct it
    // before the GL driver starts its own), then waits for them.
    explicit StopSignals(std::function<void()> wake);
    // Ends the waiting thread; `wake` is never called after this returns. The signals stay
    // blocked: one that arrives during shutdown waits, and the process still exits cleanly.
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    // The signal received (SIGTERM...), or 0.
    int received() const { return received_.load(); }

private:
    std::function<void()> wake_;
    std::atomic<int> received_{0};
    std::mutex mutex_;
    bool stopping_ = false;  // under mutex_
    std::thread thread_;
};

}  // namespace gt
