// lecture_panel.cpp: the lecture's actions, the orbit and the keys; the menus, the panel and the
// shader window that call the same actions are in lecture_panel_widgets.cpp.
#include "lecture_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "core/state/editor.h"
#include "core/models/mesh.h"
#include "core/state/params.h"
#include "core/render/render.h"
#include "ui/command_window.h"
#include "ui/edit.h"
#include "ui/pages.h"
#include "ui/theme.h"
#include "ui/tutor_app.h"
#include "ui/ui_params.h"

namespace gt::ui {


// ---- actions --------------------------------------------------------------------------------

void LecturePanel::note_item(const std::string& id) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    items_[id] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

void LecturePanel::end_orbit_step(TutorState& ts) {
    // The orbit's open step is closed first so that this edit is a step of its own; the orbit
    // opens a new one on its next frame.
    if (orbit_ts_ == &ts && ts.editor.in_transaction()) ts.editor.end();
}

void LecturePanel::select_light(PanelContext& c, int light) {
    if (light < 0 || light >= kMaxLights || light == c.ts.light) return;
    c.command.cancel(c.ts.editor);             // the number being dragged is not on the page any more
    if (orbit_ts_ == &c.ts) stop_orbit(c.ts);  // the orbit belongs to the light it started on
    c.ts.light = light;
    c.ts.lecture_lines = true;
}

void LecturePanel::set_light_enabled(PanelContext& c, int light, bool on) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    c.ts.editor.set(param(light_param(light, "enabled")), 0, on ? 1.0f : 0.0f);
}

void LecturePanel::set_flat(PanelContext& c, bool flat) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    c.ts.editor.set(param("shade_model"), 0,
                    static_cast<float>(flat ? ShadeModel::Flat : ShadeModel::Smooth));
}

void LecturePanel::set_polygon_mode(PanelContext& c, PolygonMode m) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    c.ts.editor.set(param("polygon_mode"), 0, static_cast<float>(m));
}

void LecturePanel::set_shading(PanelContext& c, Shading sh) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    c.ts.editor.set(param("shading"), 0, static_cast<float>(sh));
}

void LecturePanel::set_light_space(PanelContext& c, LightSpace sp) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    c.ts.editor.set(param("light_space"), 0, static_cast<float>(sp));
}

void LecturePanel::lamp_at_eye(PanelContext& c) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    Editor& ed = c.ts.editor;
    ed.begin("lamp at the eye");
    ed.set(param("light_space"), 0, static_cast<float>(LightSpace::Eye));
    const ParamDesc& pos = param(light_param(c.ts.light, "position"));
    const float at_eye[4] = {0, 0, 0, 1};
    for (int k = 0; k < 4; ++k) ed.set(pos, k, at_eye[k]);
    ed.end();
}

void LecturePanel::set_term(PanelContext& c, const char* path, bool on) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    c.ts.editor.set(param(path), 0, on ? 1.0f : 0.0f);
}

void LecturePanel::only_term(PanelContext& c, const char* path) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    Editor& ed = c.ts.editor;
    ed.begin(std::string("only ") + path);
    for (const TermRow& t : kTerms) ed.set(param(t.path), 0, std::string(t.path) == path ? 1.0f : 0.0f);
    ed.end();
}

void LecturePanel::set_normalize(PanelContext& c, bool on) {
    c.command.cancel(c.ts.editor);
    end_orbit_step(c.ts);
    c.ts.editor.set(param("normalize"), 0, on ? 1.0f : 0.0f);
}

void LecturePanel::set_uniform_scale(PanelContext& c, float s) {
    Editor& ed = c.ts.editor;
    const bool own_step = !ed.in_transaction();
    if (own_step) ed.begin("set model_scale");
    for (int k = 0; k < 3; ++k) ed.set(param("model_scale"), k, s);
    if (own_step) ed.end();
}

void LecturePanel::set_tessellation(PanelContext& c, int n) {
    c.ts.editor.set(param("model.tessellation"), 0, static_cast<float>(n));
}

void LecturePanel::apply_scene_preset(PanelContext& c, const std::string& name) {
    Scene s = c.ts.scene();
    if (!gt::apply_scene_preset(s, name)) return;
    c.command.cancel(c.ts.editor);
    stop_orbit(c.ts);
    clamp_scene(s);  // presets are legal; the table has the last word all the same
    c.ts.editor.replace(s, "preset " + name);
    c.ts.lecture_lines = true;
}

// ---- the orbit ------------------------------------------------------------------------------

void LecturePanel::start_orbit(PanelContext& c) {
    if (orbit_ts_) stop_orbit(*orbit_ts_);
    c.command.cancel(c.ts.editor);
    c.ts.editor.end();
    orbit_ts_ = &c.ts;
    orbit_light_ = c.ts.light;
}

void LecturePanel::stop_orbit(TutorState& ts) {
    if (orbit_ts_ != &ts) return;
    orbit_ts_ = nullptr;
    ts.editor.end();  // the run so far is one step
}

void LecturePanel::update(PanelContext& c, float dt) {
    TutorState& ts = c.ts;
    items_.clear();  // a new frame: its widgets note themselves again
    if (orbit_ts_ && orbit_ts_ != &ts) stop_orbit(*orbit_ts_);  // the tutor changed under it
    if (orbit_ts_) {
        Editor& ed = ts.editor;
        if (!ed.in_transaction()) ed.begin("orbit light " + std::to_string(orbit_light_));
        const ParamDesc& p = param(light_param(orbit_light_, "position"));
        // A long frame (a stall, a breakpoint) does not make the light jump.
        const float a = orbit_degrees_per_second * std::min(dt, 0.1f) * 3.14159265f / 180.0f;
        const float x = p.floats_of(ts.scene())[0], z = p.floats_of(ts.scene())[2];
        ed.set(p, 0, x * std::cos(a) + z * std::sin(a));
        ed.set(p, 2, -x * std::sin(a) + z * std::cos(a));
    }
    ts.lecture_lines = ts.lecture_lines || ts.light != 0 || panel_open || uses_lecture_features(ts.scene());
}

// ---- keys -----------------------------------------------------------------------------------

bool LecturePanel::key(Key k, PanelContext& c) {
    const Scene& s = c.ts.scene();
    const int light = static_cast<int>(k) - static_cast<int>(Key::Light0);
    if (light >= 0 && light < kMaxLights) {
        select_light(c, light);
        return true;
    }
    switch (k) {
    case Key::Flat: set_flat(c, s.shade_model != ShadeModel::Flat); return true;
    case Key::Wireframe:
        set_polygon_mode(c, static_cast<PolygonMode>((static_cast<int>(s.polygon_mode) + 1) % 3));
        return true;
    case Key::Shading:
        set_shading(c, static_cast<Shading>((static_cast<int>(s.shading) + 1) % 3));
        return true;
    case Key::Animate:
        if (animating())
            stop_orbit(c.ts);
        else
            start_orbit(c);
        return true;
    case Key::Shader: shader_open = !shader_open; return true;
    case Key::LecturePanel: panel_open = !panel_open; return true;
    default: return false;
    }
}

std::string LecturePanel::fallback_note(PanelContext& c) const {
    if (c.ts.scene().shading == Shading::FixedFunction || c.renderer.phong_program() != 0) return "";
    return "The per-pixel Phong program did not compile: fixed function is drawn instead "
           "(g: the shader and its log).";
}

}  // namespace gt::ui
