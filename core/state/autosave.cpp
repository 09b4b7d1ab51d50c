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
    store_.save_text(json);
    written_ = json;
    ++saves_;
}

std::optional<std::string> Autosave::save_if_due(double now) {
    if (!debounce_.due(now)) return std::nullopt;
    debounce_.clear();  // a failure waits for the next change: no retry loop on a full disk
    const std::string json = session_to_json(seen_);
    if (json == written_) return std::nullopt;  // an edit undone: the file already says this
    try {
        write(json);
        failing_ = false;
    } catch (const std::exception& e) {
        const bool first = !failing_;
        failing_ = true;
        if (first)
            return std::string("The session was not saved (the last saved one is kept; saving again at the next "
                               "change): ") + e.what();
    }
    return std::nullopt;
}

void Autosave::save_now() {
    debounce_.clear();
    const std::string json = session_to_json(seen_);
    if (json != written_) write(json);
}

}  // namespace gt
