// autosave.cpp: the debounce and the saves it times.
#include "core/state/autosave.h"

#include <algorithm>
#include <stdexcept>

namespace gt {

void SaveDebounce::changed(double now) {
    if (first_ < 0) first_ = now;
    last_ = now;
}

double SaveDebounce::due_at() const { return std::min(last_ + quiet_, first_ + max_delay_); }

Autosave::Autosave(const SessionStore& store, const Session& initial, Background bg) : store_(store), seen_(initial) {
    if (store_.owns()) writer_ = std::make_unique<SessionWriter>(store_, std::move(bg.on_written));
}

void Autosave::observe(const Session& s, double now) {
    if (s == seen_) return;
    seen_ = s;
    debounce_.changed(now);
}

std::optional<double> Autosave::wait(double now) const {
    if (!debounce_.pending()) return std::nullopt;
    return std::max(0.0, debounce_.due_at() - now);
}

void Autosave::write(const std::string& json) {
    if (!store_.owns()) {  // nowhere to keep it (the note at start said so)
        written_ = json;
        return;
    }
    if (writer_) {
        writer_->submit(json);  // written_ goes back if the worker says it failed
        written_ = json;
        return;
    }
    store_.save_text(json);
    written_ = json;
    ++saves_;
}

std::optional<std::string> Autosave::failure_message(const std::string& what) {
    const bool first = !failing_;
    failing_ = true;
    if (!first) return std::nullopt;
    return std::string("The session was not saved (the last saved one is kept; saving again at the next change): ") +
           what;
}

std::optional<std::string> Autosave::take_failure() {
    if (!writer_) return std::nullopt;
    std::optional<std::string> msg;
    for (const SessionWriter::Outcome& o : writer_->take_outcomes()) {
        if (o.ok) {
            failing_ = false;
            continue;
        }
        written_.reset();  // the file does not say it: the next save writes it again
        if (auto m = failure_message(o.error)) msg = m;
    }
    return msg;
}

std::optional<std::string> Autosave::save_if_due(double now) {
    if (std::optional<std::string> failed = take_failure()) return failed;
    if (!debounce_.due(now)) return std::nullopt;
    debounce_.clear();  // a failure waits for the next change: no retry loop on a full disk
    const std::string json = session_to_json(seen_);
    if (json == written_) return std::nullopt;  // an edit undone: the file already says this
    try {
        write(json);
        failing_ = false;
    } catch (const std::exception& e) {
        return failure_message(e.what());
    }
    return std::nullopt;
}

void Autosave::save_now() {
    debounce_.clear();
    const std::string json = session_to_json(seen_);
    if (json != written_) write(json);
    if (!writer_) return;
    writer_->flush();  // on disk before the window goes
    std::optional<std::string> error;
    for (const SessionWriter::Outcome& o : writer_->take_outcomes()) {
        failing_ = !o.ok;
        if (!o.ok) error = o.error;
    }
    if (failing_) {
        written_.reset();
        throw std::runtime_error(*error);
    }
}

}  // namespace gt
