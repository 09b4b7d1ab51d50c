// window_signals.cpp: the three stop signals, taken by a thread of their own.
#include "app/window_signals.h"

#include <pthread.h>
#include <signal.h>

namespace gt {

namespace {

sigset_t stop_set() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGHUP);
    return set;
}

}  // namespace

StopSignals::StopSignals(std::function<void()> wake) : wake_(std::move(wake)) {
    const sigset_t set = stop_set();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    thread_ = std::thread([this, set] {
        for (;;) {
            int sig = 0;
            if (sigwait(&set, &sig) != 0) continue;
            const std::lock_guard<std::mutex> lock(mutex_);
            if (stopping_) return;
            received_ = sig;
            if (wake_) wake_();
        }
    });
}

StopSignals::~StopSignals() {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    // One of its own signals ends the wait; the thread then sees stopping_ and returns.
    pthread_kill(thread_.native_handle(), SIGTERM);
    thread_.join();
}

}  // namespace gt
