// tutor_app.h: both classic tutors in one split window, over the shared render core.
//
// Demonstrates keeping the platform apart from the UI, as Dear ImGui's examples keep backends
// apart: TutorApp knows ImGui and the render core, never GLFW. A window (app/window.cpp) or an
// offscreen context (bench/, tests) creates the ImGui context, feeds it input and calls
// frame(); the same frames are drawn in both.
//
// TutorApp coordinates: the two tutors and the active one, the actions every front end calls
// (the table of actions ui/shell/actions.h, which the menus ui/shell/menu_bar.h and the keys
// ui/shell/shortcuts.h read; panels ui/command_panel.h, ui/view_panels.h, ui/lecture_panel.h,
// ui/inspector_panel.h, the lesson ui/lessons/ and its writing ui/authoring/, dialogs
// ui/file_dialogs.h), and the frame: it
// builds ImGui's frame, then hands the views' keys and the draw data to the compositor
// (ui/frame/compositor.h), which decides what to draw again.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/code/export.h"
#include "core/lessons/lesson.h"
#include "core/state/editor.h"
#include "core/state/scene.h"
#include "core/state/state_json.h"
#include "ui/authoring/authoring_panel.h"
#include "ui/command_panel.h"
#include "ui/command_window.h"
#include "ui/file_dialogs.h"
#include "ui/frame/compositor.h"
#include "ui/inspector_panel.h"
#include "ui/layout.h"
#include "ui/lecture_panel.h"
#include "ui/lessons/lesson_panel.h"
#include "ui/pages.h"
#include "ui/shader/shader_page.h"
#include "ui/shell/actions.h"
#include "ui/shell/background_loads.h"
#include "ui/shell/keyboard_walk.h"
#include "ui/shell/menu_bar.h"
#include "ui/shell/progress_overlay.h"
#include "ui/shell/shortcuts.h"
#include "ui/theme.h"
#include "ui/tutor_views.h"

namespace gt::ui {

struct AppOptions {
    std::optional<Tutor> tutor;         // the tab to show, else the state's, the session's, lightmaterial
    std::optional<Scene> state;         // a loaded state, for the tutor it names
    std::optional<std::string> model;   // a model for the starting tutor
    std::optional<StudentShader> shader;  // a student's shader for it (--fragment-shader ...)
    bool lecture = false;
    float content_scale = 1;            // the monitor's (HiDPI)
    std::string font_path = GLTUTOR_FONT;
    std::optional<Session> session;     // the last session, restored at start
    std::string startup_note;           // shown in the status line (a session not restored)
    // A window sets this: a frame that would draw exactly what is on screen draws nothing
    // (frame() returns false and the platform does not swap). Offscreen users (tests, the
    // benchmark) draw every frame unless they ask.
    bool skip_unchanged_frames = false;
    // The web page's equivalents of what a desktop does with paths; unset on the desktop.
    // file_written: a file the student saved (a session, an export, a PNG, answers, a lesson)
    // was written, and the page offers it as a download. (Copy code needs no hook: it goes through
    // ImGui's clipboard, which the page sets to the system's.)
    // open_file_picker: Ctrl+O and Open... show the browser's file chooser instead of asking
    // for a path (what is chosen arrives through drop_file).
    std::function<void(const std::string& path)> file_written;
    std::function<void()> open_file_picker;
    // copy_link: Export > Copy link, an address of the page that opens this state and lesson
    // step (app/web/lesson_site.h); unset, the item is greyed out.
    std::function<void()> copy_link;
    // The framebuffer keeps each frame's pixels until the next one draws (a window that
    // presents with glXCopySubBufferMESA, an offscreen context): a frame then draws only what
    // changed (ui/frame/compositor.h), and damage() says where.
    bool preserved_framebuffer = false;
    // --lesson LESSON [--step N]: the lesson panel opens on that step (read and checked before
    // the window opened; the step is within the lesson).
    std::optional<LessonOpen> lesson;
    // How a model file or a lesson file is read (ui/shell/background_loads.h): Inline (at once,
    // the state changed when open_model returns: offscreen tests and tools), Thread (the
    // window: off the UI thread, a progress bar meanwhile), Deferred (the page: on the UI
    // thread, after a frame that shows the progress bar). wake: called on the worker thread
    // when a load ends (the window's event wait ends then).
    JobMode loads = JobMode::Inline;
    std::function<void()> wake;
};

// What the UI asks of the platform after a frame.
struct Requests {
    bool quit = false;
    bool toggle_fullscreen = false;
};

struct TutorState {
    explicit TutorState(const Scene& s) : initial(s), editor(s) {}

