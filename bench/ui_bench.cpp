// ui_bench.cpp: the cost of the whole window, drawn offscreen (OSMesa) with no platform
// backend: 300 full frames of the UI (menu bar, command window, both views) at 1280x800 and
// 1920x1080, each with a drag in progress so every frame re-lowers, re-prints and re-renders,
// beside 300 frames of the two views alone, and 300 frames in which only the UI changes (the
// mouse hovers from one number to another: the help line and the hover highlight change, the
// views are composited from their cached pictures). Prints the median and 95th percentile
// frame time, the ratio of the full UI to the views alone, and of a UI-only frame to a frame
// that re-renders the views (a drag frame, which draws the parts of the views that changed) and
// to the two views rendered whole. Goals: p95 <= 8 ms at 1920x1080 on software GL; a UI-only frame
// <= 0.3 of a re-rendering one. Frames draw only what changed, as the window does on software
// GL (OSMesa keeps the last frame's pixels, as the window's unswapped back buffer does);
// --whole-frames draws every frame whole, as a window that swaps does. --cpu-time times frames
// in the process's CPU time (run with LP_NUM_THREADS=0 on a busy machine). At 1920x1080 the
// drag is timed again with the keyboard's focus ring on a number (issue: the UI's p95 unchanged
// with focus in the window), beside frames that each step the focused number with the keyboard
// (Up / Down, one undo step each: the keyboard's drag).
//
//   build/bench/gltutor_ui_bench [--frames N] [--lecture] [--whole-frames] [--cpu-time]
#include <GL/gl.h>
#include <imgui.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstring>
#include <string>
#include <vector>

#include "core/lessons/lesson.h"
#include "core/render/offscreen.h"
#include "ui/tutor_app.h"

using namespace gt;

namespace {

struct Stats {
    double median = 0, p95 = 0;
};

Stats stats(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    Stats s;
    s.median = ms[ms.size() / 2];
    s.p95 = ms[std::min(ms.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(ms.size())))];
    return s;
}

// --cpu-time: the process's CPU time instead of the wall clock. With LP_NUM_THREADS=0 llvmpipe
// rasterises on the calling thread, and then a machine busy with other work does not count.
bool g_cpu_time = false;

