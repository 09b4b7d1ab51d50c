// lecture_panel_widgets.cpp: the lecture's front ends over the actions of lecture_panel.cpp: the
// light strip in the menu bar, the panel (F6), the labels over the views and the shader window
// (g). Its menus are drawn from the one table of actions (ui/shell/menu_lists.cpp).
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
#include "ui/lecture_labels.h"
#include "ui/pages.h"
#include "ui/theme.h"
#include "ui/tutor_app.h"
#include "ui/ui_params.h"

namespace gt::ui {

namespace {

ImVec4 light_colour(const Light& l) {
    const glm::vec3 c = light_marker_colour(l);  // as the world view marks it
    return ImVec4(c.r, c.g, c.b, 1);
}

// A section title in the panel (ImGui 1.86 has no SeparatorText).
void heading(const char* title) {
    ImGui::Spacing();
    ImGui::Separator();
    ImGui::TextDisabled("%s", title);
}

}  // namespace

// ---- the light strip in the menu bar --------------------------------------------------------

void LecturePanel::light_strip(PanelContext& c) {
    const Scene& s = c.ts.scene();
    const ImGuiStyle& st = ImGui::GetStyle();
    const float cell = ImGui::CalcTextSize("0").x + 2 * st.FramePadding.x;
    const float gap = st.ItemSpacing.x;
    const float need = ImGui::CalcTextSize("Light").x + gap + kMaxLights * (cell + gap) + gap;
    const float avail = ImGui::GetContentRegionAvail().x;
    if (avail < need + 4 * gap) return;  // no room: the Lights menu, keys and the panel still select
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + avail - need);
    ImGui::TextDisabled("Light");
    for (int i = 0; i < kMaxLights; ++i) {
        char label[16];
        std::snprintf(label, sizeof label, "%d##lt", i);
        const bool on = s.lights[i].enabled;
        ImGui::PushStyleColor(ImGuiCol_Text,
                              on ? st.Colors[ImGuiCol_Text] : st.Colors[ImGuiCol_TextDisabled]);
        if (ImGui::Selectable(label, c.ts.light == i, 0, ImVec2(cell, 0))) select_light(c, i);
        ImGui::PopStyleColor();
        note_item("tab " + std::to_string(i));
        if (on) {
            // Underlined in the light's colour: which lights are on, at a glance.
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            ImGui::GetWindowDrawList()->AddLine(ImVec2(a.x, b.y - 1), ImVec2(b.x, b.y - 1),
                                                ImGui::GetColorU32(light_colour(s.lights[i])), 2);
        }
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("GL_LIGHT%d%s: the pages show and edit it (key %d)", i, on ? "" : " (off)", i);
    }
}

void LecturePanel::note_menu(const char* name) { note_item(std::string("menu ") + name); }

// ---- the panel ------------------------------------------------------------------------------

void LecturePanel::light_grid(PanelContext& c) {
    const Scene& s = c.ts.scene();
    const float cell = ImGui::GetFrameHeight();
    for (int i = 0; i < kMaxLights; ++i) {
        if (i) ImGui::SameLine();
        ImGui::PushID(i);
        ImGui::BeginGroup();
        char label[16];
        std::snprintf(label, sizeof label, "%d", i);
        const bool selected = c.ts.light == i;
        ImGui::PushStyleColor(ImGuiCol_Button,
                              ImGui::GetStyleColorVec4(selected ? ImGuiCol_ButtonActive : ImGuiCol_FrameBg));
        if (ImGui::Button(label, ImVec2(cell, cell))) select_light(c, i);
        ImGui::PopStyleColor();
        note_item("light " + std::to_string(i));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show and edit GL_LIGHT%d (key %d)", i, i);
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        if (s.lights[i].enabled)
            ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(a.x + 2, b.y - 4), ImVec2(b.x - 2, b.y - 1),
                                                      ImGui::GetColorU32(light_colour(s.lights[i])));
        bool on = s.lights[i].enabled;
        if (ImGui::Checkbox("##on", &on)) set_light_enabled(c, i, on);
        note_item("enable " + std::to_string(i));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("glEnable(GL_LIGHT%d)", i);
        ImGui::EndGroup();
        ImGui::PopID();
    }
}

