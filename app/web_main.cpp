// web_main.cpp: gltutor as a web page: emscripten's GLFW (a canvas and WebGL 2) around the
// same gt::ui::TutorApp the desktop window runs.
//
// Frames follow the desktop's rules: the page asks the browser for an animation frame only
// when something may have changed (input, a resize, a file opened, a PNG or a pixel to read
// back) and, after one, only while the UI settles or animates; with nothing to do it asks for
// none and costs what a blank page costs. All input since the last frame goes into the next
// one, at most one frame per animation frame. A build that would draw what is on screen draws
// nothing (the canvas keeps its picture), and one that draws, draws only what changed
// (ui/frame/damage.h), into pixels that are kept; on software WebGL only the rectangles it
// changed are then copied to the screen (app/web/page_present.h). What a desktop does with
// paths and the clipboard, the page does the browser's way (AppOptions' hooks): a saved
// session, an export or a PNG is written into the page's memory file system and offered as a
// download; Copy code goes to the system clipboard (ImGui's clipboard functions are the
// page's); Open shows the browser's file chooser. The session is kept in the browser's storage
// as it changes, and comes back on the next visit.
//
// The page's script (app/web/gltutor.html) and the tests reach the app through the
// gltutor_* functions below.
#include <GLES3/gl3.h>
#include <GLFW/glfw3.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <set>
#include <vector>
#include <string>

#include "app/glfw_keys.h"
#include "app/web/a11y_mirror.h"
#include "app/web/gl_state_cache.h"
#include "app/web/lesson_site.h"
#include "app/web/site_host.h"
#include "app/web/page_present.h"
#include "app/web/touch_input.h"
#include "core/lessons/lesson.h"
#include "core/state/state_json.h"
#include "ui/tutor_app.h"

// ---- the browser's side ----------------------------------------------------------------------

// Offers a file of the page's memory file system as a download named after it.
EM_JS(void, js_download, (const char* path), {
    const p = UTF8ToString(path);
    const data = FS.readFile(p);
    const name = p.split('/').pop();
    const type = name.endsWith('.png') ? 'image/png' : name.endsWith('.json') ? 'application/json' : 'text/plain';
    const url = URL.createObjectURL(new Blob([data], {type : type}));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
    if (Module.onDownload) Module.onDownload(name);
});

EM_JS(void, js_copy_text, (const char* text), {
    const t = UTF8ToString(text);
    Module.lastCopied = t;
    if (navigator.clipboard)
        navigator.clipboard.writeText(t).catch((e) => console.warn('gltutor: clipboard: ' + e));
});

EM_JS(void, js_open_picker, (), {
    const input = document.getElementById('gltutor-open');
    if (input) input.click();
});

EM_JS(void, js_toggle_fullscreen, (), {
    if (document.fullscreenElement)
        document.exitFullscreen();
    else
        document.documentElement.requestFullscreen().catch(() => {});
});

EM_JS(void, js_store_session, (const char* json), {
    try {
        localStorage.setItem('gltutor-session', UTF8ToString(json));
    } catch (e) {
        console.warn('gltutor: the session is not kept in this browser: ' + e);
    }
});

// The stored session, or null; the caller frees it.
EM_JS(char*, js_stored_session, (), {
    let s = null;
    try {
        s = localStorage.getItem('gltutor-session');
    } catch (e) {
    }
    if (!s) return 0;
    const n = lengthBytesUTF8(s) + 1;
    const p = _malloc(n);
    stringToUTF8(s, p, n);
    return p;
});

EM_JS(void, js_keep_broken_session, (), {
    try {
        localStorage.setItem('gltutor-session.broken', localStorage.getItem('gltutor-session'));
        localStorage.removeItem('gltutor-session');
    } catch (e) {
    }
});

// Emscripten's GLFW listens for gamepads, and a page that does makes the browser poll them
// 60 times a second for as long as it is open (about 0.02 cores here, more than the rest of
// an idle page). The tutor takes no gamepad input: the listeners go.
EM_JS(void, js_stop_gamepad_polling, (), {
    window.removeEventListener('gamepadconnected', GLFW.onGamepadConnected, true);
    window.removeEventListener('gamepaddisconnected', GLFW.onGamepadDisconnected, true);
});

// Whether the WebGL context is lost (app/web/gltutor.html): nothing is drawn until the page
// starts again with a new one.
EM_JS(bool, js_context_lost, (), { return !!Module.contextLost; });

