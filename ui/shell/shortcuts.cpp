// shortcuts.cpp: see shortcuts.h.
#include "ui/shell/shortcuts.h"

#include <imgui.h>

#include <algorithm>

#include "ui/command_window.h"

namespace gt::ui {

void Shortcuts::key(ActionContext& c, Key k) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantTextInput || c.command.typing()) return;  // the key is text for a field
    // While a dialog asks for something, only Esc (which closes it) is not for the dialog.
    if (c.dialog_asking && k != Key::Escape) return;
    const Action* a = action_in(k, c.tutor);
    if (!a || !enabled(*a, c)) return;
    c.host.more_frames();
    a->run(c);
}

// Every key in one table, over the middle of the window: the help line has room for a few.
void Shortcuts::window() {
    drawn_.clear();
    if (!open) return;
    // What the mouse does: not actions of the table, but the gestures on what is under it.
    static constexpr const char* kGestures[][2] = {
        {"drag a number", "change it (Shift: fine steps)"},
        {"double-click / Ctrl-click", "type a value (Enter: set, Esc: cancel)"},
        {"right-click a colour", "colour picker"},
        {"drag in the screen view", "rotate the model; a click inspects the pixel"},
        {"drag / wheel in the world view", "orbit / zoom"},
    };
    std::vector<std::pair<std::string, std::string>> rows;
    for (const auto& g : kGestures) rows.emplace_back(g[0], g[1]);
    for (const ShortcutLine& l : shortcut_lines()) {
        rows.emplace_back(l.keys, l.what);
        drawn_.push_back(l);
    }
    // Centred on the window, in two halves side by side: one column of them is taller than the
    // window, and the panels behind stay in reach (a click brings one to the front).
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x - 16, display.y - 16));
    if (ImGui::Begin("Keyboard shortcuts", &open,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
        const float em = ImGui::GetFontSize();
        // Narrow columns that wrap: the panels behind stay in reach of a click.
        const float key_wrap = em * 9, what_wrap = std::min(em * 14, std::max(em * 6, display.x / 2 - em * 11));
        if (ImGui::BeginTable("##shortcuts", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
            const size_t half = (rows.size() + 1) / 2;
            for (size_t r = 0; r < half; ++r) {
                ImGui::TableNextRow();
                for (size_t side = 0; side < 2; ++side) {
                    const size_t i = r + side * half;
                    if (i >= rows.size()) break;
                    for (int col = 0; col < 2; ++col) {
                        ImGui::TableSetColumnIndex(static_cast<int>(2 * side) + col);
                        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + (col ? what_wrap : key_wrap));
                        ImGui::TextUnformatted(col ? rows[i].second.c_str() : rows[i].first.c_str());
                        ImGui::PopTextWrapPos();
                    }
                }
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace gt::ui