void LecturePanel::sliders(PanelContext& c) {
    tessellation_slider(c);
    scale_sliders(c);
}

void LecturePanel::tessellation_slider(PanelContext& c) {
    Editor& ed = c.ts.editor;
    const Scene& s = ed.scene();
    const float width = std::min(ImGui::GetFontSize() * 11, ImGui::GetContentRegionAvail().x * 0.55f);
    // Tessellation, for built-in models (an OBJ file is drawn as it was loaded).
    const ParamDesc& tess = param("model.tessellation");
    const char* meaning = tessellation_meaning(s.model.name);
    if (is_builtin_model(s.model.name)) {
        int n = s.model.tessellation;
        ImGui::SetNextItemWidth(width);
        const bool changed =
            ImGui::SliderInt("tessellation", &n, static_cast<int>(tess.min), static_cast<int>(tess.max));
        if (ImGui::IsItemActivated()) {
            end_orbit_step(c.ts);
            ed.begin("drag model.tessellation");  // one drag, one step
        }
        if (changed) set_tessellation(c, n);
        if (ImGui::IsItemDeactivated()) ed.end();
        ImGui::TextDisabled("%s: %s", s.model.name.c_str(), meaning);
    } else {
        ImGui::TextDisabled("tessellation: only for the built-in models");
    }
}