EM_JS(void, js_first_frame, (), {
    const loading = document.getElementById('gltutor-loading');
    if (loading) loading.remove();
    Module.firstFrameTime = performance.now();
    if (Module.onFirstFrame) Module.onFirstFrame();
});

namespace gt {
namespace {

struct Page {
    GLFWwindow* win = nullptr;
    std::unique_ptr<ui::TutorApp> app;
    std::optional<web::Present> asked_present;  // ?present=, else the presenter chooses
    web::PagePresenter presenter;
    bool frame_requested = false;  // an animation frame is asked for
    bool input = true;  // an event since the last build
    bool only_motion = false;  // and every one of them a move of the pointer
    int quiet = 0;      // builds in a row that drew nothing
    int frames = 0;     // frames drawn
    int builds = 0;     // frames built
    int builds_since_session_check = 0;
    std::string stored_session;
    std::string layout;     // gltutor_layout_json's answer
    std::string clipboard;  // ImGui's clipboard: what was copied, or pasted into the page
    std::set<std::string> quiet_saves;  // gltutor_save_png's files: not downloaded
    web::LessonSite site;  // ?lesson= from the course site, its progress, Copy link
};

Page& page() {
    static Page p;
    return p;
}

void tick();

EM_BOOL on_animation_frame(double, void*) {
    page().frame_requested = false;
    tick();
    return EM_FALSE;  // one frame; tick() asks for the next if it needs one
}

// The next animation frame builds a frame; asked for once however many events come first.
void request_frame() {
    Page& p = page();
    if (p.frame_requested) return;
    p.frame_requested = true;
    emscripten_request_animation_frame(on_animation_frame, nullptr);
}

void note_input() {
    Page& p = page();
    p.only_motion = false;
    p.input = true;
    request_frame();
}

// A move of the pointer: while a number is dragged, a frame that took only moves has applied
// them before its layout (CommandWindow::apply_drag_motion) and shows all they changed.
void note_motion() {
    Page& p = page();
    if (!p.input) p.only_motion = true;
    p.input = true;
    request_frame();
}

// The input goes to ImGui through its GLFW backend's callbacks, called from ours. Dear ImGui
// 1.86 reads a key as down or up once per frame, so a key pressed and released between two
// frames (a quick tap while the page draws slowly, on software WebGL) would never be seen: its
// release is held back until a frame has seen the press.
struct HeldRelease {
    int key, scancode, mods;
};
std::set<int> pressed_since_frame;
std::vector<HeldRelease> held_releases;

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
    note_input();
    if (action == GLFW_RELEASE && pressed_since_frame.count(key)) {
        held_releases.push_back({key, scancode, mods});
        return;
    }
    if (action == GLFW_PRESS) pressed_since_frame.insert(key);
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
    if (const std::optional<ui::Key> k = tutor_key(key, action, mods)) page().app->key(*k);
}
void release_held_keys() {
    pressed_since_frame.clear();
    for (const HeldRelease& r : held_releases) ImGui_ImplGlfw_KeyCallback(page().win, r.key, r.scancode, GLFW_RELEASE, r.mods);
    if (!held_releases.empty()) note_input();  // the next frame sees the release
    held_releases.clear();
}
void on_char(GLFWwindow* w, unsigned c) {
    note_input();
    ImGui_ImplGlfw_CharCallback(w, c);
}
void on_cursor(GLFWwindow*, double, double) { note_motion(); }  // ImGui 1.86 polls the pointer
void on_button(GLFWwindow* w, int button, int action, int mods) {
    note_input();
    ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);  // it keeps a press for a frame
}
void on_scroll(GLFWwindow* w, double x, double y) {
    note_input();
    ImGui_ImplGlfw_ScrollCallback(w, x, y);
}
void on_focus(GLFWwindow* w, int focused) {
    note_input();
    ImGui_ImplGlfw_WindowFocusCallback(w, focused);
}
void on_enter(GLFWwindow* w, int entered) {
    note_input();
    ImGui_ImplGlfw_CursorEnterCallback(w, entered);
}

void on_drop(GLFWwindow*, int count, const char** paths);

