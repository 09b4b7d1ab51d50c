// background_job.h: one piece of work (a model or a lesson being read) run off the UI thread,
// with its progress, a cancel request, and its result or its error taken back on the UI thread.
//
// Touches only what its work function touches; that function must own (or share) everything
// it uses, since it runs on another thread: it gets a Progress to report to and to check.
// Three ways to run, one interface:
//   Thread    a std::thread starts at once (the desktop window);
//   Deferred  the work runs on the calling thread at the first poll() after start, so a UI can
//             draw its progress bar first (the web page, built without pthreads);
//   Inline    the work runs inside the constructor (offscreen tests and tools, as before).
// The destructor cancels the work and waits for it: the work checks its Progress at least every
// tenth of a second, so a window closed while a model loads closes at once.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "core/jobs/progress.h"

namespace gt {

enum class JobMode { Thread, Deferred, Inline };

class BackgroundJob {
  public:
    using Work = std::function<void(Progress&)>;
    // on_done (may be empty) is called on the worker thread when the work has ended (a way to
    // wake a UI loop that sleeps in its event wait).
    BackgroundJob(JobMode mode, Work work, std::function<void()> on_done = {});
    ~BackgroundJob();
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    // Deferred: runs the work now if it has not run. Otherwise nothing.
    void poll();
    // The work has ended (finished, failed or seen its cancel): finished() and error() say how.
    bool done() const { return done_.load(std::memory_order_acquire); }
    // After done(): the work threw (Cancelled included); nullptr when it returned.
    std::exception_ptr error() const { return done() ? error_ : nullptr; }
    // After done(): the error's one line ("" when none, "cancelled" when it was cancelled).
    std::string error_text() const;
    bool was_cancelled() const;
    double fraction() const { return progress_.fraction(); }
    void cancel() { progress_.cancel(); }
    bool cancel_requested() const { return progress_.cancelled(); }

  private:
    void run();
    Work work_;
    std::function<void()> on_done_;
    Progress progress_;
    std::exception_ptr error_;
    std::atomic<bool> done_{false};
    bool ran_ = false;  // Deferred: the work has been run
    std::thread thread_;
};

}  // namespace gt
