// tutor_app.h: both classic tutors in one split window, over the shared render core.
//
// Demonstrates keeping the platform apart from the UI, as Dear ImGui's examples keep backends
// apart: TutorApp knows ImGui, its OpenGL2 renderer and gt::Renderer, never GLFW. A window
// (app/window.cpp) or an offscreen context (bench/, tests) creates the ImGui context, feeds it
// input and calls frame(); the same frames are drawn in both.
//
// Each tutor keeps its own state: a Scene, its Editor, its page, its world-view orbit camera
// and whether the world view shows the model.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/render/gl33.h"
#include "core/render/render.h"
#include "core/state/scene.h"
#include "core/state/state_json.h"
#include "ui/command_window.h"
#include "ui/damage.h"
#include "core/state/editor.h"
#include "core/code/export.h"
#include "core/lessons/lesson.h"
#include "ui/edit.h"
#include "ui/inspector_panel.h"
#include "ui/layout.h"
#include "ui/lecture_panel.h"
#include "ui/lessons/lesson_panel.h"
#include "ui/pages.h"
#include "ui/theme.h"
#include "ui/view_cache.h"
#include "ui/view_parts.h"
#include "ui/view_renderer.h"

struct ImVec4;

namespace gt::ui {

// Shortcut keys, as the platform reports them (it maps its own key codes to these).
enum class Key {
    M, L, S, R, T, Escape, Lecture /* F5 */, Fullscreen /* F11 */, Undo, Redo,
    C,              // the "All code" page, and back
    V,              // the "Shader version" page, and back
    ResetAll,       // Shift+R: the whole tutor, not just the page
    SaveSession,    // Ctrl+S
    OpenFile,       // Ctrl+O: a session, or one tutor's state file
    CopyCode,       // Ctrl+C: the snippet to the clipboard
    ExportCode,     // Ctrl+E: a .c file
    SaveScreenPng,  // F12: the screen-space view
    SaveWindowPng,  // Shift+F12: the whole window
    // The lecture's controls (ui/lecture_panel.h, ui/inspector_panel.h).
    Flat,           // f: GL_FLAT / GL_SMOOTH
    Wireframe,      // w: fill, wireframe, fill + wireframe
    Shading,        // p: fixed function, per-pixel Phong, split
    Animate,        // a: orbit the selected light
    Inspector,      // i: clicks and drags in the screen view inspect
    Shader,         // g: the GLSL source window
    LecturePanel,   // F6: the lecture controls as a panel
    Light0, Light1, Light2, Light3, Light4, Light5, Light6, Light7,  // 0..7: select a light
    Help,           // F1: the keyboard shortcuts
    PageUp, PageDown,  // the lesson's previous and next step (presenter remotes send these)
};

// The in-window dialogs that ask for a path (ui/tutor_app_files.cpp).
enum class FileDialog { None, SaveSession, OpenFile, Export, ScreenPng, WindowPng, OpenLesson, SaveAnswers };

struct AppOptions {
    std::optional<Tutor> tutor;         // the tab to show, else the state's, the session's, lightmaterial
    std::optional<Scene> state;         // a loaded state, for the tutor it names
    std::optional<std::string> model;   // a model for the starting tutor
    bool lecture = false;
    float content_scale = 1;            // the monitor's (HiDPI)
    std::string font_path = GLTUTOR_FONT;
    std::optional<Session> session;     // the last session, restored at start
    std::string startup_note;           // shown in the status line (a session not restored)
    // A window sets this: a frame that would draw exactly what is on screen draws nothing
    // (frame() returns false and the platform does not swap). Offscreen users (tests, the
    // benchmark) draw every frame unless they ask.
    bool skip_unchanged_frames = false;
    // The web page's equivalents of what a desktop does with paths; unset on
    // the desktop. file_written: a file the student saved (a session, an export, a PNG) was
    // written, and the page offers it as a download. (Copy code needs no hook: it goes through
    // ImGui's clipboard, which the page sets to the system's.)
    // open_file_picker: Ctrl+O and Open... show the browser's file chooser instead of asking
    // for a path (what is chosen arrives through drop_file).
    std::function<void(const std::string& path)> file_written;
    std::function<void()> open_file_picker;
    // The framebuffer keeps each frame's pixels until the next one draws (a window that
    // presents with glXCopySubBufferMESA, an offscreen context): a frame then draws only what
    // changed (ui/damage.h), and damage() says where.
    bool preserved_framebuffer = false;
    // --lesson LESSON [--step N]: the lesson panel opens on that step (read and checked before
    // the window opened; the step is within the lesson).
    std::optional<LessonOpen> lesson;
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
    CodeSize code_extent{};        // the largest code of its pages so far, at code scale 1
    float code_extent_font_px = 0; //   measured in this font size
};

class TutorApp {
public:
    // Needs a current ImGui context and GL context; initialises ImGui's OpenGL2 renderer.
    explicit TutorApp(const AppOptions& opt);
    ~TutorApp();
    TutorApp(const TutorApp&) = delete;
    TutorApp& operator=(const TutorApp&) = delete;