void LecturePanel::scale_sliders(PanelContext& c) {
    Editor& ed = c.ts.editor;
    const Scene& s = ed.scene();
    const float width = std::min(ImGui::GetFontSize() * 11, ImGui::GetContentRegionAvail().x * 0.55f);
    // glScalef on the model: uniform, or per axis.
    const ParamDesc& sc = param("model_scale");
    float u = s.model_scale[0];
    ImGui::SetNextItemWidth(width);
    const bool uniform_changed =
        ImGui::SliderFloat("glScalef", &u, sc.min, sc.max, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemActivated()) {
        end_orbit_step(c.ts);
        ed.begin("drag model_scale");
    }
    if (uniform_changed) set_uniform_scale(c, u);
    if (ImGui::IsItemDeactivated()) ed.end();
    float xyz[3] = {s.model_scale[0], s.model_scale[1], s.model_scale[2]};
    ImGui::SetNextItemWidth(width);
    const bool xyz_changed =
        ImGui::DragFloat3("x y z", xyz, sc.step, sc.min, sc.max, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    if (ImGui::IsItemActivated()) {
        end_orbit_step(c.ts);
        ed.begin("drag model_scale");
    }
    if (xyz_changed)
        for (int k = 0; k < 3; ++k) ed.set(sc, k, xyz[k]);
    if (ImGui::IsItemDeactivated()) ed.end();
    ImGui::SameLine();
    if (ImGui::SmallButton("1##scale")) {
        end_orbit_step(c.ts);
        set_uniform_scale(c, 1);
    }
}

void LecturePanel::panel_contents(PanelContext& c) {
    TutorState& ts = c.ts;
    const Scene& s = ts.scene();

    if (ImGui::BeginCombo("##preset", "Scene preset...")) {
        for (const std::string& n : scene_preset_names())
            if (ImGui::Selectable(n.c_str())) apply_scene_preset(c, n);
        ImGui::EndCombo();
    }

    // Tabs keep the panel short enough for the world view's corner, on a projector too.
    auto tab = [&](const char* label, int index) {
        const ImGuiTabItemFlags f = requested_tab_ == index ? ImGuiTabItemFlags_SetSelected : 0;
        const bool open = ImGui::BeginTabItem(label, nullptr, f);
        if (open) tab_ = index;
        return open;
    };
    if (!ImGui::BeginTabBar("##lecture_tabs")) return;
    if (tab("Lights", 0)) {
        light_grid(c);
        const Light& l = s.lights[ts.light];
        if (!l.enabled)
            ImGui::TextDisabled("GL_LIGHT%d is off: tick its box", ts.light);
        else if (ts.light != 0 &&
                 l.diffuse[0] + l.diffuse[1] + l.diffuse[2] + l.specular[0] + l.specular[1] + l.specular[2] ==
                     0)
            ImGui::TextDisabled("GL_LIGHT%d is black (GL's default): drag its colours", ts.light);
        bool orbit = animating();
        if (ImGui::Checkbox("Orbit the light (a)", &orbit)) key(Key::Animate, c);
        note_item("orbit");
        ImGui::SetNextItemWidth(std::min(ImGui::GetFontSize() * 8, ImGui::GetContentRegionAvail().x * 0.5f));
        ImGui::SliderFloat("deg/s", &orbit_degrees_per_second, -180, 180, "%.0f");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("How fast the light orbits the y axis, degrees a second");
        if (animating() && std::hypot(l.position[0], l.position[2]) < 1e-3f)
            ImGui::TextDisabled("on the y axis: the orbit does not move it");

        heading("Light motion");
        if (c.ts.scene().tutor == Tutor::LightMaterial)
            ImGui::TextDisabled("code: All code (c), lightposition");
        for (LightSpace sp : {LightSpace::World, LightSpace::Object, LightSpace::Eye}) {
            if (ImGui::RadioButton(space_label(sp), s.light_space == sp)) set_light_space(c, sp);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", space_code(sp));
        }
        if (ImGui::SmallButton("Lamp at the eye: (0, 0, 0, 1)")) lamp_at_eye(c);

        ImGui::EndTabItem();
    }
    if (tab("Shading", 1)) {
        if (ImGui::RadioButton("GL_SMOOTH", s.shade_model == ShadeModel::Smooth)) set_flat(c, false);
        ImGui::SameLine();
        if (ImGui::RadioButton("GL_FLAT (f)", s.shade_model == ShadeModel::Flat)) set_flat(c, true);
        note_item("flat");
        for (Shading sh : {Shading::FixedFunction, Shading::Phong, Shading::Split}) {
            if (ImGui::RadioButton(shading_label(sh), s.shading == sh)) set_shading(c, sh);
            note_item("shading " + std::to_string(static_cast<int>(sh)));
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("GLSL (g)")) shader_open = !shader_open;

        heading("Polygons (w)");
        for (PolygonMode m : {PolygonMode::Fill, PolygonMode::Line, PolygonMode::FillAndLine}) {
            if (m != PolygonMode::Fill) ImGui::SameLine();
            const char* short_label = m == PolygonMode::Fill   ? "fill"
                                      : m == PolygonMode::Line ? "wire"
                                                               : "fill + wire";
            if (ImGui::RadioButton(short_label, s.polygon_mode == m)) set_polygon_mode(c, m);
            note_item("polygons " + std::to_string(static_cast<int>(m)));
        }

        heading("Tessellation");
        tessellation_slider(c);
        ImGui::EndTabItem();
    }
    if (tab("Terms", 2)) {
        ImGui::TextDisabled("Terms (right-click: that one alone)");
        for (size_t i = 0; i < std::size(kTerms); ++i) {
            if (i % 2) ImGui::SameLine(ImGui::GetFontSize() * 8);
            bool on = param_value(s, param(kTerms[i].path), 0) != 0;
            if (ImGui::Checkbox(kTerms[i].label, &on)) set_term(c, kTerms[i].path, on);
            note_item(kTerms[i].path);
            if (ImGui::IsItemClicked(ImGuiMouseButton_Right)) only_term(c, kTerms[i].path);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("Right-click: this term alone");
        }

        heading("Normals and size");
        bool norm = s.normalize;
        if (ImGui::Checkbox("glEnable(GL_NORMALIZE)", &norm)) set_normalize(c, norm);
        note_item("normalize");
        scale_sliders(c);
        ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
    requested_tab_ = -1;
}

// Each enabled light's number beside its marker in the world view (the render core draws the
// marker, in the light's diffuse colour), the selected one highlighted: which is GL_LIGHTn.
void LecturePanel::world_labels(PanelContext& c) {
    const Scene& s = c.ts.scene();
    const Rect& w = c.world;
    if (w.w < 1 || w.h < 1) return;
    const glm::mat4 pv = c.ts.world_camera.projection(w.w / w.h) * c.ts.world_camera.view();
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    dl->PushClipRect(ImVec2(w.x, w.y), ImVec2(w.x + w.w, w.y + w.h), true);
    for (int i = 0; i < kMaxLights; ++i) {
        const Light& l = s.lights[i];
        if (!l.enabled) continue;
        const glm::vec3 at = light_marker_position(s, i);  // where draw_world_view puts the marker
        const glm::vec4 clip = pv * glm::vec4(at, 1);
        if (clip.w <= 0) continue;
        const ImVec2 px(w.x + (clip.x / clip.w * 0.5f + 0.5f) * w.w,
                        w.y + (0.5f - clip.y / clip.w * 0.5f) * w.h);
        char label[16];
        std::snprintf(label, sizeof label, "%d", i);
        const ImVec2 t(px.x + 8 * c.content_scale, px.y - ImGui::GetFontSize() - 2);
        const bool selected = i == c.ts.light;
        const ImVec2 size = ImGui::CalcTextSize(label);
        dl->AddRectFilled(ImVec2(t.x - 3, t.y - 1), ImVec2(t.x + size.x + 3, t.y + size.y + 1),
                          selected ? IM_COL32(255, 210, 60, 230) : IM_COL32(0, 0, 0, 170), 3);
        dl->AddText(t, selected ? IM_COL32(0, 0, 0, 255) : IM_COL32(255, 255, 255, 255), label);
    }
    dl->PopClipRect();
}

// The split's seam and which half is which, at the bottom of the screen view.
void LecturePanel::split_labels(PanelContext& c) {
    const Rect& r = c.screen;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const float x = r.x + std::floor(r.w / 2);
    dl->AddLine(ImVec2(x, r.y), ImVec2(x, r.y + r.h), IM_COL32(255, 255, 255, 90), c.content_scale);
    const float pad = 6 * c.content_scale, y = r.y + r.h - ImGui::GetFontSize() - pad;
    const char* left = "Gouraud: per vertex";
    const char* right = "Phong: per pixel";
    for (const auto& [at, text] : {std::pair{ImVec2(x - ImGui::CalcTextSize(left).x - pad, y), left},
                                   std::pair{ImVec2(x + pad, y), right}}) {
        dl->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 200), text);
        dl->AddText(at, IM_COL32(255, 255, 255, 230), text);
    }
}

