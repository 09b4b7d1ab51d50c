// test_background_loads.cpp: work off the UI thread (issue 37). A model read by a job
// (core/jobs/background_job.h) reports its progress and stops when cancelled; the tutor
// (drawn offscreen over OSMesa) keeps drawing while a model loads on a worker, swaps it in with
// one undo step, and a cancel leaves the state, the undo history and the pixels as they were;
// the page's deferred mode draws the progress bar before it reads. (The session's writer
// thread is tested in test_session_store.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/jobs/background_job.h"
#include "core/models/mesh.h"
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

// The tutor offscreen, reading models on a worker as the window does, settled.
ui::AppOptions on_a_worker() {
    ui::AppOptions opt;
    opt.loads = JobMode::Thread;
    return opt;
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
    UiHarness ui(800, 600, on_a_worker());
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
    UiHarness ui(800, 600, on_a_worker());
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
    UiHarness ui(800, 600, on_a_worker());
    const std::string bad = temp_dir() + "/bg-bad.obj";
    std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
    const Scene scene = ui.scene();
    ui.app().open_model(bad);
    ASSERT_TRUE(frames_until(ui, [&] { return !ui.app().loads().busy(); }));
    ui.frames(1);
    EXPECT_TRUE(ui.scene() == scene);
    EXPECT_NE(ui.app().status().find("bg-bad.obj:3:"), std::string::npos) << ui.app().status();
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
