// test_session_store.cpp: nothing lost. The session file one window owns (a lock the OS
// releases when its owner dies), its atomic writes, and the autosave's timing with a fake
// clock: quiet for a second after the last change, never on every event of a drag; a failed
// save keeps the last good file byte for byte and is tried again at the next change. The
// window's writer thread (core/state/session_writer.h): the latest session, whole, by the end.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "core/state/autosave.h"
#include "core/state/session_store.h"
#include "core/state/session_writer.h"
#include "core/state/state_json.h"
#include "test_helpers.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;

namespace {

std::string fresh_dir(const std::string& name) {
    const std::string dir = temp_dir() + "/store-" + name;
    std::filesystem::remove_all(dir);
    return dir;
}

Session edited(float shininess) {
    Session s;
    s.scenes[0].front.shininess = shininess;
    return s;
}

// A process that holds `primary` (the first free slot) until it is killed.
pid_t hold_in_child(const std::string& primary, int ready_fd) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        SessionStore s = SessionStore::claim(primary);
        const char c = s.path() == primary ? '1' : '0';
        if (::write(ready_fd, &c, 1) != 1) ::_exit(1);
        ::pause();
        ::_exit(0);
    }
    return pid;
}

}  // namespace

TEST(SaveDebounce, SavesAfterAQuietSecondNotOnEveryEventOfADrag) {
    SaveDebounce d;
    EXPECT_FALSE(d.pending());
    // A drag: an event every 16 ms for 3 s. Nothing is due while it goes on...
    double t = 10;
    for (int i = 0; i < 180; ++i, t += 0.016) {
        d.changed(t);
        EXPECT_FALSE(d.due(t)) << t;
    }
    // ... and it is due one quiet second after its last event.
    const double last = t - 0.016;
    EXPECT_FALSE(d.due(last + 0.99));
    EXPECT_TRUE(d.due(last + 1.0));
    d.clear();
    EXPECT_FALSE(d.pending());
}

TEST(SaveDebounce, AChangeThatNeverStopsIsSavedEveryFiveSeconds) {
    SaveDebounce d;
    d.changed(0);
    for (double t = 0; t < 4.99; t += 0.016) {
        d.changed(t);
        EXPECT_FALSE(d.due(t));
    }
    EXPECT_TRUE(d.due(5.0)) << "an orbiting light is never quiet";
}

TEST(SessionStore, TheFirstOwnsTheFileASecondTakesTheNext) {
    const std::string dir = fresh_dir("slots");
    const std::string primary = dir + "/gltutor/session.json";
    SessionStore a = SessionStore::claim(primary);
    ASSERT_TRUE(a.owns()) << a.note();
    EXPECT_EQ(a.path(), primary);
    EXPECT_EQ(a.note(), "");
    // flock is per open file: a second claim in the same process is refused as another
    // process's would be.
    SessionStore b = SessionStore::claim(primary);
    ASSERT_TRUE(b.owns()) << b.note();
    EXPECT_EQ(b.path(), dir + "/gltutor/session-2.json");
    EXPECT_NE(b.note().find("Another gltutor window owns " + primary), std::string::npos) << b.note();
    EXPECT_NE(b.note().find("session-2.json"), std::string::npos) << b.note();
    // The second starts from the first's session while it has none of its own.
    EXPECT_EQ(b.restore_from(), "");
    a.save(edited(20));
    EXPECT_EQ(b.restore_from(), primary);
    b.save(edited(30));
    EXPECT_EQ(b.restore_from(), b.path());
    EXPECT_TRUE(load_session_file(primary) == edited(20));
    EXPECT_TRUE(load_session_file(b.path()) == edited(30));
    // Released: the next claim gets the primary again.
    a = SessionStore::claim(dir + "/elsewhere/session.json");
    const SessionStore c = SessionStore::claim(primary);
    EXPECT_EQ(c.path(), primary);
}

TEST(SessionStore, TheLockDiesWithItsOwnerEvenByKill9) {
    const std::string primary = fresh_dir("kill") + "/session.json";
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = hold_in_child(primary, fds[1]);
    char c = 0;
    ASSERT_EQ(::read(fds[0], &c, 1), 1);
    EXPECT_EQ(c, '1') << "the child owns the primary";
    EXPECT_EQ(SessionStore::claim(primary).path(), session_slot_path(primary, 2)) << "held while it lives";
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ::close(fds[0]);
    ::close(fds[1]);
    EXPECT_EQ(SessionStore::claim(primary).path(), primary) << "no stale lock after kill -9";
}

TEST(Autosave, WritesTheSessionOnceAfterTheLastChange) {
    const std::string primary = fresh_dir("autosave") + "/session.json";
    const SessionStore store = SessionStore::claim(primary);
    Autosave save(store, Session{});
    EXPECT_FALSE(save.wait(0).has_value()) << "nothing changed: no wake-up";
    for (int i = 0; i < 100; ++i) {  // a drag, one event every 10 ms
        save.observe(edited(10.0f + 0.15f * static_cast<float>(i)), 0.01 * i);
        EXPECT_FALSE(save.save_if_due(0.01 * i));
    }
    EXPECT_EQ(save.saves(), 0) << "not on every event of a drag";
    EXPECT_FALSE(std::filesystem::exists(primary));
    ASSERT_TRUE(save.wait(1.0).has_value());
    EXPECT_NEAR(*save.wait(1.0), 0.99, 1e-9) << "the wait ends when it is due";
    EXPECT_FALSE(save.save_if_due(1.98));
    EXPECT_EQ(save.saves(), 0);
    EXPECT_FALSE(save.save_if_due(1.99 + 1e-9));
    EXPECT_EQ(save.saves(), 1);
    EXPECT_TRUE(load_session_file(primary) == edited(10.0f + 0.15f * 99));
    EXPECT_FALSE(save.wait(3).has_value());
    // The same session again (an edit undone, a frame with no edit) writes nothing.
    save.observe(edited(10.0f + 0.15f * 99), 4);
    EXPECT_FALSE(save.wait(4).has_value());
    save.save_now();
    EXPECT_EQ(save.saves(), 1);
}