void LecturePanel::draw(PanelContext& c) {
    const float em = ImGui::GetFontSize();
    // Numbered markers only once the lecture's lights are in use: the classic tutors have one.
    if (c.ts.lecture_lines) world_labels(c);
    if (c.ts.scene().shading == Shading::Split) split_labels(c);
    if (panel_open) {
        // The left half of the world view, where it hides the least (the inspector takes the
        // right half); moved by hand it stays, until the layout changes. As tall as its tab.
        const Rect& w = c.world;
        const bool replace = !(placed_for_ == w);
        const float label_h = ImGui::GetTextLineHeightWithSpacing() + 4;
        const float width = std::min(w.w * 0.5f - 6, em * 24);
        ImGui::SetNextWindowPos(ImVec2(w.x + 4, w.y + label_h),
                                replace ? ImGuiCond_Always : ImGuiCond_Appearing);
        ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0),
                                            ImVec2(width, std::max(w.h - label_h - 4, em * 6)));
        placed_for_ = w;
        ImGui::SetNextWindowBgAlpha(1.0f);  // opaque: legible on a projector
        if (ImGui::Begin("Lecture (F6)", &panel_open,
                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                             ImGuiWindowFlags_AlwaysAutoResize))
            panel_contents(c);
        const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
        panel_rect_ = {p.x, p.y, sz.x, sz.y};
        ImGui::End();
    }
    if (shader_open) shader_window(c);
}

