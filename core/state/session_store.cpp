// session_store.cpp: claiming a session file with flock() and writing it atomically.
#include "core/state/session_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "core/image/image.h"

namespace gt {

namespace {

constexpr int kMaxSlots = 9;

// The lock file's descriptor, held with an exclusive flock, or -1 with errno (EWOULDBLOCK: held
// by another process). A lock file beside the session rather than the session itself: every
// save renames a new file over the session, and a lock on the old one would lock nothing.
int lock(const std::string& session_path) {
    const std::string lock_path = session_path + ".lock";
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) return -1;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd);
        errno = err;
        return -1;
    }
    return fd;
}

}  // namespace

std::string session_slot_path(const std::string& primary, int n) {
    const std::filesystem::path p(primary);
    return (p.parent_path() / (p.stem().string() + "-" + std::to_string(n) + p.extension().string())).string();
}

SessionStore SessionStore::claim(const std::string& primary) {
    SessionStore s;
    s.primary_ = primary;
    if (primary.empty()) {
        s.note_ = "The session is not kept: neither XDG_CONFIG_HOME nor HOME is set.";
        return s;
    }
    const std::filesystem::path dir = std::filesystem::path(primary).parent_path();
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
    if (ec) {
        s.note_ = "The session is not kept: " + dir.string() + ": cannot create: " + ec.message();
        return s;
    }
    for (int n = 1; n <= kMaxSlots; ++n) {
        const std::string path = n == 1 ? primary : session_slot_path(primary, n);
        const int fd = lock(path);
        if (fd >= 0) {
            s.lock_fd_ = fd;
            s.path_ = path;
            if (n > 1)
                s.note_ = "Another gltutor window owns " + primary + ": this window keeps its session in " +
                          std::filesystem::path(path).filename().string() + " beside it.";
            return s;
        }
        if (errno != EWOULDBLOCK) {
            s.note_ = "The session is not kept: " + path + ".lock: " + std::strerror(errno);
            return s;
        }
    }
    s.note_ = "The session is not kept: " + std::to_string(kMaxSlots) + " gltutor windows already keep theirs beside " +
              primary + ".";
    return s;
}

SessionStore::SessionStore(SessionStore&& o) noexcept
    : primary_(std::move(o.primary_)), path_(std::move(o.path_)), note_(std::move(o.note_)),
      lock_fd_(std::exchange(o.lock_fd_, -1)) {}

SessionStore& SessionStore::operator=(SessionStore&& o) noexcept {
    if (this != &o) {
        if (lock_fd_ >= 0) ::close(lock_fd_);
        primary_ = std::move(o.primary_);
        path_ = std::move(o.path_);
        note_ = std::move(o.note_);
        lock_fd_ = std::exchange(o.lock_fd_, -1);
    }
    return *this;
}

SessionStore::~SessionStore() {
    if (lock_fd_ >= 0) ::close(lock_fd_);  // closing the last descriptor releases the flock
}

std::string SessionStore::restore_from() const {
    std::error_code ec;
    if (!path_.empty() && std::filesystem::exists(path_, ec)) return path_;
    if (!primary_.empty() && std::filesystem::exists(primary_, ec)) return primary_;
    return "";
}

void SessionStore::save(const Session& s) const { save_text(session_to_json(s)); }

void SessionStore::save_text(const std::string& json) const {
    if (!owns()) return;
    write_file_atomic(path_, json);
}

}  // namespace gt
