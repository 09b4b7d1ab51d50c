// escape_order.cpp: the frontmost open panel, from ImGui's display order.
#include "ui/escape_order.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <climits>

namespace gt::ui {

namespace {

// The window's place in ImGui's display order (back to front), INT_MAX when not drawn yet.
int depth_of(const char* name) {
    const ImGuiContext& g = *GImGui;
    const ImGuiWindow* w = ImGui::FindWindowByName(name);
    if (!w || !w->WasActive) return INT_MAX;
    for (int i = 0; i < g.Windows.Size; ++i)
        if (g.Windows[i] == w) return i;
    return INT_MAX;
}

}  // namespace

bool close_frontmost(const std::vector<EscapeTarget>& targets) {
    const EscapeTarget* front = nullptr;
    int front_depth = INT_MIN;
    for (const EscapeTarget& t : targets) {
        if (!t.open) continue;
        const int d = depth_of(t.window);
        if (d > front_depth) {
            front = &t;
            front_depth = d;
        }
    }
    if (!front) return false;
    front->close();
    return true;
}

}  // namespace gt::ui