    // One frame: ImGui::NewFrame (the platform has set io.DisplaySize and the input), the menu
    // bar, the command window and the two views, drawn into the current GL framebuffer of
    // fb_width x fb_height pixels. Does not swap. Each view is re-rendered only when what it
    // shows changed (ui/view_cache.h), else composited from its last picture. Returns whether
    // it drew: with skip_unchanged_frames, a frame identical to the last one drawn (the same
    // ImGui draw data, the same views) draws nothing.
    bool frame(int fb_width, int fb_height);
    // The two views alone, as frame() draws them (the benchmark's baseline).
    void draw_views_only(int fb_width, int fb_height);

    void key(Key k);                       // a shortcut key (ignored while typing)
    void drop_file(const std::string& path);  // a file dropped on the window: open it as a model
    void set_content_scale(float s);       // rebuilds the fonts before the next frame
    Requests take_requests();
    // Timed animation (a changed line's highlight fading, an orbiting light): the platform
    // draws frames paced to the display's refresh while this is true.
    bool animating() const { return command_.highlighting() || lecture_panel_.animating(); }
    // The UI has not settled yet without further input: a window is still appearing (ImGui
    // measures it unseen first), a pixel is to be read back for the inspector, a file is to be
    // loaded or a PNG written. The platform builds another frame.
    bool settling() const;
    bool wants_more_frames() const { return settling() || animating(); }
    // The window's contents were lost (exposed, resized): the next frame draws.
    void invalidate() { force_draw_ = true; }
    // Forget the views' pictures: the next frame renders them afresh (tests compare the two).
    void invalidate_view_cache() {
        for (ViewCache& c : view_cache_) c.invalidate();
        for (auto& k : last_rendered_) k.reset();
    }
    const ViewCache& view_cache(bool world) const { return view_cache_[world ? 1 : 0]; }
    int frames_drawn() const { return frame_count_; }
    // Where the last frame drawn changed the framebuffer, in GL window coordinates (origin
    // bottom left): the whole of it unless preserved_framebuffer. Empty when nothing changed.
    const std::vector<Viewport>& damage() const { return damage_gl_; }
    // The last frame drawn again, whole: the backgrounds cleared, both views rendered afresh,
    // all of ImGui's draw data (tests compare it with a frame that drew only what changed).
    void redraw_whole();

    Tutor tutor() const { return active_; }
    void set_tutor(Tutor t);
    bool lecture() const { return lecture_; }
    void set_lecture(bool on);
    TutorState& state(Tutor t) { return *tutors_[static_cast<int>(t)]; }
    TutorState& active() { return state(active_); }
    const Layout& layout() const { return layout_; }
    const CommandWindow& command_window() const { return command_; }
    LecturePanel& lecture_panel() { return lecture_panel_; }
    InspectorPanel& inspector() { return inspector_; }
    LessonPanel& lesson_panel() { return lesson_panel_; }
    // The active tutor, renderer and views, as the panels (and tests of them) act on them.
    PanelContext panel_context();
    const std::string& status() const { return status_; }
    bool status_is_error() const { return status_error_; }

    // Files, as the menus and keys use them (tests call them directly). Each returns whether
    // it worked; on failure the state is untouched and status() says why, naming the file.
    Session session() const;                      // both tutors, their pages, lecture
    bool save_session(const std::string& path);   // atomic; remembered for the next Ctrl+S
    bool open_file(const std::string& path);      // a session, or a state for its tutor
    const std::string& session_path() const { return session_path_; }
    std::string copy_code();                      // the snippet, also put on the clipboard
    bool export_file(const std::string& path, ExportFormat format, int width, int height);
    // PNGs are read back from the next frame drawn (without the dialog), then written.
    void save_png(const std::string& path, bool whole_window);
    void reset_page();                            // r: the values the page shows, one step
    void reset_all();                             // Shift+R: the whole tutor, one step
    // The open file dialog's name ("" when none), for tests and layout_json.
    std::string dialog_name() const;
    // One of the 19 classic materials (Ka, Kd, Ks, Se), as one undoable step.
    void apply_preset(const std::string& name);

