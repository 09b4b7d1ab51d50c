// load_bench.cpp: the window while a big model loads, and the autosave's cost to the UI thread
// (issue 37). The whole tutor is drawn offscreen (OSMesa) as the window draws it, each frame
// with a drag in progress so that every frame re-renders; a 4-million-triangle OBJ (a grid,
// written first into a temporary directory) is opened on a worker (JobMode::Thread, as the
// window does). Prints the frames per second (from the median frame time) idle and while it
// loads, their ratio, the load's time from the request to the model drawn, the longest frame
// (the one that uploads the model), and the same load on the UI thread (JobMode::Inline: the
// freeze there was). Then the UI thread's time per autosave: writing on it (before) against
// serialising on it and writing on the session writer's worker (after), medians of 40 saves.
//
//   build/bench/gltutor_load_bench [--grid N]   (N x N quads, 2 N^2 triangles; 1415: 4 million)
#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/render/offscreen.h"
#include "core/state/autosave.h"
#include "core/state/session_store.h"
#include "grid_obj.h"
#include "ui/tutor_app.h"

using namespace gt;

namespace {

double now_ms() {
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

constexpr int kW = 1280, kH = 800;

// One frame with the drag moved by one pixel: the views re-render, as in a drag.
double drag_frame(ui::TutorApp& app, ImVec2 at, int i) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos.x = at.x + static_cast<float>((i / 20) % 2 ? 20 - i % 20 : i % 20);
    io.MousePos.y = at.y;
    const double t0 = now_ms();
    app.frame(kW, kH);
    glFinish();
    return now_ms() - t0;
}

struct LoadRun {
    double idle_ms = 0, loading_ms = 0, load_s = 0, longest_ms = 0;
    int frames_while_loading = 0;
};

// paced: frames no sooner than 1/60 s apart, as the window builds them (else as fast as they go).
LoadRun run_load(const std::string& obj, JobMode mode, bool paced) {
    OffscreenContext ctx(kW, kH);
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(kW, kH);
    io.DeltaTime = 1.0f / 60;
    LoadRun r;
    {
        ui::AppOptions ao;
        ao.loads = mode;
        ao.preserved_framebuffer = true;
        ui::TutorApp app(ao);
        for (int i = 0; i < 5; ++i) app.frame(kW, kH);
        ImVec2 at(0, 0);
        for (const auto& hit : app.command_window().hits())
            if (hit.param_path == "lights[0].position" && hit.component == 0)
                at = ImVec2(hit.rect.x + hit.rect.w / 2, hit.rect.y + hit.rect.h / 2);
        io.MousePos = at;
        io.MouseDown[0] = true;
        app.frame(kW, kH);
        std::vector<double> idle, loading;
        int i = 0;
        for (; i < 120; ++i) idle.push_back(drag_frame(app, at, i));
        const double t0 = now_ms();
        app.open_model(obj);
        while (app.active().scene().model.name != obj) {
            const double start = now_ms();
            const double ms = drag_frame(app, at, i++);
            if (paced && ms < 1000.0 / 60)
                std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(1000.0 / 60 - (now_ms() - start)));
            r.longest_ms = std::max(r.longest_ms, ms);
            if (app.loads().busy()) loading.push_back(ms);
            if (!app.loads().busy() && app.active().scene().model.name != obj) {
                std::fprintf(stderr, "load failed: %s\n", app.status().c_str());
                break;
            }
        }
        r.load_s = (now_ms() - t0) / 1000;
        io.MouseDown[0] = false;
        app.frame(kW, kH);
        r.idle_ms = median(idle);
        r.loading_ms = median(loading);
        r.frames_while_loading = static_cast<int>(loading.size());
    }
    ImGui::DestroyContext();
    return r;
}

// The UI thread's time in save_if_due, per save, over 40 saves of a changing session.
double autosave_ms(const std::string& dir, bool background) {
    std::filesystem::remove_all(dir);
    const SessionStore store = SessionStore::claim(dir + "/session.json");
    std::optional<Autosave> save;
    if (background)
        save.emplace(store, Session{}, Autosave::Background{});
    else
        save.emplace(store, Session{});
    std::vector<double> ms;
    for (int i = 0; i < 40; ++i) {
        Session s;
        s.scenes[0].front.shininess = static_cast<float>(i);
        save->observe(s, 10.0 * i);
        const double t0 = now_ms();
        save->save_if_due(10.0 * i + 5);  // due: quiet for 5 s
        ms.push_back(now_ms() - t0);
        if (background) save->save_now();  // one at a time, as a second's debounce spaces them
    }
    return median(ms);
}

}  // namespace

int main(int argc, char** argv) {
    int n = 1415;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--grid") == 0) n = std::max(2, std::atoi(argv[i + 1]));
    const std::string dir = (std::filesystem::temp_directory_path() / "gltutor-load-bench").string();
    std::filesystem::create_directories(dir);
    const std::string obj = dir + "/grid.obj";
    test::write_grid_obj(obj, n);
    std::printf("model: %s, %ld triangles, %.0f MB\n", obj.c_str(), 2L * n * n,
                static_cast<double>(std::filesystem::file_size(obj)) / 1e6);

    const LoadRun bg = run_load(obj, JobMode::Thread, false);
    std::printf("UI loop, a drag in progress, 1280x800, frames as fast as they go (median frame):\n");
    std::printf("  idle              %6.2f ms  %6.1f frames/s\n", bg.idle_ms, 1000 / bg.idle_ms);
    std::printf("  while it loads    %6.2f ms  %6.1f frames/s  (%d frames; %.2f of idle)\n", bg.loading_ms,
                1000 / bg.loading_ms, bg.frames_while_loading, bg.idle_ms / bg.loading_ms);
    std::printf("  load, request to drawn: %.2f s; longest frame (the GL upload): %.0f ms\n", bg.load_s,
                bg.longest_ms);
    const LoadRun win = run_load(obj, JobMode::Thread, true);
    std::printf("the same, frames paced to 60 Hz as the window paces them: %d frames while it loads, load %.2f s, "
                "longest frame %.0f ms\n",
                win.frames_while_loading, win.load_s, win.longest_ms);
    const LoadRun inl = run_load(obj, JobMode::Inline, false);
    std::printf("the same load on the UI thread (before): %.2f s without a frame\n", inl.load_s);

    const double before = autosave_ms(dir + "/sync", false);
    const double after = autosave_ms(dir + "/bg", true);
    std::printf("autosave, UI thread per save (median of 40): on it %.2f ms (before), worker %.3f ms (after); "
                "%.0fx less\n",
                before, after, before / std::max(after, 1e-6));
    std::filesystem::remove_all(dir);
    return 0;
}