// The canvas fills the page; its size in pixels follows the page's.
void fit_canvas() {
    double css_w = 0, css_h = 0;
    emscripten_get_element_css_size("#canvas", &css_w, &css_h);
    const int w = std::max(ui::kMinWindowWidth / 2, static_cast<int>(css_w));
    const int h = std::max(ui::kMinWindowHeight / 2, static_cast<int>(css_h));
    int cur_w = 0, cur_h = 0;
    glfwGetWindowSize(page().win, &cur_w, &cur_h);
    if (w != cur_w || h != cur_h) {
        glfwSetWindowSize(page().win, w, h);
        page().app->invalidate();
        note_input();
    }
}

// The session, into the browser's storage whenever it changed (checked every 30 builds and
// when the page is hidden): nothing is lost when the tab closes.
void keep_session(bool now) {
    Page& p = page();
    if (!now && ++p.builds_since_session_check < 30) return;
    p.builds_since_session_check = 0;
    std::string json = session_to_json(p.app->session());
    if (json == p.stored_session) return;
    js_store_session(json.c_str());
    p.stored_session = std::move(json);
}

void tick() {
    Page& p = page();
    if (js_context_lost()) return;  // every GL object is gone: the page starts again when it is back
    fit_canvas();
    const bool busy = p.input || p.quiet < 2 || p.app->settling() || p.app->animating();
    if (!busy) return;  // settled: no more animation frames until something happens
    const bool only_motion = p.input && p.only_motion;
    p.input = false;
    int fb_w = 1, fb_h = 1;
    glfwGetFramebufferSize(p.win, &fb_w, &fb_h);
    if (p.presenter.begin_frame(fb_w, fb_h)) p.app->invalidate();  // its pixels are new
    bool drew = false;
    // A build whose input changed the scene during the layout (a click, a key; not a drag's
    // motion, applied before it) laid out some of it as it was before the change: it is built
    // again at once, and only the last build is drawn, so that one animation frame draws the
    // edit whole, code and views, once. So too while a window appears (measured unseen first).
    bool built = false, built_once = false;
    for (int build = 0; build < 3; ++build) {
        ImGui_ImplGlfw_NewFrame();
        ImGuiIO& io = ImGui::GetIO();
        io.DeltaTime = std::max(io.DeltaTime, 1e-4f);  // ImGui needs time to pass between builds
        try {
            p.app->build_frame(fb_w, fb_h);
        } catch (const std::exception& e) {
            // What the desktop reports on its terminal and exits for: the page can only say so.
            emscripten_log(EM_LOG_ERROR, "gltutor: error: %s", e.what());
            built = false;  // ImGui's frame was left unfinished: nothing to draw
            break;
        }
        built = true;
        built_once = build == 0;
        ++p.builds;
        if (!p.app->built_stale() && !p.app->settling()) break;
    }
    try {
        if (built) drew = p.app->draw_frame();
    } catch (const std::exception& e) {
        emscripten_log(EM_LOG_ERROR, "gltutor: error: %s", e.what());
    }
    if (drew) p.presenter.present(p.app->damage(), fb_w, fb_h);
    if (built) web::update_mirror();  // the accessible mirror follows the frame (app/web/a11y_mirror.h)
    release_held_keys();
    p.quiet = drew ? 0 : p.quiet + 1;
    // A frame of a drag's moves alone, built once, leaves nothing to settle: the next build
    // waits for the next move (one build per move instead of two; the first of the two builds
    // that drew nothing, which other input waits for, is skipped).
    if (drew && only_motion && built_once && p.app->command_window().dragging() && !p.app->settling() &&
        !p.app->animating())
        p.quiet = 2;
    if (drew && ++p.frames == 1) js_first_frame();
    const ui::Requests rq = p.app->take_requests();
    if (rq.toggle_fullscreen) js_toggle_fullscreen();
    // rq.quit: a page cannot close its tab; Esc has done its other work (closing a dialog).
    keep_session(false);
    p.site.after_frame();
    if (p.input || p.quiet < 2 || p.app->settling() || p.app->animating()) request_frame();
}

const char* clipboard_get(void*) { return page().clipboard.c_str(); }
void clipboard_set(void*, const char* text) {
    page().clipboard = text;
    js_copy_text(text);
}

bool ends_with(const std::string& s, const char* suffix) {
    const size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// A file the student chose or dropped: a session or state file opens as on the desktop
// (Ctrl+O), anything else as a model (an OBJ, with its MTL beside it).
void open_path(const std::string& path) {
    std::string lower = path;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ends_with(lower, ".json"))
        page().app->open_file(path);
    else
        page().app->drop_file(path);
    page().app->invalidate();
    note_input();
}

