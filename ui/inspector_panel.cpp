// inspector_panel.cpp: picking a pixel, reading it back and listing the equation's terms.
#include "inspector_panel.h"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/common.hpp>

#include "core/models/mesh.h"
#include "ui/lecture_panel.h"
#include "ui/theme.h"
#include "ui/tutor_app.h"

namespace gt::ui {

namespace {

// One row of the table: a name and an RGB triple (or a note in place of the numbers).
void row(const char* name, const glm::vec3& v, const char* fmt = "%.3f") {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    for (int k = 0; k < 3; ++k) {
        ImGui::TableNextColumn();
        ImGui::Text(fmt, static_cast<double>(v[k]));
    }
}

// A row with one number (a light's attenuation or spot factor), in the first number column.
void scalar_row(const char* name, float v, const char* fmt) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text(fmt, static_cast<double>(v));
}

void swatch(const char* id, const glm::vec3& c) {
    ImGui::SameLine();
    ImGui::ColorButton(
        id, ImVec4(std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f), 1),
        ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
        ImVec2(ImGui::GetTextLineHeight() * 1.6f, ImGui::GetTextLineHeight()));
}

glm::vec3 clamp01(const glm::vec3& v) {
    return glm::clamp(v, glm::vec3(0), glm::vec3(1));
}

}  // namespace

bool InspectorPanel::key(Key k) {
    if (k != Key::Inspector) return false;
    mode = !mode;
    return true;
}

std::optional<std::array<float, 2>> InspectorPanel::marker(const Rect& screen) const {
    if (!point_) return std::nullopt;
    return std::array<float, 2>{screen.x + (*point_)[0] * screen.w, screen.y + (*point_)[1] * screen.h};
}

void InspectorPanel::inspect_at(PanelContext& c, float x, float y) {
    const Rect& r = c.screen;
    if (r.w <= 0 || r.h <= 0 || !r.contains(x, y)) return;
    point_ = std::array<float, 2>{(x - r.x) / r.w, (y - r.y) / r.h};
    readback_due_ = true;
}

bool InspectorPanel::screen_view_input(PanelContext& c) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    if (ImGui::IsItemActivated()) {
        press_x_ = m.x;
        press_y_ = m.y;
        moved_ = false;
    }
    const bool active = ImGui::IsItemActive();
    // A few pixels of jitter are still a click, for a trackpad or a projector's remote.
    const float slop = 3 * c.content_scale;
    if (active && std::hypot(m.x - press_x_, m.y - press_y_) > slop) moved_ = true;
    if (mode) {
        if (active) inspect_at(c, m.x, m.y);  // follows the mouse while it is held
        return true;
    }
    if (ImGui::IsItemDeactivated() && !moved_) inspect_at(c, press_x_, press_y_);
    return false;
}

