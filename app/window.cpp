// window.cpp: the GLFW window and its event loop around gt::ui::TutorApp.
//
// Demonstrates the platform half of an ImGui program, kept apart from the UI as Dear ImGui's
// own examples keep their backends apart: GLFW opens an OpenGL compatibility window, the GLFW
// platform backend feeds ImGui the input, and TutorApp (ui/) draws everything.
//
// Frames: the loop sleeps in glfwWaitEvents, so an idle tutor costs no CPU. After input it takes
// every pending event, then builds frames until the UI has settled (TutorApp::settling, and two
// builds in a row that drew nothing); a build that would draw what is already on screen draws
// and swaps nothing. Builds are paced to the display's refresh (60 Hz when it is unknown) by
// waiting with a timeout, never by spinning: without vsync (Xvfb, VMs, software GL) a drag or
// an orbiting light would otherwise draw as fast as the CPU allows. Input that arrives after a
// pause is drawn at once. On software GL a frame draws, and presents, only the pixels that
// changed (app/window_present.h, ui/frame/damage.h).
//
// Nothing lost: the session is saved a second after each change (core/state/autosave.h) into
// a file this window alone owns (core/state/session_store.h), and again when the loop ends,
// which SIGTERM, SIGINT and SIGHUP make it do (app/window_signals.h). The file is written by
// a worker thread (core/state/session_writer.h); the end waits for it.
//
// Never frozen: model and lesson files are read on a worker (ui/shell/background_loads.h)
// while the loop keeps drawing, the progress bar over the screen view.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/glfw_keys.h"
#include "app/window_signals.h"
#include "app/window_present.h"
#include "core/image/image.h"
#include "core/state/autosave.h"
#include "core/state/session_store.h"
#include "core/state/state_json.h"
#include "ui/tutor_app.h"

namespace gt {

namespace {

// What the GLFW callbacks reach through the window's user pointer.
struct WindowState {
    ui::TutorApp* app = nullptr;
    int windowed_x = 0, windowed_y = 0, windowed_w = 1280, windowed_h = 800;
    // Kept from callbacks: asking X for them every frame is a round trip each.
    int fb_w = 0, fb_h = 0;
    double refresh = 0;  // seconds between frames; 0: to be asked (after a move or a mode change)
    AltTap alt_tap;      // Alt alone opens the menu bar
};

WindowState& state_of(GLFWwindow* w) { return *static_cast<WindowState*>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
    WindowState& ws = state_of(w);
    if (!ws.app) return;
    // Every key the table of actions names (Tab and the arrows for the code's focus, F10 for the
    // menu bar among them) goes to the app; ImGui's backend, chained after this, sees it too.
    if (const std::optional<ui::Key> k = tutor_key(key, action, mods)) ws.app->key(*k);
    if (ws.alt_tap.on_key(key, action)) ws.app->key(ui::Key::MenuBar);
}

// A button ImGui last saw down that is up now: a click whose press and release were both taken
// before the frame that saw the press (ImGui's GLFW backend keeps a press for one frame). The
// release was consumed with it, so no event is left to wake the loop: one more frame must be
// built for ImGui to see the release (and so the click, which opens the inspector).
bool imgui_has_a_release_to_see(GLFWwindow* w) {
    const ImGuiIO& io = ImGui::GetIO();
    for (int b = 0; b < 3; ++b)
        if (io.MouseDown[b] && glfwGetMouseButton(w, b) != GLFW_PRESS) return true;
    return false;
}

void on_drop(GLFWwindow* w, int count, const char** paths) {
    WindowState& ws = state_of(w);
    if (ws.app && count > 0) ws.app->drop_file(paths[0]);
}

void on_content_scale(GLFWwindow* w, float xscale, float) {
    WindowState& ws = state_of(w);
    if (ws.app) ws.app->set_content_scale(xscale);
}

// The window's pixels were lost (exposed after being covered): the next frame draws them.
void on_refresh(GLFWwindow* w) {
    WindowState& ws = state_of(w);
    if (ws.app) ws.app->invalidate();
}

void on_framebuffer_size(GLFWwindow* w, int width, int height) {
    WindowState& ws = state_of(w);
    ws.fb_w = width;
    ws.fb_h = height;
}

// The window moved (perhaps to another monitor) or changed mode: ask the refresh again.
void on_moved(GLFWwindow* w, int, int) { state_of(w).refresh = 0; }

// Seconds between frames: the monitor's refresh, 60 Hz when it does not say.
double refresh_interval(GLFWwindow* w) {
    GLFWmonitor* mon = glfwGetWindowMonitor(w);
    if (!mon) mon = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = mon ? glfwGetVideoMode(mon) : nullptr;
    const int hz = mode && mode->refreshRate >= 24 && mode->refreshRate <= 500 ? mode->refreshRate : 60;
    return 1.0 / hz;
}

void toggle_fullscreen(GLFWwindow* w, WindowState& ws) {
    if (glfwGetWindowMonitor(w)) {
        glfwSetWindowMonitor(w, nullptr, ws.windowed_x, ws.windowed_y, ws.windowed_w, ws.windowed_h, 0);
        return;
    }
    glfwGetWindowPos(w, &ws.windowed_x, &ws.windowed_y);
    glfwGetWindowSize(w, &ws.windowed_w, &ws.windowed_h);
    GLFWmonitor* mon = glfwGetPrimaryMonitor();
    if (!mon) return;
    const GLFWvidmode* mode = glfwGetVideoMode(mon);
    glfwSetWindowMonitor(w, mon, 0, 0, mode->width, mode->height, mode->refreshRate);
}

// Software GL (llvmpipe) allocates its per-frame scene and vertex memory afresh every frame.
// With glibc's defaults that memory goes back to the kernel when freed and is faulted in again
// on the next frame: a third of the window's CPU per drag event here. Keeping the freed memory
// in the heap (a fixed mmap threshold, no trimming) removes those page faults.
void keep_freed_memory() {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 32 << 20);
}

}  // namespace

