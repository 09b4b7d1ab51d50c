// progress_overlay.cpp: see progress_overlay.h.
#include "ui/shell/progress_overlay.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cstdio>

namespace gt::ui {

bool ProgressOverlay::draw(const LoadShown& load, const Rect& over, bool lecture) {
    const float em = ImGui::GetFontSize();
    const ImGuiStyle& style = ImGui::GetStyle();
    const float w = std::min(over.w - 2 * em, em * (lecture ? 22.0f : 26.0f));
    // Its height is known before it is drawn (two lines of text, the bar, the button), so it
    // never needs ImGui's unseen measuring frame: it shows in the frame that asked for it.
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const float h = 2 * style.WindowPadding.y + line + ImGui::GetFrameHeightWithSpacing() * 2;
    const ImVec2 pos(over.x + (over.w - w) / 2, over.y + (over.h - h) / 2);
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(ImVec2(w, h));
    ImGui::SetNextWindowBgAlpha(0.94f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav;
    bool cancel = false;
    if (ImGui::Begin("###loading", nullptr, flags)) {
        ImGui::BringWindowToDisplayFront(ImGui::GetCurrentWindow());
        ImGui::Text("Loading %s ... %.0f s", load.what.c_str(), load.seconds);
        char pct[16];
        std::snprintf(pct, sizeof pct, "%.0f%%", 100 * std::clamp(load.fraction, 0.0, 1.0));
        ImGui::ProgressBar(static_cast<float>(load.fraction), ImVec2(-1, 0), pct);
        cancel = ImGui::Button("Cancel (Esc)");
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        cancel_ = {a.x, a.y, b.x - a.x, b.y - a.y};
        rect_ = {pos.x, pos.y, w, h};
    }
    ImGui::End();
    return cancel;
}

}  // namespace gt::ui