// ---- the shader window ----------------------------------------------------------------------

void LecturePanel::shader_window(PanelContext& c) {
    // Over the command window's far half (its lower half beside the views, its right half
    // below them), not over the picture the shader draws; the help line stays visible.
    const Rect& cw = c.code;
    const bool replace = !(shader_placed_for_ == cw);
    const float help_h = 3 * ImGui::GetTextLineHeightWithSpacing();
    Rect r = cw;
    const bool beside_views = cw.x > c.screen.x;
    if (beside_views) {
        r.y = cw.y + std::round(cw.h * 0.5f);
        r.h = cw.y + cw.h - help_h - r.y;
    } else {
        r.x = cw.x + std::round(cw.w * 0.5f);
        r.w = cw.x + cw.w - r.x;
        r.h = cw.h - help_h;
    }
    ImGui::SetNextWindowPos(ImVec2(r.x + 4, r.y + 4), replace ? ImGuiCond_Always : ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(ImVec2(std::max(r.w - 8, 200.0f), std::max(r.h - 8, 120.0f)),
                             replace ? ImGuiCond_Always : ImGuiCond_Appearing);
    shader_placed_for_ = cw;
    ImGui::SetNextWindowBgAlpha(1.0f);  // opaque: the code behind must not show through
#ifdef __EMSCRIPTEN__
    // The page draws everything with the emulator: its program is the per-pixel one too.
    const char* shader_title = "Shader: GLSL ES 3.00 (g)###shader";
#else
    const char* shader_title = "Shader: GLSL 1.20 (g)###shader";
#endif
    if (ImGui::Begin(shader_title, &shader_open,
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing)) {
        ViewRenderer& r = c.renderer;
        const Shading sh = c.ts.scene().shading;
        const unsigned program = r.phong_program();
        const CodePalette pal = code_palette(c.lecture);
        // A failure opens on the compiler's log, once; the student may go back to the source.
        if (program == 0 && !log_shown_for_failure_) shader_tab_ = 2;
        log_shown_for_failure_ = program == 0;
        if (program == 0) {
            ImGui::PushStyleColor(ImGuiCol_Text, pal.error);
            ImGui::TextWrapped("The program did not compile or link: fixed function draws instead.");
            ImGui::PopStyleColor();
        } else if (sh == Shading::FixedFunction) {
            ImGui::TextWrapped("Not in use: fixed function draws (p: Phong, then split).");
        } else {
#ifdef __EMSCRIPTEN__
            ImGui::TextWrapped("In use%s: the fixed-function emulator's program with per_pixel set, reading the "
                               "uniforms the Shader version page names (light_pos[], material_Kd[], ...).",
                               sh == Shading::Split ? " on the right half" : "");
#else
            ImGui::TextWrapped("In use%s: glUseProgram(phong_program), reading gl_LightSource[], "
                               "gl_FrontMaterial and gl_LightModel.",
                               sh == Shading::Split ? " on the right half" : "");
#endif
        }
        const char* tabs[3] = {"Vertex shader", "Fragment shader", "Compile log"};
        for (int i = 0; i < 3; ++i) {
            if (i) ImGui::SameLine();
            if (ImGui::RadioButton(tabs[i], shader_tab_ == i)) shader_tab_ = i;
        }
        ImGui::Separator();
        ImGui::BeginChild("##source", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
        ImGui::PushFont(c.lecture ? c.fonts.code_lecture : c.fonts.code);
        if (shader_tab_ == 2) {
            const std::string& log = r.phong_log();
            shader_text_ = log.empty() ? "(no messages: compiled and linked cleanly)" : log;
        } else {
            shader_text_ = shader_tab_ == 0 ? r.phong_vertex_source() : r.phong_fragment_source();
        }
        ImGui::TextUnformatted(shader_text_.c_str());
        ImGui::PopFont();
        ImGui::EndChild();
    }
    const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
    shader_rect_ = {p.x, p.y, sz.x, sz.y};
    ImGui::End();
}

}  // namespace gt::ui