double now_ms() {
    if (g_cpu_time) {
        timespec ts{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
    }
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

struct Result {
    Stats full, views, ui_only, keyboard;
    int view_renders = 0; // views re-rendered during the UI-only frames (0: all cached)
};

// Presses on component 0 of `path` in the code and drags it back and forth, 20 pixels each way:
// every frame is a real edit. The milliseconds of each frame, to glFinish; `pressed` gets where.
std::vector<double> drag_frames(ui::TutorApp &app, const char *path, int w, int h, int frames,
                                ImVec2 *pressed = nullptr) {
    ImGuiIO &io = ImGui::GetIO();
    ImVec2 at(0, 0);
    for (const auto &hit : app.command_window().hits())
        if (hit.param_path == path && hit.component == 0)
            at = ImVec2(hit.rect.x + hit.rect.w / 2, hit.rect.y + hit.rect.h / 2);
    io.MousePos = at;
    io.MouseDown[0] = true;
    app.frame(w, h);
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
        io.MousePos.x = at.x + static_cast<float>((i / 20) % 2 ? 20 - i % 20 : i % 20);
        const double t0 = now_ms();
        app.frame(w, h);
        glFinish();
        ms.push_back(now_ms() - t0);
    }
    io.MouseDown[0] = false;
    app.frame(w, h);
    if (pressed) *pressed = at;
    return ms;
}

Result run(int w, int h, int frames, bool lecture, bool whole, bool focus = false) {
    OffscreenContext ctx(w, h);
    ImGui::CreateContext();
    ImGuiIO &io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
    io.DeltaTime = 1.0f / 60;
    std::vector<double> full, views, ui_only, keyboard;
    int view_renders = 0;
    {
        ui::AppOptions ao;
        ao.lecture = lecture;
        ao.preserved_framebuffer = !whole;
        ui::TutorApp app(ao);
        for (int i = 0; i < 5; ++i)
            app.frame(w, h); // fonts, display lists, layout
        if (focus) {  // Tab: the ring on the code's first number, drawn every frame from here on
            app.command_window().focus_next(false);
            app.frame(w, h);
        }
        // Press on the light's x and drag it back and forth: every frame is a real edit.
        ImVec2 at(0, 0);
        full = drag_frames(app, "lights[0].position", w, h, frames, &at);
        if (focus) {  // Up, Up, ...: the focused number stepped, one edit a frame, each a new
                      // picture (back and forth would find the last two in the view cache)
            for (int i = 0; i < frames; ++i) {
                const double t0 = now_ms();
                app.command_window().step_focused(app.active().editor, 1.0f);
                app.frame(w, h);
                glFinish();
                keyboard.push_back(now_ms() - t0);
            }
        }
        const std::string moved = app.layout_json();
        for (int i = 0; i < frames; ++i) {
            const double t0 = now_ms();
            app.draw_views_only(w, h);
            glFinish();
            views.push_back(now_ms() - t0);
        }
        // Hover between two numbers, no button: only the UI changes.
        ImVec2 hover[2] = {at, at};
        for (const auto &hit : app.command_window().hits())
            if (hit.param_path == "lights[0].position" && hit.component == 2)
                hover[1] = ImVec2(hit.rect.x + hit.rect.w / 2, hit.rect.y + hit.rect.h / 2);
        for (int i = 0; i < 60; ++i)
            app.frame(w, h); // the drag's highlight fades
        const int renders0 = app.view_cache(false).renders + app.view_cache(true).renders;
        for (int i = 0; i < frames; ++i) {
            io.MousePos = hover[i % 2];
            const double t0 = now_ms();
            app.frame(w, h);
            glFinish();
            ui_only.push_back(now_ms() - t0);
        }
        view_renders = app.view_cache(false).renders + app.view_cache(true).renders - renders0;
        if (moved.find("lights[0].position") == std::string::npos)
            std::fprintf(stderr, "ui-bench: warning: the drag target was not found\n");
    }
    ImGui::DestroyContext();
    return {stats(full), stats(views), stats(ui_only), keyboard.empty() ? Stats{} : stats(keyboard), view_renders};
}

// An exercise whose free number is the one dragged: the material's diffuse red.
const char *kExercise = R"json({ "gltutor_lesson": 1, "title": "bench", "steps": [
  { "title": "Orange", "text": "Match the target.",
    "state": { "material": { "front": { "diffuse": [0.1, 0.2, 0.9, 1] } } },
    "target": { "material": { "front": { "diffuse": [0.9, 0.5, 0.1, 1] } } },
    "free": ["material.front.diffuse"] } ] })json";

// The median frame of a drag of the diffuse red, with the exercise open in a compare mode or
// (mode < 0) the same start state without it.
double exercise_drag_ms(int w, int h, int frames, int mode) {
    OffscreenContext ctx(w, h);
    ImGui::CreateContext();
    ImGuiIO &io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
    io.DeltaTime = 1.0f / 60;
    std::vector<double> ms;
    {
        const Lesson lesson = parse_lesson(kExercise, "bench");
        ui::AppOptions ao;
        ao.preserved_framebuffer = true;
        if (mode < 0)
            ao.state = lesson.steps[0].state;
        else
            ao.lesson = LessonOpen{lesson, 1};
        ui::TutorApp app(ao);
        if (mode >= 0) app.lesson_panel().set_mode(static_cast<ui::CompareMode>(mode));
        for (int i = 0; i < 5; ++i)
            app.frame(w, h);
        ms = drag_frames(app, "material.front.diffuse", w, h, frames);
    }
    ImGui::DestroyContext();
    return stats(ms).median;
}

} // namespace

