// session_store.h: the file one window keeps its session in, owned by that window alone.
//
// Touches only files beside the session file: the session (written atomically through
// gt::write_file_atomic) and a lock file "<session>.lock" held with flock(). The operating
// system releases the lock when its owner exits or dies (kill -9, a crash), so a lock is never
// stale. A second window on the same session file does not write it: it takes the next free
// one ("session-2.json", ...), says so, and keeps its own work there.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/state/state_json.h"

namespace gt {

class SessionStore {
public:
    // Claims `primary` (the default session file) or, when another process holds it, the first
    // free of "<stem>-2<ext>" .. "<stem>-9<ext>" beside it. Creates the directory. Never throws:
    // when no file can be claimed (no directory can be made, all taken), owns() is false and
    // note() says why; such a store saves nothing.
    static SessionStore claim(const std::string& primary);

    SessionStore(SessionStore&&) noexcept;
    SessionStore& operator=(SessionStore&&) noexcept;
    ~SessionStore();  // releases the lock

    bool owns() const { return lock_fd_ >= 0; }
    // The file this store writes (empty when it owns none).
    const std::string& path() const { return path_; }
    // The file to restore at start: this store's own if it exists, else the primary (a second
    // window starts from the first one's session); empty when neither exists.
    std::string restore_from() const;
    // For the status line at start: why this is not the primary file, or "" when it is.
    const std::string& note() const { return note_; }

    // Writes the session atomically (temporary file, fsync, rename, fsync of the directory).
    // Throws std::runtime_error with one line naming the file; the previous file is then kept
    // byte for byte. Does nothing when the store owns no file.
    void save(const Session& s) const;
    void save_text(const std::string& json) const;

private:
    SessionStore() = default;
    std::string primary_, path_, note_;
    int lock_fd_ = -1;
};

// "<stem>-<n><ext>" beside `primary`: session.json, 2 -> session-2.json.
std::string session_slot_path(const std::string& primary, int n);

}  // namespace gt