void InspectorPanel::after_draw(PanelContext& c, const Viewport& vp) {
    readback_due_ = false;
    if (!point_) return;
    Reading rd;
    rd.pixel_x = std::clamp(static_cast<int>((*point_)[0] * static_cast<float>(vp.width)), 0, vp.width - 1);
    rd.pixel_y = std::clamp(static_cast<int>((*point_)[1] * static_cast<float>(vp.height)), 0, vp.height - 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(vp.x + rd.pixel_x, vp.y + vp.height - 1 - rd.pixel_y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                 rd.screen.data());

    // The scene as this pixel was drawn: the split's half, or fixed function when the Phong
    // program failed (the renderer falls back).
    Scene s = c.ts.scene();
    if (s.shading == Shading::Split)
        s.shading = rd.pixel_x < vp.width / 2 ? Shading::FixedFunction : Shading::Phong;
    if (s.shading == Shading::Phong && c.renderer.phong_program() == 0) s.shading = Shading::FixedFunction;
    rd.shading = s.shading;
    rd.shade_model = s.shade_model;
    rd.polygon_mode = s.polygon_mode;
    for (int i = 0; i < kMaxLights; ++i) rd.lights_enabled |= s.lights[i].enabled ? 1u << i : 0u;
    // The ray cast visits every triangle: only when the scene, the pixel or the view changed
    // (the pixel is read back every frame all the same).
    if (reading_ && s == last_scene_ && rd.pixel_x == reading_->pixel_x && rd.pixel_y == reading_->pixel_y &&
        vp.width == last_width_ && vp.height == last_height_) {
        const auto screen = rd.screen;
        rd = *reading_;
        rd.screen = screen;
        reading_ = rd;
        return;
    }
    last_scene_ = s;
    last_width_ = vp.width;
    last_height_ = vp.height;
    try {
        const Mesh& mesh = c.renderer.mesh(s.model);
        const auto at = inspect_pixel(s, mesh, static_cast<float>(rd.pixel_x) + 0.5f,
                                      static_cast<float>(rd.pixel_y) + 0.5f, vp.width, vp.height);
        if (at) {
            rd.hit = true;
            rd.at = *at;
            rd.sum = at->at_point.emission + at->at_point.global_ambient;
            for (const LightTerms& l : at->at_point.lights) rd.sum += l.sum;
        }
    } catch (const std::exception&) {
        // A model that does not load is the app's to report; there is nothing to inspect.
    }
    reading_ = rd;
}

void InspectorPanel::draw(PanelContext& c) {
    if (!point_) return;
    // The marker: a ring and a cross, dark under light so it reads on any colour.
    if (const auto p = marker(c.screen)) {
        ImDrawList* dl = ImGui::GetBackgroundDrawList();
        const float k = c.content_scale * (c.lecture ? 1.6f : 1.0f);
        const ImVec2 at((*p)[0], (*p)[1]);
        for (int pass = 0; pass < 2; ++pass) {
            const ImU32 col = pass == 0 ? IM_COL32(0, 0, 0, 220) : IM_COL32(255, 255, 255, 255);
            const float w = (pass == 0 ? 3.0f : 1.5f) * k;
            dl->AddCircle(at, 7 * k, col, 24, w);
            dl->AddLine(ImVec2(at.x - 13 * k, at.y), ImVec2(at.x - 4 * k, at.y), col, w);
            dl->AddLine(ImVec2(at.x + 4 * k, at.y), ImVec2(at.x + 13 * k, at.y), col, w);
            dl->AddLine(ImVec2(at.x, at.y - 13 * k), ImVec2(at.x, at.y - 4 * k), col, w);
            dl->AddLine(ImVec2(at.x, at.y + 4 * k), ImVec2(at.x, at.y + 13 * k), col, w);
        }
    }

    // The right half of the world view: away from the model and from the lecture panel (the
    // left half). As tall as its contents, up to the view's height.
    const Rect& w = c.world;
    const float em = ImGui::GetFontSize();
    const float width = std::min(w.w * 0.5f - 6, em * 24);
    const bool replace = !(placed_for_ == w);
    const float label_h = ImGui::GetTextLineHeightWithSpacing() + 4;
    ImGui::SetNextWindowPos(ImVec2(w.x + w.w - width - 4, w.y + label_h),
                            replace ? ImGuiCond_Always : ImGuiCond_Appearing);
    ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, std::max(w.h - label_h - 4, em * 6)));
    placed_for_ = w;
    ImGui::SetNextWindowBgAlpha(1.0f);  // opaque: the code behind must not show through
    bool keep = true;
    if (ImGui::Begin("Inspector (i)", &keep,
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                         ImGuiWindowFlags_AlwaysAutoResize)) {
        if (!reading_) {
            ImGui::TextUnformatted("Reading the pixel back...");
        } else {
            const Reading& r = *reading_;
            const glm::vec3 screen(r.screen[0] / 255.0f, r.screen[1] / 255.0f, r.screen[2] / 255.0f);
            ImGui::Text("Pixel (%d, %d) of the screen view%s", r.pixel_x, r.pixel_y,
                        mode ? "  [inspector mode]" : "");
            if (!r.hit) {
                ImGui::TextWrapped("No surface here: the ray through this pixel misses the model; "
                                   "the pixel is glClearColor.");
                ImGui::Text("on screen: %d %d %d", r.screen[0], r.screen[1], r.screen[2]);
            } else {
                const LightingResult& e = r.at.at_point;
                const char* how = r.shading == Shading::Phong
                                      ? "per pixel (Phong): the program evaluates this sum here"
                                  : r.shade_model == ShadeModel::Flat
                                      ? "GL_FLAT: the provoking vertex's colour fills the triangle"
                                      : "per vertex (Gouraud): the vertices' colours are interpolated";
                ImGui::TextWrapped("%s%s.", how, e.back_face ? "; back face, back material" : "");
                const ImGuiTableFlags tf =
                    ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
                // Three decimals at a desk; two on a projector, where the columns are narrow.
                const char* num = c.lecture ? "%.2f" : "%.3f";
                auto header = [] {
                    ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthStretch, 2.0f);
                    for (const char* h : {"R", "G", "B"})
                        ImGui::TableSetupColumn(h, ImGuiTableColumnFlags_WidthStretch, 1.0f);
                    ImGui::TableHeadersRow();
                };
                // What the student asked first: the sum against the pixel.
                if (ImGui::BeginTable("##summary", 4, tf)) {
                    header();
                    row("sum", clamp01(r.sum), num);
                    row("on screen", screen, num);
                    row("diff (/255)", (screen - clamp01(r.sum)) * 255.0f, "%+.0f");
                    if (r.shading != Shading::Phong) {
                        const glm::vec3 pipe(r.at.expected);
                        row(r.shade_model == ShadeModel::Flat ? "flat vertex" : "Gouraud", pipe, num);
                        row("diff (/255)", (screen - pipe) * 255.0f, "%+.0f");
                    }
                    ImGui::EndTable();
                }
                ImGui::TextDisabled("sum");
                swatch("##sum", clamp01(r.sum));
                ImGui::SameLine();
                ImGui::TextDisabled("  on screen");
                swatch("##screen", screen);
                // Then where the sum comes from.
                if (ImGui::BeginTable("##terms", 4, tf)) {
                    header();
                    row("emission", e.emission, num);
                    row("global amb.", e.global_ambient, num);
                    for (int i = 0; i < kMaxLights; ++i) {
                        if (!(r.lights_enabled & (1u << i))) continue;
                        const LightTerms& l = e.lights[i];
                        ImGui::TableNextRow();
                        ImGui::TableNextColumn();
                        ImGui::Text("GL_LIGHT%d", i);
                        scalar_row("  atten.", l.attenuation, num);
                        scalar_row("  spot", l.spot, num);
                        row("  ambient", l.ambient, num);
                        row("  diffuse", l.diffuse, num);
                        row("  specular", l.specular, num);
                        row("  light sum", l.sum, num);
                    }
                    row("sum", r.sum, num);
                    ImGui::EndTable();
                }
                const glm::vec3 expected(r.at.expected);
                const float worst =
                    std::max({std::abs(screen.r - expected.r), std::abs(screen.g - expected.g),
                              std::abs(screen.b - expected.b)}) *
                    255;
                if (r.polygon_mode != PolygonMode::Fill && worst > 2)
                    ImGui::TextWrapped("A wireframe line covers this pixel (glPolygonMode).");
                else if (r.shading != Shading::Phong && r.shade_model == ShadeModel::Smooth)
                    ImGui::TextWrapped("The sum is the equation at this very point; Gouraud shading puts "
                                       "the interpolated vertex colours on screen, so the two differ where "
                                       "the light changes fast (a highlight at coarse tessellation).");
            }
        }
    }
    const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
    panel_rect_ = {p.x, p.y, sz.x, sz.y};
    ImGui::End();
    if (!keep) close();
}

}  // namespace gt::ui