int run_window(const WindowOptions& opt) {
    keep_freed_memory();
    glfwSetErrorCallback([](int, const char*) {});
    if (!glfwInit()) {
        std::cerr << "gltutor: error: no display (is DISPLAY set?); use `gltutor render --out FILE.png` "
                     "to render without one\n";
        return kExitBadInput;
    }
    // SIGTERM, SIGINT, SIGHUP: the loop ends and the session is saved. Blocked from here on,
    // before the GL driver starts its threads.
    std::optional<StopSignals> stop;
    stop.emplace([] { glfwPostEmptyEvent(); });
    ui::AppOptions ao;
    ao.tutor = opt.tutor;
    if (opt.state_path) ao.state = load_scene_file(*opt.state_path, opt.tutor.value_or(Tutor::LightMaterial));
    // This window's session file, locked while it runs (a second window takes the next one);
    // none for a --screenshot run, which is a picture, not a session.
    std::optional<SessionStore> store;
    if (!opt.screenshot) store = SessionStore::claim(default_session_path());
    std::vector<std::string> notes;
    if (store && !store->note().empty()) notes.push_back(store->note());
    // The last session comes back unless --fresh; what the command line names (--tutor,
    // --state, --model, --lecture) wins over it (ui::TutorApp's constructor).
    std::string restore_path;
    if (store)
        restore_path = store->restore_from();
    else if (const std::string p = default_session_path(); !p.empty() && std::filesystem::exists(p))
        restore_path = p;
    if (!opt.fresh && !restore_path.empty()) {
        try {
            ao.session = load_session_file(restore_path);
        } catch (const std::exception& e) {
            // Keep the unreadable file for the student to look at (unless another window owns
            // it); the next save writes a new one.
            std::string kept_note;
            if (!store || restore_path == store->path()) {
                const std::string kept = restore_path + ".broken";
                std::error_code ec;
                std::filesystem::rename(restore_path, kept, ec);
                if (!ec) kept_note = " (kept as " + kept + ")";
            }
            notes.push_back(std::string("The last session was not restored: ") + e.what() + kept_note);
        }
    }
    for (const std::string& n : notes) ao.startup_note += (ao.startup_note.empty() ? "" : " ") + n;
    ao.model = opt.model;
    ao.shader = opt.shader;
    ao.lecture = opt.lecture;
    if (opt.lesson) ao.lesson = LessonOpen{load_lesson(*opt.lesson), opt.lesson_step};

    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the initial size in points
    // No stencil: nothing uses it, and software GL clears depth faster without it.
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    GLFWwindow* win = glfwCreateWindow(opt.width, opt.height, "gltutor", nullptr, nullptr);
    if (!win) {
        std::cerr << "gltutor: error: cannot open an OpenGL 2.1 window\n";
        stop.reset();
        glfwTerminate();
        return kExitBadInput;
    }
    glfwSetWindowSizeLimits(win, ui::kMinWindowWidth, ui::kMinWindowHeight, GLFW_DONT_CARE, GLFW_DONT_CARE);
    glfwMakeContextCurrent(win);
    glfwSwapInterval(1);
    Presenter presenter;
    presenter.init();
    ao.preserved_framebuffer = presenter.preserves();
    WindowState ws;
    glfwSetWindowUserPointer(win, &ws);
    float xscale = 1, yscale = 1;
    glfwGetWindowContentScale(win, &xscale, &yscale);
    ao.content_scale = xscale;

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // Ours first: the ImGui backend chains to callbacks installed before it.
    glfwSetKeyCallback(win, on_key);
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    glfwSetDropCallback(win, on_drop);
    glfwSetWindowContentScaleCallback(win, on_content_scale);
    glfwSetWindowRefreshCallback(win, on_refresh);
    glfwSetFramebufferSizeCallback(win, on_framebuffer_size);
    glfwSetWindowPosCallback(win, on_moved);
    glfwGetFramebufferSize(win, &ws.fb_w, &ws.fb_h);
    ao.skip_unchanged_frames = true;
    // Model and lesson files are read off this thread (ui/shell/background_loads.h); a load
    // that ends wakes the event wait.
    ao.loads = JobMode::Thread;
    ao.wake = [] { glfwPostEmptyEvent(); };

    int status = 0;
    {
        ui::TutorApp app(ao);
        ws.app = &app;
        // The session is written shortly after each change (core/state/autosave.h), so a crash
        // or a kill loses at most the last second or so.
        std::optional<Autosave> autosave;
        // Written by a worker thread (core/state/session_writer.h): the UI thread only
        // serialises it; a failed write wakes the loop to say so.
        if (store && store->owns()) autosave.emplace(*store, app.session(), Autosave::Background{[] { glfwPostEmptyEvent(); }});
        // A stop signal closes the window as its close button does.
        const auto should_close = [&] {
            if (stop->received()) glfwSetWindowShouldClose(win, GLFW_TRUE);
            return glfwWindowShouldClose(win) != 0;
        };
        // Tests drive the window with xdotool and need to know where things are.
        const char* layout_file = std::getenv("GLTUTOR_LAYOUT_FILE");
        std::string last_layout;
        int frames = 0;  // frames drawn
        int quiet = 0;   // builds in a row that drew nothing
        double last_build = -1e9;
        try {
            while (!should_close()) {
                const bool busy = opt.screenshot || quiet < 2 || app.settling() || app.animating() ||
                                  imgui_has_a_release_to_see(win);
                if (!busy) {
                    // Idle: sleep until input, or until an autosave is due.
                    if (const auto save_in = autosave ? autosave->wait(glfwGetTime()) : std::nullopt)
                        glfwWaitEventsTimeout(std::max(*save_in, 0.001));
                    else
                        glfwWaitEvents();
                    quiet = 0;
                    if (should_close()) break;
                    // A worker's news (a failed session write) is told even if no frame follows.
                    if (autosave)
                        if (const auto failed = autosave->save_if_due(glfwGetTime())) app.set_status(*failed);
                }
                // Paced to the display: no build sooner than one refresh after the last. Input
                // meanwhile is taken at once (ImGui sees its latest state); nothing spins.
                if (!opt.screenshot) {
                    if (ws.refresh <= 0) ws.refresh = refresh_interval(win);
                    const double interval = ws.refresh;
                    for (double wait; (wait = last_build + interval - glfwGetTime()) > 0;) {
                        glfwWaitEventsTimeout(wait);
                        if (should_close()) break;
                    }
                }
                glfwPollEvents();  // everything pending, before the frame
                if (should_close()) break;
                const int fb_w = ws.fb_w, fb_h = ws.fb_h;
                if (fb_w <= 0 || fb_h <= 0) {  // minimised: nothing to draw until it comes back
                    quiet = 2;
                    if (autosave)
                        if (const auto failed = autosave->save_if_due(glfwGetTime())) app.set_status(*failed);
                    continue;
                }
                ImGui_ImplGlfw_NewFrame();
                last_build = glfwGetTime();
                if (opt.screenshot) app.invalidate();  // a picture of N frames draws all N
                const bool drew = app.frame(fb_w, fb_h);
                quiet = drew ? 0 : quiet + 1;
                // A picture of N frames is of N frames with its models loaded.
                if (drew && !(opt.screenshot && app.loads().busy())) ++frames;
                if (autosave) {
                    autosave->observe(app.session(), glfwGetTime());
                    if (const auto failed = autosave->save_if_due(glfwGetTime())) app.set_status(*failed);
                }
                if (layout_file) {
                    std::string j = app.layout_json();
                    if (j != last_layout) {
                        write_file_atomic(layout_file, j);
                        last_layout = std::move(j);
                    }
                }
                if (opt.screenshot && frames >= opt.frames) {
                    glFinish();
                    write_png(*opt.screenshot, read_gl_pixels(fb_w, fb_h));
                    break;
                }
                const ui::Requests rq = app.take_requests();
                if (rq.quit) glfwSetWindowShouldClose(win, GLFW_TRUE);
                if (rq.toggle_fullscreen) {
                    toggle_fullscreen(win, ws);
                    ws.refresh = 0;
                }
                if (drew && presenter.present(win, app.damage(), fb_w, fb_h)) app.invalidate();
            }
            if (opt.save_state_on_exit)
                write_file_atomic(*opt.save_state_on_exit, scene_to_json(app.active().scene()));
            // Closed by the student (Esc, the window's close button) or by a stop signal: what
            // the last autosave did not write yet.
            if (autosave) {
                try {
                    autosave->observe(app.session(), glfwGetTime());
                    autosave->save_now();
                } catch (const std::exception& e) {
                    std::cerr << "gltutor: error: the session was not saved: " << e.what() << "\n";
                }
            }
        } catch (const std::exception& e) {
            std::cerr << "gltutor: error: " << e.what() << "\n";
            status = kExitBadInput;
        }
        ws.app = nullptr;
    }
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(win);
    stop.reset();  // before glfwTerminate: no wake-up after it
    glfwTerminate();
    return status;
}

}  // namespace gt