void on_drop(GLFWwindow*, int count, const char** paths) {
    // An OBJ dropped with its MTL: open the OBJ (or a session), whichever order they come in.
    for (int i = 0; i < count; ++i) {
        const std::string p = paths[i];
        if (!ends_with(p, ".mtl") && !ends_with(p, ".MTL")) {
            open_path(p);
            return;
        }
    }
}

ui::AppOptions options_from_page(int argc, char** argv) {
    ui::AppOptions ao;
    bool fresh = false;
    std::string lesson, step;
    // The page's address gives these (?tutor=lightposition&lecture=1&fresh=1&model=al), as the
    // command line gives the desktop's; the page script turns them into arguments.
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i], v = argv[i + 1];
        if (k == "tutor") {
            if (v == "lightmaterial") ao.tutor = Tutor::LightMaterial;
            if (v == "lightposition") ao.tutor = Tutor::LightPosition;
        } else if (k == "lecture") {
            ao.lecture = v == "1";
        } else if (k == "fresh") {
            fresh = v == "1";
        } else if (k == "model") {
            ao.model = v;
        } else if (k == "present") {  // for measuring: copy, preserve, blit or whole
            page().asked_present = web::present_named(v);
        } else if (k == "lesson") {  // ?lesson=week3&step=4: fetched from the site (app/web/lesson_site.h)
            lesson = v;
        } else if (k == "step") {
            step = v;
        }
    }
    page().site.take_address(lesson, step, fresh);
    if (!fresh) {
        if (char* stored = js_stored_session()) {
            try {
                ao.session = session_from_json(stored, "the session kept in this browser");
                page().stored_session = stored;
            } catch (const std::exception& e) {
                js_keep_broken_session();
                ao.startup_note = std::string("The last session was not restored: ") + e.what() +
                                  " (kept in this browser's storage as gltutor-session.broken)";
            }
            std::free(stored);
        }
    }
    page().site.take_session(ao.session);
    ao.copy_link = [] { page().site.copy_link(); };
    ao.skip_unchanged_frames = true;
    // Built without pthreads: a model or lesson file is read on this thread, in the frame after
    // the one that drew its progress bar (ui/shell/background_loads.h).
    ao.loads = JobMode::Deferred;
    ao.file_written = [](const std::string& path) {
        if (!page().quiet_saves.erase(path)) js_download(path.c_str());
    };
    ao.open_file_picker = [] { js_open_picker(); };
    return ao;
}

}  // namespace
}  // namespace gt

// ---- what the page's script and the tests call -----------------------------------------------

extern "C" {

// A file the page wrote into its memory file system (the file chooser's choice).
EMSCRIPTEN_KEEPALIVE void gltutor_open(const char* path) { gt::open_path(path); }

// Where things are, as the desktop's GLTUTOR_LAYOUT_FILE gives it (layout_json()).
EMSCRIPTEN_KEEPALIVE const char* gltutor_layout_json() {
    gt::page().layout = gt::page().app->layout_json();
    return gt::page().layout.c_str();
}

EMSCRIPTEN_KEEPALIVE int gltutor_frames() { return gt::page().frames; }

// The active tutor's state, as `gltutor state` prints it.
EMSCRIPTEN_KEEPALIVE const char* gltutor_state_json() {
    gt::page().layout = gt::scene_to_json(gt::page().app->active().scene());
    return gt::page().layout.c_str();
}

// Saves the screen view (or the whole canvas) as a PNG in the page's file system, as F12's
// dialog does, but without offering it as a download (the page's test reads it from there).
EMSCRIPTEN_KEEPALIVE void gltutor_save_png(const char* path, int whole_window) {
    gt::page().quiet_saves.insert(path);
    gt::page().app->save_png(path, whole_window != 0);
    gt::note_input();
}

// Text pasted into the page (the browser's paste event): what ImGui's Ctrl+V pastes.
EMSCRIPTEN_KEEPALIVE void gltutor_paste(const char* text) { gt::page().clipboard = text; }

// Frames built so far (drawn or found unchanged): a page that sleeps builds none.
EMSCRIPTEN_KEEPALIVE int gltutor_builds() { return gt::page().builds; }

// How frames reach the screen (app/web/page_present.h): "copy", "preserve", "blit" or "whole".
EMSCRIPTEN_KEEPALIVE const char* gltutor_present() {
    switch (gt::page().presenter.mode()) {
        case gt::web::Present::Copy: return "copy";
        case gt::web::Present::Preserve: return "preserve";
        case gt::web::Present::Blit: return "blit";
        case gt::web::Present::Whole: return "whole";
    }
    return "";
}

// The page is being hidden or closed: keep the session now.
EMSCRIPTEN_KEEPALIVE void gltutor_page_hidden() {
    gt::keep_session(true);
    gt::page().site.flush();
}

// What the page's renderer makes of a student's shader, as the Shader page builds it: whether
// it built, and each diagnostic at the student's own line (the page's test holds them to the
// desktop's), as JSON: {"built": true|false, "diagnostics": [{"stage", "line", "message"}]}.
EMSCRIPTEN_KEEPALIVE const char* gltutor_shader_build(const char* vertex, const char* fragment) {
    const gt::StudentPrograms::Drawn d = gt::page().app->renderer().student_program({vertex, fragment});
    nlohmann::json j{{"built", d.current}, {"diagnostics", nlohmann::json::array()}};
    if (d.build)
        for (const gt::GlslDiagnostic& g : d.build->diagnostics)
            j["diagnostics"].push_back({{"stage", gt::stage_name(g.stage)}, {"line", g.line}, {"message", g.message}});
    gt::page().layout = j.dump();
    return gt::page().layout.c_str();
}

}  // extern "C"