    const Scene& scene() const { return editor.scene(); }
    Scene initial;  // what r resets to: the defaults, or the state file it started from
    Editor editor;  // owns the scene: the only way it changes, with undo
    Page page = Page::Material;
    Page page_before_all_code = Page::Material;  // where c and v go back to
    WorldCamera world_camera{};
    bool show_model_in_world = true;
    int light = 0;                // the light the pages show and edit (GL_LIGHT0 + light)
    bool lecture_lines = false;   // the pages print the lecture's lines too (once used, kept)
    std::string last_good_model;  // the model to fall back to when a new one fails to load
    ShaderPage shader_page;        // the student's GLSL being typed, its tab and mode
    CodeSize code_extent{};        // the largest code of its pages so far, at code scale 1
    float code_extent_font_px = 0; //   measured in this font size
};

// The line under the code: an error (a bad OBJ file) or a note ("Saved ..."), until the next edit.
struct StatusLine {
    std::string text;
    bool error = true;  // false: a note, shown in the help colour
    Scene scene;        // the scene when it was set
};

class TutorApp {
public:
    // Needs a current ImGui context and GL context; initialises ImGui's renderer backend.
    explicit TutorApp(const AppOptions& opt);
    ~TutorApp();
    TutorApp(const TutorApp&) = delete;
    TutorApp& operator=(const TutorApp&) = delete;

    // One frame: ImGui::NewFrame (the platform has set io.DisplaySize and the input), the menu
    // bar, the command window and the two views, drawn into the current GL framebuffer of
    // fb_width x fb_height pixels. Does not swap. Returns whether it drew: with
    // skip_unchanged_frames, a frame identical to the one on screen draws nothing.
    bool frame(int fb_width, int fb_height) {
        build_frame(fb_width, fb_height);
        return draw_frame();
    }
    // frame() in two: the build (ImGui's frame, edits applied) and the drawing of the last
    // frame built. A platform that builds again at once (the page, after an edit, so that the
    // code shows the edit) draws only the last build: one drawing instead of two.
    void build_frame(int fb_width, int fb_height);
    bool draw_frame();
    // The last build changed the scene, or the tutor, after the panels began laying it out (a
    // click on GL_TRUE, a typed value, a key): some of what it laid out shows the state before
    // the change. A drag's motion is applied before the layout (CommandWindow::apply_drag_motion)
    // and does not count, nor does a step of an orbiting light.
    bool built_stale() const { return active_ != built_tutor_ || active().scene() != built_scene_; }
    // The two views alone, as frame() draws them (the benchmark's baseline).
    void draw_views_only(int fb_width, int fb_height);

