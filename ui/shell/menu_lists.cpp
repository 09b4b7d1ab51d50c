// menu_lists.cpp: see menu_lists.h.
#include "ui/shell/menu_lists.h"

#include <imgui.h>

#include <string>

#include "core/lessons/lesson.h"
#include "core/models/mesh.h"
#include "core/state/params.h"
#include "ui/edit.h"
#include "ui/lecture_labels.h"
#include "ui/lessons/lesson_panel.h"
#include "ui/shell/menu_bar.h"
#include "ui/tutor_app.h"
#include "ui/ui_params.h"

namespace gt::ui {

void material_list(ActionContext& c, MenuWriter& w) {
    for (const MaterialPreset& m : material_presets())
        if (w.item(m.name)) c.host.apply_preset(m.name);
}

void model_list(ActionContext& c, MenuWriter& w) {
    const std::string current = c.ts.scene().model.name;
    for (const std::string& n : builtin_model_names())
        if (w.item(n, current == n)) c.host.open_model(n);
    ImGui::Separator();  // the classic tutors' OBJ models, shipped in the data folder
    for (const std::string& n : classic_model_names())
        if (w.item(n, current == n)) c.host.open_model(n);
    ImGui::Separator();
    if (!is_builtin_model(current) && !is_classic_model(current)) w.item(current, true, false);  // an OBJ file
}

void lesson_list(ActionContext& c, MenuWriter& w) {
    for (const std::string& name : builtin_lesson_names()) {
        const bool shown = c.lesson.lesson() && c.lesson.lesson()->source == name;
        if (w.item(name, shown)) c.lesson.open_named(name);
    }
}

void scene_preset_list(ActionContext& c, MenuWriter& w) {
    if (!w.begin_menu("Scene preset")) return;
    for (const std::string& n : scene_preset_names())
        if (w.item(n)) c.lecture_panel.apply_scene_preset(c.panel, n);
    w.end_menu();
}

void light_motion_list(ActionContext& c, MenuWriter& w) {
    if (!w.begin_menu("Light motion")) return;
    for (LightSpace sp : {LightSpace::World, LightSpace::Object, LightSpace::Eye}) {
        if (w.item(space_label(sp), c.ts.scene().light_space == sp)) c.lecture_panel.set_light_space(c.panel, sp);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", space_code(sp));
    }
    ImGui::Separator();
    if (w.item("Lamp at the eye: (0, 0, 0, 1) before gluLookAt")) c.lecture_panel.lamp_at_eye(c.panel);
    w.end_menu();
}

void terms_list(ActionContext& c, MenuWriter& w) {
    if (!w.begin_menu("Terms")) return;
    for (const TermRow& t : kTerms) {
        const bool on = param_value(c.ts.scene(), param(t.path), 0) != 0;
        if (w.item(t.label, on)) c.lecture_panel.set_term(c.panel, t.path, !on);
    }
    ImGui::Separator();
    for (const TermRow& t : kTerms)
        if (w.item(std::string("Only ") + t.label)) c.lecture_panel.only_term(c.panel, t.path);
    w.end_menu();
}

// The lecture panel's sliders, as the Lecture menu carries them: one drag is one undo step,
// and a drag during the orbit closes the orbit's step first (as the panel does).
void scale_list(ActionContext& c, MenuWriter& w) {
    if (!w.begin_menu("Scale and tessellation")) return;
    Editor& ed = c.ts.editor;
    const Scene& s = ed.scene();
    const auto begin_drag = [&](const char* label) {
        if (c.lecture_panel.animating() && ed.in_transaction()) ed.end();
        ed.begin(label);
    };
    const float width = ImGui::GetFontSize() * 11;
    if (is_builtin_model(s.model.name)) {
        const ParamDesc& tess = param("model.tessellation");
        int n = s.model.tessellation;
        ImGui::SetNextItemWidth(width);
        const bool changed = ImGui::SliderInt("tessellation", &n, static_cast<int>(tess.min), static_cast<int>(tess.max));
        if (ImGui::IsItemActivated()) begin_drag("drag model.tessellation");
        if (changed) c.lecture_panel.set_tessellation(c.panel, n);
        if (ImGui::IsItemDeactivated()) ed.end();
        w.note_widget("tessellation");
        ImGui::TextDisabled("%s: %s", s.model.name.c_str(), tessellation_meaning(s.model.name));
    } else {
        ImGui::TextDisabled("tessellation: only for the built-in models");
    }
    const ParamDesc& sc = param("model_scale");
    float u = s.model_scale[0];
    ImGui::SetNextItemWidth(width);
    const bool uniform = ImGui::SliderFloat("glScalef", &u, sc.min, sc.max, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemActivated()) begin_drag("drag model_scale");
    if (uniform) c.lecture_panel.set_uniform_scale(c.panel, u);
    if (ImGui::IsItemDeactivated()) ed.end();
    w.note_widget("glScalef");
    float xyz[3] = {s.model_scale[0], s.model_scale[1], s.model_scale[2]};
    ImGui::SetNextItemWidth(width);
    const bool each = ImGui::DragFloat3("x y z", xyz, sc.step, sc.min, sc.max, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemActivated()) begin_drag("drag model_scale");
    if (each)
        for (int k = 0; k < 3; ++k) ed.set(sc, k, xyz[k]);
    if (ImGui::IsItemDeactivated()) ed.end();
    w.note_widget("x y z");
    ImGui::SameLine();
    if (ImGui::SmallButton("1##scale")) {
        if (c.lecture_panel.animating() && ed.in_transaction()) ed.end();
        c.lecture_panel.set_uniform_scale(c.panel, 1);
    }
    w.note_widget("1");
    w.end_menu();
}

void polygon_choices(ActionContext& c, MenuWriter& w) {
    for (PolygonMode m : {PolygonMode::Fill, PolygonMode::Line, PolygonMode::FillAndLine})
        if (w.item(polygon_label(m), c.ts.scene().polygon_mode == m)) c.lecture_panel.set_polygon_mode(c.panel, m);
}

void shading_choices(ActionContext& c, MenuWriter& w) {
    for (Shading sh : {Shading::FixedFunction, Shading::Phong, Shading::Split})
        if (w.item(shading_label(sh), c.ts.scene().shading == sh)) c.lecture_panel.set_shading(c.panel, sh);
}

void light_switch(ActionContext& c, MenuWriter& w, int light) {
    ImGui::PushID(light);
    bool on = c.ts.scene().lights[light].enabled;
    if (ImGui::Checkbox("##on", &on)) c.lecture_panel.set_light_enabled(c.panel, light, on);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("glEnable(GL_LIGHT%d)", light);
    w.note_widget("glEnable(GL_LIGHT" + std::to_string(light) + ")");
    ImGui::PopID();
}

}  // namespace gt::ui