TEST(Autosave, AFailedSaveKeepsTheLastFileByteForByteAndSaysSoOnce) {
    const std::string dir = fresh_dir("failed");
    const std::string primary = dir + "/session.json";
    const SessionStore store = SessionStore::claim(primary);
    Autosave save(store, Session{});
    save.observe(edited(20), 0);
    EXPECT_FALSE(save.save_if_due(1));
    ASSERT_TRUE(std::filesystem::exists(primary));
    const std::string good = slurp(primary);
    // The save's temporary file cannot be made (a directory in its place): a failing disk, as
    // root sees it too (a read-only directory does not stop root).
    const std::string tmp = primary + ".tmp-" + std::to_string(::getpid());
    std::filesystem::create_directories(tmp);
    save.observe(edited(30), 2);
    const std::optional<std::string> msg = save.save_if_due(3);
    ASSERT_TRUE(msg.has_value());
    EXPECT_NE(msg->find("not saved"), std::string::npos) << *msg;
    EXPECT_NE(msg->find(primary), std::string::npos) << *msg;
    EXPECT_TRUE(save.failing());
    EXPECT_EQ(slurp(primary), good) << "the last good session, byte for byte";
    EXPECT_FALSE(save.wait(4).has_value()) << "no retry loop: the next change tries again";
    save.observe(edited(40), 5);
    EXPECT_FALSE(save.save_if_due(6)) << "said once, not at every failure";
    EXPECT_EQ(slurp(primary), good);
    // The disk is back: the next change is saved.
    std::filesystem::remove(tmp);
    save.observe(edited(50), 7);
    EXPECT_FALSE(save.save_if_due(8));
    EXPECT_FALSE(save.failing());
    EXPECT_TRUE(load_session_file(primary) == edited(50));
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        EXPECT_TRUE(name == "session.json" || name == "session.json.lock") << "left behind: " << name;
    }
}

TEST(Autosave, SaveNowWritesEvenAnUnchangedSessionOnce) {
    const std::string primary = fresh_dir("now") + "/session.json";
    const SessionStore store = SessionStore::claim(primary);
    Autosave save(store, edited(12));
    save.save_now();  // the window closes: the session it showed is kept
    EXPECT_TRUE(load_session_file(primary) == edited(12));
    EXPECT_EQ(save.saves(), 1);
    save.save_now();
    EXPECT_EQ(save.saves(), 1);
}

TEST(SessionWriter, WritesOnItsWorkerTheLatestAtomicallyAndCompletelyByTheEnd) {
    const std::string path = fresh_dir("writer") + "/session.json";
    const SessionStore store = SessionStore::claim(path);
    std::thread::id wrote_on;
    std::atomic<bool> stop{false};
    std::atomic<int> torn{0}, reads{0};
    {
        SessionWriter w(store, [&] { wrote_on = std::this_thread::get_id(); });
        // A reader that never sees half a file: every read is a whole session.
        std::thread reader([&] {
            while (!stop) {
                if (!std::filesystem::exists(path)) continue;
                try {
                    load_session_file(path);
                    ++reads;
                } catch (...) {
                    ++torn;
                }
            }
        });
        for (int i = 0; i < 60; ++i) w.submit(session_to_json(edited(static_cast<float>(i))));
        w.flush();
        EXPECT_NE(wrote_on, std::this_thread::get_id()) << "written by the worker";
        EXPECT_LE(w.writes(), 60);
        EXPECT_EQ(w.writes() + w.coalesced(), 60) << "each text written or replaced by a newer one";
        w.submit(session_to_json(edited(99)));  // the last, just before the end
        stop = true;
        reader.join();
    }
    EXPECT_EQ(torn.load(), 0) << "reads: " << reads.load();
    EXPECT_TRUE(load_session_file(path) == edited(99)) << "complete once the writer is gone";
}

TEST(SessionWriter, AnAutosaveInTheBackgroundSavesAndSaysWhenItFailed) {
    const std::string dir = fresh_dir("bg-autosave");
    const std::string path = dir + "/session.json";
    const SessionStore store = SessionStore::claim(path);
    Autosave save(store, Session{}, Autosave::Background{});
    save.observe(edited(20), 0);
    EXPECT_FALSE(save.save_if_due(1));
    save.save_now();  // waits for the worker
    EXPECT_TRUE(load_session_file(path) == edited(20));
    const std::string good = slurp(path);
    // The temporary file cannot be made: the worker fails, and the next call says so once.
    const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
    std::filesystem::create_directories(tmp);
    save.observe(edited(30), 2);
    EXPECT_FALSE(save.save_if_due(3)) << "handed to the worker";
    std::optional<std::string> msg;
    ASSERT_TRUE(wait_until([&] { return (msg = save.save_if_due(3.5)).has_value(); }));
    EXPECT_NE(msg->find("not saved"), std::string::npos) << *msg;
    EXPECT_TRUE(save.failing());
    EXPECT_EQ(slurp(path), good) << "the last good session, byte for byte";
    std::filesystem::remove(tmp);
    save.observe(edited(40), 5);
    save.save_now();
    EXPECT_FALSE(save.failing());
    EXPECT_TRUE(load_session_file(path) == edited(40));
}