    // A key press, as the platform maps it to the table of actions (ignored while typing).
    void key(Key k);
    void drop_file(const std::string& path);  // a file dropped on the window: open it as a model
    void set_content_scale(float s);       // rebuilds the fonts before the next frame
    Requests take_requests();
    Requests& requests() { return requests_; }
    // Timed animation (a changed line's highlight fading, an orbiting light): the platform
    // draws frames paced to the display's refresh while this is true.
    bool animating() const {
        return command_.highlighting() || lecture_panel_.animating() || active().shader_page.pending();
    }
    // The UI has not settled yet without further input: a window is still appearing (ImGui
    // measures it unseen first), a pixel is to be read back for the inspector, a file is to be
    // loaded or a PNG written. The platform builds another frame.
    bool settling() const;
    bool wants_more_frames() const { return settling() || animating(); }
    void more_frames() { extra_frames_ = std::max(extra_frames_, 2); }  // let the UI settle
    // The window's contents were lost (exposed, resized): the next frame draws.
    void invalidate() { compositor_.invalidate(); }
    // Forget the views' pictures: the next frame renders them afresh (tests compare the two).
    void invalidate_view_cache() { compositor_.invalidate_views(); }
    const ViewCache& view_cache(bool world) const { return compositor_.view_cache(world); }
    const Compositor& compositor() const { return compositor_; }
    int frames_drawn() const { return compositor_.counters().frames_drawn; }
    int frames_built() const { return build_count_; }  // drawn or found unchanged
    // Where the last frame drawn changed the framebuffer, in GL window coordinates (origin
    // bottom left): the whole of it unless preserved_framebuffer. Empty when nothing changed.
    const std::vector<Viewport>& damage() const { return compositor_.damage(); }
    // The last frame drawn again, whole (tests compare it with a frame that drew only what changed).
    void redraw_whole();

    // ---- the tutors, and the actions the menus, keys and panels share --------------------
    Tutor tutor() const { return active_; }
    void set_tutor(Tutor t);
    bool lecture() const { return lecture_; }
    void set_lecture(bool on);
    TutorState& state(Tutor t) { return *tutors_[static_cast<int>(t)]; }
    const TutorState& state(Tutor t) const { return *tutors_[static_cast<int>(t)]; }
    TutorState& active() { return state(active_); }
    const TutorState& active() const { return state(active_); }
    void set_page(Page p);
    void undo(bool redo);
    void reset_page();                            // r: the values the page shows, one step
    void reset_all();                             // Shift+R: the whole tutor, one step
    // One of the 19 classic materials (Ka, Kd, Ks, Se), as one undoable step.
    void apply_preset(const std::string& name);
    // Loads a model before it becomes the state: a bad file leaves the model and says why.
    // A file is read as AppOptions::loads says; the scene names it once it has loaded.
    void open_model(const std::string& path);
    // A lesson file from the dialog, read as AppOptions::loads says; the panel opens it then.
    // Returns false when it failed at once (the status line says why).
    bool open_lesson_file(const std::string& path);
    // The model or lesson file being read, and its progress bar.
    const BackgroundLoads& loads() const { return loads_; }
    const ProgressOverlay& progress_overlay() const { return progress_overlay_; }
    // Cancel (the overlay's button, Esc): the load in progress is dropped and nothing changes
    // (but for a model the scene already named, which goes back to the last one that loaded).
    // Returns whether a load was in progress.
    bool cancel_load();
    // Both tutors, their pages, the lecture panel and mode, as one undo step per tutor.
    void apply_session(const Session& ses, const std::string& label);
    Session session() const;                      // both tutors, their pages, lecture

    // ---- the parts, as the panels (and tests of them) use them ---------------------------
    const Layout& layout() const { return layout_; }
    Viewport screen_viewport() const { return screen_viewport_; }  // this frame's, GL pixels
    int fb_width() const { return fb_width_; }
    int fb_height() const { return fb_height_; }
    float content_scale() const { return content_scale_; }
    const Fonts& fonts() const { return fonts_; }
    CodeStyle code_style(float scale) const;
    CommandWindow& command_window() { return command_; }
    const CommandWindow& command_window() const { return command_; }
    const CommandPanel& command_panel() const { return command_panel_; }
    LecturePanel& lecture_panel() { return lecture_panel_; }
    const LecturePanel& lecture_panel() const { return lecture_panel_; }
    InspectorPanel& inspector() { return inspector_; }
    const InspectorPanel& inspector() const { return inspector_; }
    LessonPanel& lesson_panel() { return lesson_panel_; }
    const LessonPanel& lesson_panel() const { return lesson_panel_; }
    AuthoringPanel& authoring_panel() { return authoring_panel_; }
    const AuthoringPanel& authoring_panel() const { return authoring_panel_; }
    const TutorViews& views() const { return views_; }
    const MenuBar& menu_bar() const { return menu_bar_; }
    const KeyboardWalk& keyboard_walk() const { return keyboard_walk_; }
    FileDialogs& files() { return files_; }
    const FileDialogs& files() const { return files_; }
    Shortcuts& shortcuts() { return shortcuts_; }
    ViewRenderer& renderer() { return views_.renderer(); }
    bool screen_by_gl33() const { return views_.screen_by_gl33(active().page == Page::ShaderVersion); }
    // The active tutor, renderer and views, as the panels (and tests of them) act on them.
    PanelContext panel_context();
    // What the table's actions run with (ui/shell/actions.h): the active tutor and the parts.
    ActionContext action_context();