    // The last frame's layout, span hit rectangles, menu items and code, as JSON (for tests
    // that drive the real window with xdotool; see app/window.cpp GLTUTOR_LAYOUT_FILE).
    std::string layout_json() const;
    // The Model menu's label ("Model") and, while it is open, each model's item, as the last
    // frame drew them (tests click them).
    const std::map<std::string, Rect>& model_menu_items() const { return model_menu_items_; }

private:
    void build_ui();
    void menu_bar();
    void command_panel();
    void view_panel(const char* id, const Rect& r, bool screen);
    void open_model_dialog();
    void shortcuts_window();
    void check_model(TutorState& ts);
    void open_model(const std::string& path);
    void reset();
    void file_dialog();
    void open_dialog(FileDialog kind);
    void capture_png_if_pending(bool after_ui);
    std::string next_png_name(bool whole_window) const;
    void apply_session(const Session& ses, const std::string& label);
    void set_note(std::string s);  // a success message for the status line
    void set_page(Page p);
    void undo(bool redo);
    void apply_fonts_if_needed();
    Viewport to_gl(const Rect& r, int fb_w, int fb_h) const;
    ViewKey view_key(bool world, int fb_w, int fb_h);
    // screen, world; only those whose flag is set
    void draw_views_cached(const std::array<ViewKey, 2>& keys, std::array<bool, 2> draw = {true, true});
    Box model_box(const ModelChoice& m);
    size_t ui_signature(size_t background) const;
    size_t background_signature(int fb_w, int fb_h) const;
    // The views to draw and the rectangles of the framebuffer to draw again, when it keeps the
    // last frame's pixels. full: everything (returned as one rectangle); set when only that
    // can be exact.
    std::vector<PixelRect> find_damage(const std::array<ViewKey, 2>& keys, bool& full, std::array<bool, 2>& views);
    void render_imgui_in(const std::vector<PixelRect>& rects);
    void paint(const std::array<ViewKey, 2>& keys, bool full, const std::vector<PixelRect>& damage,
               std::array<bool, 2> views, bool readbacks);
    void clear_rect(const Rect& r, const ImVec4& colour, int fb_w, int fb_h) const;
    void clear_pixels(const PixelRect& r, const ImVec4& colour, int fb_h) const;
    CodeStyle code_style(float scale) const;

    std::array<std::unique_ptr<TutorState>, 2> tutors_;
    Tutor active_ = Tutor::LightMaterial;
    bool lecture_ = false;
    float content_scale_ = 1;
    bool fonts_dirty_ = true;
    std::string font_path_;
    void ask_for_file_to_open();
    void ask_for_obj_to_open();
    Fonts fonts_;
    ViewRenderer renderer_;
    // The Shader version page's screen view: the same picture from its own shaders. Off for
    // good (fixed function draws, and the status line says why) if they do not build here.
    Gl33Renderer gl33_;
    bool gl33_failed_ = false;
    bool screen_by_gl33() const;
    CommandWindow command_;
    LecturePanel lecture_panel_;
    InspectorPanel inspector_;
    LessonPanel lesson_panel_;
    Layout layout_;
    Requests requests_;
    int extra_frames_ = 2;
    void set_status(std::string s);
    std::string status_;            // an error to show (bad OBJ file), until the next edit
    bool status_error_ = true;      // false: a note ("Saved ..."), shown in the help colour
    Scene status_scene_;            // the scene when it was set
    std::optional<std::string> pending_model_;
    bool open_dialog_ = false;
    bool show_shortcuts_ = false;
    char path_buf_[1024] = {};
    // The file dialog (sessions, export, PNG): which one, its fields and its last error.
    FileDialog dialog_kind_ = FileDialog::None, dialog_request_ = FileDialog::None;
    char dialog_path_[1024] = {};
    std::string dialog_error_, dialog_default_;
    int export_format_ = 0, export_size_[2] = {512, 512};  // export_format_: an ExportFormat
    std::string session_path_;      // the file Ctrl+S writes (opened from or last saved to)
    struct PendingPng {
        std::string path;
        bool whole_window = false;
        int requested_frame = 0;  // read back from a later frame, without the dialog
    };
    std::optional<PendingPng> pending_png_;
    // For layout_json: what the last frame drew where.
    CodeText shown_code_;
    int fb_width_ = 1, fb_height_ = 1;
    Viewport screen_viewport_{};  // the screen view this frame, GL pixels
    std::array<Rect, 2> tutor_tab_rects_{};
    static constexpr const char* kMoreMenu = "More";
    struct MenuRect {
        std::string label;
        Rect rect;           // in the bar, or in the "More" menu when folded (empty when closed)
        bool folded = false; // in "More"
        bool open = false;   // open this frame
    };
    std::vector<MenuRect> menu_rects_;
    int frame_count_ = 0;  // frames drawn
    int view_renders_ = 0;  // views rendered (not drawn from the view cache)
    int partial_frames_ = 0;  // frames that drew only what changed
    int view_parts_ = 0;  // views drawn only where their lighting or overlay changed (view_parts.h)
    // Screen, world: set when this frame draws the view only inside this rectangle (top-left
    // pixels); the rest of it on screen is the picture already.
    std::array<std::optional<PixelRect>, 2> view_scissor_;
    std::vector<std::pair<ModelChoice, Box>> model_boxes_;  // of the models drawn lately
    int build_count_ = 0;  // frames built (drawn or found unchanged)
    bool skip_unchanged_ = false;
    std::function<void(const std::string&)> file_written_;  // AppOptions' web hooks
    std::function<void()> open_file_picker_;
    bool force_draw_ = true;
    bool preserve_ = false;       // AppOptions::preserved_framebuffer
    UiDamage ui_damage_;
    size_t last_background_ = 0;  // background_signature() of the last frame drawn
    std::vector<Viewport> damage_gl_;
    size_t last_ui_signature_ = 0;
    std::optional<std::array<ViewKey, 2>> last_drawn_keys_;  // what the last drawn frame's views show
    std::array<ViewCache, 2> view_cache_;  // screen, world
    std::array<std::optional<ViewKey>, 2> last_rendered_;  // rendered, not yet kept
    std::map<std::string, Rect> model_menu_items_;
};

}  // namespace gt::ui
