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
#include <memory>
#include <optional>
#include <string>

#include "core/render.h"
#include "core/scene.h"
#include "ui/command_window.h"
#include "core/editor.h"
#include "ui/edit.h"
#include "ui/layout.h"
#include "ui/pages.h"
#include "ui/theme.h"

struct ImVec4;

namespace gt::ui {

// Shortcut keys, as the platform reports them (it maps its own key codes to these).
enum class Key { M, L, S, R, T, Escape, Lecture /* F5 */, Fullscreen /* F11 */, Undo, Redo };

struct AppOptions {
    Tutor tutor = Tutor::LightMaterial;
    std::optional<Scene> state;         // a loaded state, for the tutor it names
    std::optional<std::string> model;   // a model for the starting tutor
    bool lecture = false;
    float content_scale = 1;            // the monitor's (HiDPI)
    std::string font_path = GLTUTOR_FONT;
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
    WorldCamera world_camera{};
    bool show_model_in_world = true;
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
    // fb_width x fb_height pixels. Does not swap.
    void frame(int fb_width, int fb_height);
    // The two views alone, as frame() draws them (the benchmark's baseline).
    void draw_views_only(int fb_width, int fb_height);

    void key(Key k);                       // a shortcut key (ignored while typing)
    void drop_file(const std::string& path);  // a file dropped on the window: open it as a model
    void set_content_scale(float s);       // rebuilds the fonts before the next frame
    Requests take_requests();
    // True while something needs frames without input (a drag's hover, a popup opening).
    bool wants_more_frames() const { return extra_frames_ > 0; }

    Tutor tutor() const { return active_; }
    void set_tutor(Tutor t);
    bool lecture() const { return lecture_; }
    void set_lecture(bool on);
    TutorState& state(Tutor t) { return *tutors_[static_cast<int>(t)]; }
    TutorState& active() { return state(active_); }
    const Layout& layout() const { return layout_; }
    const CommandWindow& command_window() const { return command_; }
    const std::string& status() const { return status_; }
    // One of the 19 classic materials (Ka, Kd, Ks, Se), as one undoable step.
    void apply_preset(const std::string& name);

    // The last frame's layout, span hit rectangles, menu items and code, as JSON (for tests
    // that drive the real window with xdotool; see app/window.cpp GLTUTOR_LAYOUT_FILE).
    std::string layout_json() const;

private:
    void build_ui();
    void menu_bar();
    void command_panel();
    void view_panel(const char* id, const Rect& r, bool screen);
    void open_model_dialog();
    void check_model(TutorState& ts);
    void open_model(const std::string& path);
    void reset();
    void set_page(Page p);
    void undo(bool redo);
    void apply_fonts_if_needed();
    Viewport to_gl(const Rect& r, int fb_w, int fb_h) const;
    void clear_rect(const Rect& r, const ImVec4& colour, int fb_w, int fb_h) const;
    CodeStyle code_style(float scale) const;

    std::array<std::unique_ptr<TutorState>, 2> tutors_;
    Tutor active_ = Tutor::LightMaterial;
    bool lecture_ = false;
    float content_scale_ = 1;
    bool fonts_dirty_ = true;
    std::string font_path_;
    Fonts fonts_;
    Renderer renderer_;
    CommandWindow command_;
    Layout layout_;
    Requests requests_;
    int extra_frames_ = 2;
    void set_status(std::string s);
    std::string status_;            // an error to show (bad OBJ file), until the next edit
    Scene status_scene_;            // the scene when it was set
    std::optional<std::string> pending_model_;
    bool open_dialog_ = false;
    char path_buf_[1024] = {};
    // For layout_json: what the last frame drew where.
    CodeText shown_code_;
    int fb_width_ = 1, fb_height_ = 1;
    Viewport screen_viewport_{};  // the screen view this frame, GL pixels
    std::array<Rect, 2> tutor_tab_rects_{};
    int frame_count_ = 0;
};

}  // namespace gt::ui
