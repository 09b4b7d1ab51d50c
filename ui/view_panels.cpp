// view_panels.cpp: see view_panels.h.
#include "view_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "core/state/params.h"
#include "ui/tutor_app.h"
#include "ui/ui_params.h"

namespace gt::ui {

namespace {

// Wraps a rotation angle into the parameter's (-360, 360) so that the model can spin forever.
float wrap_degrees(float a) { return std::fmod(a, 360.0f); }

}  // namespace

void view_panel(TutorApp& app, const char* id, const Rect& r, bool screen) {
    TutorState& ts = app.active();
    InspectorPanel& inspector = app.inspector();
    const float content_scale = app.content_scale();
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    // Transparent: the render core draws the view under it; the window only takes the mouse.
    ImGui::Begin(id, nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse |
                     ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::InvisibleButton("##area", ImVec2(std::max(r.w, 1.0f), std::max(r.h, 1.0f)));
    const bool active = ImGui::IsItemActive();
    // Only motion after the press turns anything: on the press's own frame the delta is the
    // pointer's jump to the view (a tap on a touch screen, a pen, a presenter's remote).
    const ImVec2 d = ImGui::IsItemActivated() ? ImVec2(0, 0) : io.MouseDelta;
    PanelContext pc = app.panel_context();
    if (screen && inspector.screen_view_input(pc)) {
        // Inspector mode (i): the press picks pixels instead of turning the model.
    } else if (screen) {
        // Dragging the picture turns the model (glRotatef), one edit step per drag; a click
        // without a drag inspects the pixel (ui/inspector_panel.h).
        if (ImGui::IsItemActivated()) ts.editor.begin("rotate model");
        if (active && (d.x != 0 || d.y != 0)) {
            const ParamDesc& rot = param("rotation");
            const float k = 0.5f / content_scale;
            ts.editor.set(rot, 1, wrap_degrees(ts.scene().rotation[1] + d.x * k));
            ts.editor.set(rot, 0, wrap_degrees(ts.scene().rotation[0] + d.y * k));
        }
        if (ImGui::IsItemDeactivated()) ts.editor.end();
    } else {
        // Orbiting the world view is a way of looking, not an edit of the scene.
        if (active && (d.x != 0 || d.y != 0)) {
            ts.world_camera.yaw -= d.x * 0.4f / content_scale;
            ts.world_camera.pitch = std::clamp(ts.world_camera.pitch + d.y * 0.4f / content_scale, -89.0f, 89.0f);
        }
        if (ImGui::IsItemHovered() && io.MouseWheel != 0)
            ts.world_camera.distance =
                std::clamp(ts.world_camera.distance * std::pow(0.9f, io.MouseWheel), 2.0f, 60.0f);
    }
    if (ImGui::IsItemHovered() || active)
        ImGui::SetMouseCursor(active ? ImGuiMouseCursor_ResizeAll : ImGuiMouseCursor_Hand);
    // The view's name in its corner, with a shadow so it reads on any clear colour.
    const char* label = !screen            ? "World-space view (drag: orbit, wheel: zoom)"
                        : inspector.mode ? "Screen-space view (inspector: click or drag to read a pixel; i: off)"
                        : app.screen_by_gl33() ? "Screen-space view (drawn by these shaders)"
                                           : "Screen-space view (drag: rotate the model, click: inspect)";
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 at(r.x + 8, r.y + 6);
    dl->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 200), label);
    dl->AddText(at, IM_COL32(255, 255, 255, 230), label);
    ImGui::End();
    ImGui::PopStyleVar(2);
}

}  // namespace gt::ui
