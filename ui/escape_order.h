// escape_order.h: what Esc closes first: the open panel or dialog drawn on top.
//
// Touches nothing but ImGui's list of windows, read only. Each panel that Esc may close (the
// inspector, the shortcuts, the lecture panel, the shader window) is named by its ImGui
// window; Esc closes the one in front (ImGui's display order, which a click on a window
// changes), one per press. Only with none open does Esc quit.
#pragma once

#include <functional>
#include <vector>

namespace gt::ui {

struct EscapeTarget {
    const char* window;  // the ImGui window's name as Begin() was given it (or its "###id")
    bool open = false;
    std::function<void()> close;
};

// Closes the frontmost open target (one not drawn yet counts as in front: it has just been
// opened); among equals, the first listed. Returns false when none is open. Needs a current
// ImGui context.
bool close_frontmost(const std::vector<EscapeTarget>& targets);

}  // namespace gt::ui