int main(int argc, char **argv) {
    // As the window does (app/window.cpp): software GL's per-frame memory stays in the heap.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 32 << 20);
    int frames = 300;
    bool lecture = false, whole = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = std::max(10, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--lecture"))
            lecture = true;
        else if (!std::strcmp(argv[i], "--whole-frames"))
            whole = true;
        else if (!std::strcmp(argv[i], "--cpu-time"))
            g_cpu_time = true;
        else {
            std::fprintf(stderr,
                         "usage: gltutor_ui_bench [--frames N] [--lecture] [--whole-frames] [--cpu-time]\n");
            return 2;
        }
    }
    const int sizes[][2] = {{1280, 800}, {1920, 1080}};
    const std::string mode =
        std::string(lecture ? " lecture" : "") + (whole ? " whole frames" : "");
    for (const auto &sz : sizes) {
        const Result r = run(sz[0], sz[1], frames, lecture, whole);
        std::printf("ui-bench %dx%d%s: full UI median %.2f ms, p95 %.2f ms; views only median "
                    "%.2f ms, p95 %.2f ms; ratio %.2f (%d frames)\n",
                    sz[0], sz[1], mode.c_str(), r.full.median, r.full.p95, r.views.median,
                    r.views.p95, r.full.median / r.views.median, frames);
        std::printf(
            "ui-bench %dx%d%s: UI-only frame (hover, views cached) median %.2f ms, p95 %.2f ms; "
            "ratio to a re-rendering frame %.2f (to both views rendered whole %.2f); views re-rendered "
            "meanwhile: %d\n",
            sz[0], sz[1], mode.c_str(), r.ui_only.median, r.ui_only.p95, r.ui_only.median / r.full.median,
            r.ui_only.median / r.views.median, r.view_renders);
        if (sz[0] == 1920) {
            // The same drag with the focus ring on a number, in rounds beside the plain one.
            std::vector<double> p95_plain, p95_focus, key_median, key_p95;
            for (int round = 0; round < 3; ++round) {
                p95_plain.push_back(run(sz[0], sz[1], frames, lecture, whole).full.p95);
                const Result f = run(sz[0], sz[1], frames, lecture, whole, true);
                p95_focus.push_back(f.full.p95);
                key_median.push_back(f.keyboard.median);
                key_p95.push_back(f.keyboard.p95);
            }
            std::printf("ui-bench %dx%d%s: drag with a number focused p95 %.2f ms, without %.2f ms; ratio %.2f "
                        "(medians of 3 rounds); a keyboard step a frame median %.2f ms, p95 %.2f ms\n",
                        sz[0], sz[1], mode.c_str(), stats(p95_focus).median, stats(p95_plain).median,
                        stats(p95_focus).median / stats(p95_plain).median, stats(key_median).median,
                        stats(key_p95).median);
        }
        // The same drag with an exercise open (the target compared beside the student's
        // picture, the live score on each edit) and without it, in this run: rounds of all five
        // one after the other, so that a machine busy with something else for a while slows
        // each alike; the medians of the rounds' medians and of the rounds' ratios.
        constexpr int kRounds = 3;
        std::vector<double> plain, ex[ui::kCompareModes], ratio[ui::kCompareModes];
        for (int round = 0; round < kRounds; ++round) {
            plain.push_back(exercise_drag_ms(sz[0], sz[1], frames, -1));
            for (int mode = 0; mode < ui::kCompareModes; ++mode) {
                ex[mode].push_back(exercise_drag_ms(sz[0], sz[1], frames, mode));
                ratio[mode].push_back(ex[mode].back() / plain.back());
            }
        }
        for (int mode = 0; mode < ui::kCompareModes; ++mode)
            std::printf("ui-bench %dx%d: drag of the diffuse red, exercise open (%s) median %.2f ms, "
                        "without %.2f ms; ratio %.2f (median of %d rounds' ratios: %.2f %.2f %.2f)\n",
                        sz[0], sz[1], ui::compare_mode_name(static_cast<ui::CompareMode>(mode)),
                        stats(ex[mode]).median, stats(plain).median, stats(ratio[mode]).median, kRounds,
                        ratio[mode][0], ratio[mode][1], ratio[mode][2]);
    }
    return 0;
}
