// session_writer.cpp: see session_writer.h.
#include "core/state/session_writer.h"

#include <exception>
#include <utility>

namespace gt {

SessionWriter::SessionWriter(const SessionStore& store, std::function<void()> on_written)
    : store_(store), on_written_(std::move(on_written)), thread_([this] { run(); }) {}

SessionWriter::~SessionWriter() {
    {
        std::lock_guard lock(m_);
        stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
}

void SessionWriter::submit(std::string json) {
    {
        std::lock_guard lock(m_);
        if (waiting_) ++coalesced_;
        waiting_ = std::move(json);
    }
    cv_.notify_all();
}

void SessionWriter::flush() {
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return !waiting_ && !writing_; });
}

std::vector<SessionWriter::Outcome> SessionWriter::take_outcomes() {
    std::lock_guard lock(m_);
    return std::exchange(outcomes_, {});
}

int SessionWriter::writes() const {
    std::lock_guard lock(m_);
    return writes_;
}

int SessionWriter::coalesced() const {
    std::lock_guard lock(m_);
    return coalesced_;
}

void SessionWriter::run() {
    std::unique_lock lock(m_);
    for (;;) {
        cv_.wait(lock, [&] { return waiting_ || stop_; });
        if (!waiting_) return;  // stopping, and nothing left to write
        std::string json = std::move(*waiting_);
        waiting_.reset();
        writing_ = true;
        lock.unlock();
        Outcome o;
        try {
            store_.save_text(json);
        } catch (const std::exception& e) {
            o.ok = false;
            o.error = e.what();
        }
        lock.lock();
        writing_ = false;
        if (o.ok) ++writes_;
        outcomes_.push_back(std::move(o));
        cv_.notify_all();  // flush() waits for this
        if (on_written_) {
            lock.unlock();
            on_written_();
            lock.lock();
        }
    }
}

}  // namespace gt
