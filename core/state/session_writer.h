// session_writer.h: the session's file written on a worker thread, so the UI thread only
// serialises it (the write, with its fsyncs, took 13 ms of the UI thread's time per save).
//
// Touches only the SessionStore it is given (whose save_text writes atomically: temporary
// file, fsync, rename, fsync of the directory), from its one worker thread. A text submitted
// while another is being written waits; a newer one replaces a waiting one (saves coalesce:
// only the latest session matters). flush() and the destructor wait until everything submitted
// is on disk (or failed), so a window that quits loses nothing.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/state/session_store.h"

namespace gt {

class SessionWriter {
  public:
    // on_written (may be empty) is called on the worker after each write, done or failed (a
    // way to wake a UI loop asleep in its event wait).
    explicit SessionWriter(const SessionStore& store, std::function<void()> on_written = {});
    ~SessionWriter();  // writes what waits, then stops
    SessionWriter(const SessionWriter&) = delete;
    SessionWriter& operator=(const SessionWriter&) = delete;

    void submit(std::string json);
    // Waits until what was submitted has been written or has failed.
    void flush();

    struct Outcome {
        bool ok = true;
        std::string error;  // one line naming the file, when !ok
    };
    // The writes that ended since the last call, in order.
    std::vector<Outcome> take_outcomes();
    int writes() const;        // files written
    int coalesced() const;     // texts replaced by a newer one before they were written

  private:
    void run();
    const SessionStore& store_;
    std::function<void()> on_written_;
    mutable std::mutex m_;
    std::condition_variable cv_;
    std::optional<std::string> waiting_;
    bool writing_ = false, stop_ = false;
    std::vector<Outcome> outcomes_;
    int writes_ = 0, coalesced_ = 0;
    std::thread thread_;  // last: started once the rest is ready
};

}  // namespace gt
