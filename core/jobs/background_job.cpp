// background_job.cpp: see background_job.h.
#include "core/jobs/background_job.h"

#include <utility>

namespace gt {

BackgroundJob::BackgroundJob(JobMode mode, Work work, std::function<void()> on_done)
    : work_(std::move(work)), on_done_(std::move(on_done)) {
    if (mode == JobMode::Thread) {
        ran_ = true;
        thread_ = std::thread([this] { run(); });
    } else if (mode == JobMode::Inline) {
        poll();
    }
}

BackgroundJob::~BackgroundJob() {
    cancel();
    if (thread_.joinable()) thread_.join();
}

void BackgroundJob::poll() {
    if (ran_) return;
    ran_ = true;
    run();
}

void BackgroundJob::run() {
    try {
        progress_.check();  // cancelled before it began
        work_(progress_);
        progress_.report(1);
    } catch (...) {
        error_ = std::current_exception();
    }
    done_.store(true, std::memory_order_release);
    if (on_done_) on_done_();
}

std::string BackgroundJob::error_text() const {
    if (!error()) return "";
    try {
        std::rethrow_exception(error_);
    } catch (const std::exception& e) {
        return e.what();
    } catch (...) {
        return "unknown error";
    }
}

bool BackgroundJob::was_cancelled() const {
    if (!error()) return false;
    try {
        std::rethrow_exception(error_);
    } catch (const Cancelled&) {
        return true;
    } catch (...) {
        return false;
    }
}

}  // namespace gt
