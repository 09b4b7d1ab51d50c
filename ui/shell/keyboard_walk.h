// keyboard_walk.h: where Tab goes: through the code's numbers, switches and colour swatches
// (the CommandWindow's own focus ring), then into each open panel (the lesson, the lecture
// panel, the inspector), whose buttons ImGui's keyboard navigation walks there (the arrows,
// Space), then back to the code; Shift+Tab the other way round. Touches only the
// CommandWindow's focus and ImGui's.
#pragma once

#include <string>

struct ImGuiWindow;

namespace gt::ui {

class CommandWindow;

class KeyboardWalk {
  public:
    // Tab (back: Shift+Tab), from wherever the keyboard is.
    void walk(CommandWindow& command, bool back);
    // In a frame, before the panels are drawn: a panel Tab went into takes ImGui's keyboard
    // navigation on its first control (ImGui starts that only within a frame).
    void apply();
    // The open panel whose buttons the keyboard walks (its ImGui window's name), or "".
    std::string panel() const;

  private:
    ImGuiWindow* pending_ = nullptr;
};

}  // namespace gt::ui
