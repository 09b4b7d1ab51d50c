// keyboard_walk.cpp: see keyboard_walk.h.
#include "ui/shell/keyboard_walk.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <iterator>

#include "ui/command_window.h"

namespace gt::ui {

namespace {

// The panels Tab walks into after the code, in order, by their ImGui windows' names.
constexpr const char* kPanels[] = {"###lesson_panel", "Lecture (F6)", "Inspector (i)"};
constexpr int kCount = static_cast<int>(std::size(kPanels));

ImGuiWindow* open_panel(int i) {
    ImGuiWindow* w = ImGui::FindWindowByName(kPanels[i]);
    return w && w->WasActive ? w : nullptr;  // drawn last frame
}

// The panel the keyboard walks now, or -1 (the code, or nothing).
int current_panel() {
    const ImGuiContext* g = ImGui::GetCurrentContext();
    if (!g || !g->NavWindow || g->NavDisableHighlight) return -1;
    for (int i = 0; i < kCount; ++i)
        if (const ImGuiWindow* w = open_panel(i); w && g->NavWindow->RootWindow == w) return i;
    return -1;
}

}  // namespace

void KeyboardWalk::walk(CommandWindow& command, bool back) {
    const int from = current_panel();
    if (from < 0 && !command.focus_at_end(back)) {
        command.focus_next(back);  // within the code
        return;
    }
    // Past the code's end (or from a panel): the next open panel that way, else the code again.
    const int dir = back ? -1 : 1;
    for (int i = from < 0 ? (back ? kCount - 1 : 0) : from + dir; i >= 0 && i < kCount; i += dir)
        if (ImGuiWindow* w = open_panel(i)) {
            command.clear_focus();
            ImGui::FocusWindow(w);  // now: the keys that follow before the next frame are its
            pending_ = w;
            return;
        }
    command.clear_focus();
    command.focus_next(back);  // from none: the code's first (Shift+Tab: its last)
}

void KeyboardWalk::apply() {
    if (!pending_) return;
    ImGuiContext& g = *GImGui;
    if (g.NavWindow == pending_) {
        ImGui::NavInitWindow(pending_, true);  // its first control
        g.NavDisableHighlight = false;
        g.NavDisableMouseHover = true;
        g.NavInputSource = ImGuiInputSource_Keyboard;
    }
    pending_ = nullptr;
}

std::string KeyboardWalk::panel() const {
    const int i = current_panel();
    return i < 0 ? "" : kPanels[i];
}

}  // namespace gt::ui
