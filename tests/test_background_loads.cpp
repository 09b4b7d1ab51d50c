// test_background_loads.cpp: work off the UI thread (issue 37). A model read by a job
// (core/jobs/background_job.h) reports its progress and stops when cancelled; the tutor
// (drawn offscreen over OSMesa) keeps drawing while a model loads on a worker, swaps it in with
// one undo step, and a cancel leaves the state, the undo history and the pixels as they were;
// the page's deferred mode draws the progress bar before it reads. The session is written by a
// worker (core/state/session_writer.h): atomically, the latest of several, complete at the end.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/jobs/background_job.h"
#include "core/models/mesh.h"
#include "core/state/autosave.h"
#include "core/state/session_store.h"
#include "core/state/session_writer.h"
#include "core/state/state_json.h"
#include "grid_obj.h"
#include "test_helpers.h"
#include "ui_harness.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;

namespace {

std::string grid(int n) {
    const std::string p = temp_dir() + "/bg-grid-" + std::to_string(n) + ".obj";
    if (!std::filesystem::exists(p)) write_grid_obj(p, n);
    return p;
}

std::string fresh(const std::string& name) {
    const std::string d = temp_dir() + "/bg-" + name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

Session edited(float shininess) {
    Session s;
    s.scenes[0].front.shininess = shininess;
    return s;
}

// Frames as the window's loop builds them while it waits for `pred`.
bool frames_until(UiHarness& ui, const std::function<bool()>& pred) {
    return wait_until([&] {
        ui.frames(1);
        return pred();
    });
}

// Pixels that differ inside r (window coordinates, top left: the screen view).
int differing(const Image& a, const Image& b, const ui::Rect& r) {
    int n = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h) && y < a.height && y < b.height; ++y)
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w) && x < a.width && x < b.width; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            n += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 6;
        }
    return n;
}

}  // namespace