    const std::string& status() const { return status_.text; }
    bool status_is_error() const { return status_.error; }
    void set_status(std::string s);  // an error, until the next edit
    void set_note(std::string s);    // a success message
    void clear_status() { status_.text.clear(); }

    // Files, as the menus and keys use them (tests call them directly; ui/file_dialogs.h).
    bool save_session(const std::string& path) { return files_.save_session(*this, path); }
    bool open_file(const std::string& path) { return files_.open_file(*this, path); }
    const std::string& session_path() const { return files_.session_path(); }
    std::string copy_code() { return files_.copy_code(*this); }
    bool export_file(const std::string& path, ExportFormat format, int width, int height) {
        return files_.export_file(*this, path, format, width, height);
    }
    void save_png(const std::string& path, bool whole_window) { files_.save_png(*this, path, whole_window); }
    std::string dialog_name() const { return files_.dialog_name(); }

    // The last frame's layout, span hit rectangles, menu items and code, as JSON (for tests
    // that drive the real window with xdotool; ui/layout_json.h).
    std::string layout_json() const;
    // The Model menu's label ("Model") and, while it is open, each model's item.
    const std::map<std::string, Rect>& model_menu_items() const { return menu_bar_.model_items(); }

private:
    void build_ui();
    void layout_window();
    void check_model(TutorState& ts);
    void apply_finished_loads();
    void apply_load(FinishedLoad& f);
    bool loads_in_background() const { return loads_mode_ != JobMode::Inline; }
    // The model a view draws for this tutor: its scene's, or, while that one is still being
    // read, the last one that loaded.
    ModelChoice drawn_model(const TutorState& ts, const ModelChoice& m);
    void apply_fonts_if_needed();
    Viewport to_gl(const Rect& r) const;
    FrameInput frame_input();

    std::array<std::unique_ptr<TutorState>, 2> tutors_;
    Tutor active_ = Tutor::LightMaterial;
    bool lecture_ = false;
    float content_scale_ = 1;
    bool fonts_dirty_ = true;
    std::string font_path_;
    Fonts fonts_;
    TutorViews views_;  // both renderers: before the compositor, which draws with them
    Compositor compositor_;
    CommandWindow command_;
    CommandPanel command_panel_;
    LecturePanel lecture_panel_;
    InspectorPanel inspector_;
    LessonPanel lesson_panel_;
    AuthoringPanel authoring_panel_;
    MenuBar menu_bar_;
    FileDialogs files_;
    Shortcuts shortcuts_;
    ActionHost action_host_;  // the app's own operations, as the actions call them
    KeyboardWalk keyboard_walk_;  // Tab past the code, into the panels
    Layout layout_;
    Requests requests_;
    int extra_frames_ = 2;
    StatusLine status_;
    std::optional<std::string> pending_model_;
    JobMode loads_mode_ = JobMode::Inline;
    BackgroundLoads loads_;
    ProgressOverlay progress_overlay_;
    int fb_width_ = 1, fb_height_ = 1;
    Viewport screen_viewport_{};  // the screen view this frame, GL pixels
    int build_count_ = 0;         // frames built (drawn or found unchanged)
    Tutor built_tutor_ = Tutor::LightMaterial;  // what the last build began to lay out
    Scene built_scene_{};
};

}  // namespace gt::ui
