// lecture_panel.h: the rest of the lighting lecture, beyond the two classic tutors.
//
// Demonstrates one set of actions behind three front ends: the "Lights" and "Lecture" menus,
// a compact floating panel (F6) and single keys (f w p a g 0-7) all call the same functions,
// and every one of them changes the scene only through the tutor's gt::Editor, so each is one
// undo step, clamped by the parameter table, and its code appears in the command window.
// Covered: GL_LIGHT0..7, glShadeModel, glPolygonMode with the offset overlay, tessellation,
// the three light motions, an orbiting light, term isolation, GL_NORMALIZE with glScalef,
// fixed function / per-pixel Phong / split, and a window with the GLSL source in use.
#pragma once

#include <map>
#include <string>

#include "core/state/scene.h"
#include "ui/layout.h"
#include "ui/view_renderer.h"

namespace gt {
}

namespace gt::ui {

struct TutorState;
class CommandWindow;
struct Fonts;
enum class Key;

// What a panel needs of the app for one frame.
struct PanelContext {
    TutorState& ts;      // the active tutor
    ViewRenderer& renderer;  // meshes (tessellation), the Phong program and its log
    CommandWindow& command;
    const Fonts& fonts;
    bool lecture = false;  // projector mode
    float content_scale = 1;
    Rect screen{}, world{}, code{};  // this frame's views and command window, window coordinates
};

class LecturePanel {
public:
    // Before the layout: advances the orbit by dt seconds and decides whether the pages print
    // the lecture's lines.
    void update(PanelContext& c, float dt);
    // The "Lights" and "Lecture" menus come from the one table of actions (ui/shell/actions.h);
    // the bar notes where it drew them, and draws at its right end a strip "Light 0 1 ... 7"
    // that selects the light (skipped when the bar has no room).
    void note_menu(const char* name);  // where the bar drew "menu NAME" (tests find it)
    void light_strip(PanelContext& c);  // the strip: call last in the bar
    // The panel and the shader window, when open.
    void draw(PanelContext& c);
    // A lecture shortcut; false when `k` is not one.
    bool key(Key k, PanelContext& c);

    // The actions. Each is one undo step.
    void select_light(PanelContext& c, int light);  // not an edit: which light the pages show
    void set_light_enabled(PanelContext& c, int light, bool on);
    void set_flat(PanelContext& c, bool flat);
    void set_polygon_mode(PanelContext& c, PolygonMode m);
    void set_shading(PanelContext& c, Shading sh);
    void set_light_space(PanelContext& c, LightSpace sp);
    void lamp_at_eye(PanelContext& c);  // the miner's lamp: before gluLookAt, at (0, 0, 0, 1)
    void set_term(PanelContext& c, const char* path, bool on);  // "terms.specular"
    void only_term(PanelContext& c, const char* path);          // that term alone
    void set_normalize(PanelContext& c, bool on);
    void set_uniform_scale(PanelContext& c, float s);
    void set_tessellation(PanelContext& c, int n);
    void apply_scene_preset(PanelContext& c, const std::string& name);

    // The orbit: the selected light turns about the world's y axis. The whole run is one undo
    // step (Ctrl+Z afterwards puts the light back where it started); the app redraws
    // continuously only while it runs.
    void start_orbit(PanelContext& c);
    void stop_orbit(TutorState& ts);  // ends the step; harmless when not orbiting
    bool animating() const { return orbit_ts_ != nullptr; }
    float orbit_degrees_per_second = 45;

    bool panel_open = false;
    void show_tab(int index) { requested_tab_ = index; }  // 0 lights, 1 shading, 2 terms and normals
    int tab() const { return tab_; }
    bool shader_open = false;
    // The status line's note while Phong is asked for but its program failed, else empty.
    std::string fallback_note(PanelContext& c) const;
    // Where the panel and the shader window were drawn (empty when closed), for layout_json.
    Rect panel_rect() const { return panel_open ? panel_rect_ : Rect{}; }
    Rect shader_rect() const { return shader_open ? shader_rect_ : Rect{}; }
    // Where this frame drew its widgets ("light 3", "enable 3", "tab 3", "flat", "orbit",
    // "terms.specular", "normalize", "shading 1", "polygons 2"), for tests that click them.
    const std::map<std::string, Rect>& items() const { return items_; }
    // The text the shader window showed last frame (source or log).
    const std::string& shader_text() const { return shader_text_; }

private:
    void panel_contents(PanelContext& c);
    void light_grid(PanelContext& c);
    void sliders(PanelContext& c);  // both of:
    void tessellation_slider(PanelContext& c);
    void scale_sliders(PanelContext& c);
    void shader_window(PanelContext& c);
    void world_labels(PanelContext& c);
    void split_labels(PanelContext& c);
    void end_orbit_step(TutorState& ts);    // a discrete edit during the orbit is its own step
    void note_item(const std::string& id);  // the last widget's rectangle, into items_

    TutorState* orbit_ts_ = nullptr;  // the tutor whose light orbits, or none
    int orbit_light_ = 0;
    Rect panel_rect_{}, shader_rect_{};
    Rect placed_for_{};  // the world view the panel was last placed in (re-placed on change)
    Rect shader_placed_for_{};
    int shader_tab_ = 1;  // fragment first: that is where the lighting is
    bool log_shown_for_failure_ = false;
    std::map<std::string, Rect> items_;
    int tab_ = 0, requested_tab_ = -1;
    std::string shader_text_;
};

}  // namespace gt::ui
