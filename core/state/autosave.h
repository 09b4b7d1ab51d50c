// autosave.h: the session written shortly after each change, never on every event of a drag.
//
// Touches nothing but the SessionStore it is given. Time is passed in (seconds on any steady
// clock), so tests drive it with a fake clock. A change starts a quiet period; each further
// change restarts it; the session is saved once it has been quiet for kQuietSeconds, or at the
// latest kMaxDelaySeconds after the first unsaved change (an orbiting light changes the scene
// every frame and would otherwise never be quiet).
//
// In the background (the window): the session is serialised on the caller's thread, which is
// cheap, and written by a SessionWriter's worker (core/state/session_writer.h); a save that
// falls due while the last is still being written replaces any that waits; a failure is told
// at the next save_if_due; save_now waits until the file is on disk.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/state/session_store.h"
#include "core/state/session_writer.h"
#include "core/state/state_json.h"

namespace gt {

// "Changed at t, save after a quiet period": when, not what.
class SaveDebounce {
public:
    static constexpr double kQuietSeconds = 1.0;
    static constexpr double kMaxDelaySeconds = 5.0;
    explicit SaveDebounce(double quiet = kQuietSeconds, double max_delay = kMaxDelaySeconds)
        : quiet_(quiet), max_delay_(max_delay) {}

    void changed(double now);
    bool pending() const { return first_ >= 0; }
    // When the save is due (only while pending()).
    double due_at() const;
    bool due(double now) const { return pending() && now >= due_at(); }
    void clear() { first_ = last_ = -1; }

private:
    double quiet_, max_delay_;
    double first_ = -1, last_ = -1;  // the first and the last unsaved change
};

class Autosave {
public:
    // `initial`: the session as the window starts (it counts as unchanged).
    Autosave(const SessionStore& store, const Session& initial) : store_(store), seen_(initial) {}
    // Writes on a worker thread (see above); on_written as SessionWriter's.
    struct Background {
        std::function<void()> on_written;
    };
    Autosave(const SessionStore& store, const Session& initial, Background bg);

    // Called after each frame with the session it shows; notes a change.
    void observe(const Session& s, double now);
    // Seconds from `now` until a save is due (0: now), or nullopt when nothing waits: the
    // platform's event wait ends then.
    std::optional<double> wait(double now) const;
    // Saves if due. Returns a message for the status line, once per run of failures (the first
    // failure after a good save); nullopt otherwise. A failed save keeps the file as it was and
    // is tried again on the next change. In the background the message comes from the first
    // call after the worker failed (call it after each wake-up).
    std::optional<std::string> save_if_due(double now);
    // Saves now if anything is unsaved, or if nothing was ever saved (the window is closing).
    // Throws std::runtime_error with one line.
    void save_now();

    bool failing() const { return failing_; }
    int saves() const { return saves_ + (writer_ ? writer_->writes() : 0); }  // files written
    const SessionWriter* writer() const { return writer_.get(); }

private:
    void write(const std::string& json);
    std::optional<std::string> take_failure();  // the worker's outcomes, as save_if_due reports them
    std::optional<std::string> failure_message(const std::string& what);
    const SessionStore& store_;
    Session seen_;
    SaveDebounce debounce_;
    std::optional<std::string> written_;  // the text last written
    bool failing_ = false;
    int saves_ = 0;
    std::unique_ptr<SessionWriter> writer_;  // last: its worker ends first
};

}  // namespace gt