int main(int argc, char** argv) {
    using namespace gt;
    glfwSetErrorCallback([](int, const char* what) { emscripten_log(EM_LOG_ERROR, "gltutor: GLFW: %s", what); });
    if (!glfwInit()) {
        emscripten_log(EM_LOG_ERROR, "gltutor: error: GLFW did not start");
        return 1;
    }
    js_stop_gamepad_polling();
    Page& p = page();
    ui::AppOptions ao = options_from_page(argc, argv);
    if (!p.presenter.make_context(p.asked_present, "#canvas")) {
        emscripten_log(EM_LOG_ERROR, "gltutor: error: this browser offers no WebGL 2");
        return 1;
    }
    ao.preserved_framebuffer = p.presenter.preserves();
    // Copy's WebGL context is its own canvas's; GLFW's window is then the shown canvas, for input.
    glfwWindowHint(GLFW_CLIENT_API, p.presenter.window_has_context() ? GLFW_OPENGL_ES_API : GLFW_NO_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    glfwWindowHint(GLFW_ALPHA_BITS, 0);  // an opaque canvas: ImGui's blending must not show the page
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    double css_w = 1280, css_h = 800;
    emscripten_get_element_css_size("#canvas", &css_w, &css_h);
    p.win = glfwCreateWindow(static_cast<int>(css_w), static_cast<int>(css_h), "gltutor", nullptr, nullptr);
    if (!p.win) {
        emscripten_log(EM_LOG_ERROR, "gltutor: error: GLFW made no window on the page's canvas");
        return 1;
    }
    glfwMakeContextCurrent(p.win);
    cache_gl_state_queries();  // ImGui's state queries answered without a round trip

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui_ImplGlfw_InitForOpenGL(p.win, false);  // our callbacks call the backend's
    glfwSetKeyCallback(p.win, on_key);
    glfwSetCharCallback(p.win, on_char);
    glfwSetCursorPosCallback(p.win, on_cursor);
    glfwSetMouseButtonCallback(p.win, on_button);
    glfwSetScrollCallback(p.win, on_scroll);
    glfwSetWindowFocusCallback(p.win, on_focus);
    glfwSetCursorEnterCallback(p.win, on_enter);
    glfwSetDropCallback(p.win, on_drop);
    web::install_touch_input();  // a finger as the mouse (app/web/touch_input.h)
    ImGuiIO& io = ImGui::GetIO();
    io.GetClipboardTextFn = clipboard_get;  // emscripten's GLFW has no clipboard
    io.SetClipboardTextFn = clipboard_set;

    // A resize of the page (or fullscreen) changes the canvas's size: the next frame fits it.
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, false,
                                   [](int, const EmscriptenUiEvent*, void*) -> EM_BOOL {
                                       note_input();
                                       return EM_FALSE;
                                   });

    p.app = std::make_unique<ui::TutorApp>(ao);
    web::attach_mirror(*p.app, note_input);
    p.site.start(web::site_host(*p.app, [] { note_input(); }));
    request_frame();
    return 0;
}
