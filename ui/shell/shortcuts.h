// shortcuts.h: the keyboard: a key the platform reports (app/glfw_keys.h maps its key codes to
// the table's chords, ui/shell/actions.h) runs its row of the table of actions, as the active
// tutor means it; and the F1 window lists every key of the table. Acts only through the
// ActionContext it is given.
#pragma once

#include <vector>

#include "ui/shell/actions.h"

namespace gt::ui {

class Shortcuts {
  public:
    // A key press: the row `k` runs in the active tutor (action_in), when it is enabled.
    // Ignored while a field takes text, and while a dialog asks for something (but Esc, which
    // closes it).
    void key(ActionContext& c, Key k);
    // The F1 window, when open: the mouse's gestures, then every line of shortcut_lines().
    void window();
    bool open = false;
    // The table's lines the F1 window drew last frame (tests compare them with the table).
    const std::vector<ShortcutLine>& drawn() const { return drawn_; }

  private:
    std::vector<ShortcutLine> drawn_;
};

}  // namespace gt::ui