TEST(BackgroundJob, RunsOnAWorkerReportsProgressAndStopsWhenCancelled) {
    std::thread::id ran_on;
    std::atomic<bool> go{false};
    BackgroundJob job(JobMode::Thread, [&](Progress& p) {
        ran_on = std::this_thread::get_id();
        for (int i = 0; !go; ++i) {
            p.report(0.5);
            p.check();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    ASSERT_TRUE(wait_until([&] { return job.fraction() == 0.5; }));
    EXPECT_FALSE(job.done());
    job.cancel();
    ASSERT_TRUE(wait_until([&] { return job.done(); }));
    EXPECT_NE(ran_on, std::this_thread::get_id());
    EXPECT_TRUE(job.was_cancelled());
    EXPECT_EQ(job.error_text(), "cancelled");
}

TEST(BackgroundJob, DeferredRunsAtThePollAndInlineAtOnce) {
    int runs = 0;
    BackgroundJob deferred(JobMode::Deferred, [&](Progress&) { ++runs; });
    EXPECT_EQ(runs, 0) << "not before the UI has drawn a frame";
    deferred.poll();
    EXPECT_TRUE(deferred.done());
    EXPECT_EQ(runs, 1);
    BackgroundJob failing(JobMode::Inline, [](Progress&) { throw ModelError("x.obj:3: bad"); });
    EXPECT_TRUE(failing.done());
    EXPECT_EQ(failing.error_text(), "x.obj:3: bad");
    EXPECT_FALSE(failing.was_cancelled());
}

TEST(ObjProgress, AnObjReportsItsProgressUpToTheEndAndACancelStopsIt) {
    const std::string path = grid(300);
    Progress p;
    const Mesh m = load_obj_model(path, &p);
    EXPECT_EQ(m.triangle_count(), 2u * 300 * 300);
    EXPECT_GE(p.fraction(), 0.98);
    Progress cancelled;
    cancelled.cancel();
    EXPECT_THROW(load_obj_model(path, &cancelled), Cancelled);
    // Cancelled halfway (from another thread, as the UI does): it stops and says so.
    Progress half;
    std::thread t([&] {
        while (half.fraction() < 0.2) std::this_thread::yield();
        half.cancel();
    });
    EXPECT_THROW(load_obj_model(path, &half), Cancelled);
    t.join();
}

TEST(UiLoading, TheTutorKeepsDrawingWhileAModelLoadsOnAWorkerThenSwapsItIn) {
    ui::AppOptions opt;
    opt.loads = JobMode::Thread;
    UiHarness ui(800, 600, opt);
    ui.settle();
    const std::string path = grid(400);
    const Image before = ui.pixels();
    const size_t depth = ui.app().active().editor.undo_depth();
    const std::string model = ui.scene().model.name;
    ui.app().open_model(path);
    ASSERT_TRUE(ui.app().loads().busy()) << ui.app().status();
    EXPECT_EQ(ui.scene().model.name, model) << "the old model stays until the new one is ready";
    const int drawn = ui.app().frames_drawn();
    ui.frames(1);
    EXPECT_GT(ui.app().progress_overlay().rect().w, 0) << "the progress bar, from the next frame";
    ASSERT_TRUE(frames_until(ui, [&] { return !ui.app().loads().busy(); }));
    EXPECT_GT(ui.app().frames_drawn(), drawn);
    ui.settle();
    EXPECT_EQ(ui.scene().model.name, path);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), depth + 1) << "one undo step";
    EXPECT_GT(differing(before, ui.pixels(), ui.app().layout().screen), 2000) << "the new model is drawn";
    EXPECT_EQ(ui.app().progress_overlay().rect().w, 0) << "the progress bar went";
}

TEST(UiLoading, CancelLeavesTheStateTheHistoryAndThePictureAsBefore) {
    ui::AppOptions opt;
    opt.loads = JobMode::Thread;
    UiHarness ui(800, 600, opt);
    ui.settle();
    const std::string path = grid(700);
    const Image before = ui.pixels();
    const Scene scene = ui.scene();
    const size_t depth = ui.app().active().editor.undo_depth();
    ui.app().open_model(path);
    ui.frames(2);
    ASSERT_TRUE(ui.app().loads().busy());
    EXPECT_TRUE(ui.app().cancel_load());
    EXPECT_FALSE(ui.app().loads().busy());
    ui.settle();
    EXPECT_TRUE(ui.scene() == scene);
    EXPECT_EQ(ui.app().active().editor.undo_depth(), depth);
    EXPECT_NE(ui.app().status().find("Cancelled"), std::string::npos) << ui.app().status();
    EXPECT_EQ(differing(before, ui.pixels(), ui.app().layout().screen), 0) << "the old model, as before";
    EXPECT_FALSE(ui.app().cancel_load()) << "nothing left to cancel";
}

TEST(UiLoading, AFailedLoadSaysItsFileAndLineAndChangesNothing) {
    ui::AppOptions opt;
    opt.loads = JobMode::Thread;
    UiHarness ui(800, 600, opt);
    const std::string bad = fresh("bad") + "/bad.obj";
    std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
    const Scene scene = ui.scene();
    ui.app().open_model(bad);
    ASSERT_TRUE(frames_until(ui, [&] { return !ui.app().loads().busy(); }));
    ui.frames(1);
    EXPECT_TRUE(ui.scene() == scene);
    EXPECT_NE(ui.app().status().find("bad.obj:3:"), std::string::npos) << ui.app().status();
}

TEST(UiLoading, ThePageDrawsTheProgressBarBeforeItReads) {
    ui::AppOptions opt;
    opt.loads = JobMode::Deferred;
    UiHarness ui(800, 600, opt);
    const std::string path = grid(120);
    ui.app().drop_file(path);
    ui.frames(1);  // the drop is taken: the load is asked for, the bar drawn
    EXPECT_TRUE(ui.app().loads().busy());
    EXPECT_GT(ui.app().progress_overlay().rect().w, 0);
    EXPECT_NE(ui.scene().model.name, path);
    ui.frames(1);  // read in this frame, on this thread
    EXPECT_EQ(ui.scene().model.name, path);
    EXPECT_FALSE(ui.app().loads().busy());
}

TEST(SessionWriter, WritesOnItsWorkerTheLatestAtomicallyAndCompletelyByTheEnd) {
    const std::string path = fresh("writer") + "/session.json";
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
    const std::string dir = fresh("bg-autosave");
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
