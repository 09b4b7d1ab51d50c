// glfw_keys.h: the tutor's keyboard, from GLFW's key events: GLFW's key codes as the table of
// actions names keys (ui/shell/actions.h: a Chord), for the desktop window and the web page
// (whose GLFW is emscripten's), so that the two cannot drift apart; what a chord does is the
// table's alone.
#pragma once

#include <optional>

#include "ui/tutor_app.h"

namespace gt {

// The chord of a GLFW key (key and mods as the key callback gets them), or nothing for a key
// the table cannot name (a modifier alone, Super).
std::optional<ui::Chord> glfw_chord(int key, int mods);

// The tutor's key for a GLFW key event (key, action, mods as the key callback gets them), or
// nothing when the event is not one of the table's (a repeat counts only for a row that repeats).
std::optional<ui::Key> tutor_key(int key, int action, int mods);

// Alt pressed and released with nothing between: as desktop toolkits do, it opens the menu bar.
// Fed every key event; true on the release that completes the tap.
class AltTap {
  public:
    bool on_key(int key, int action);

  private:
    bool armed_ = false;
};

}  // namespace gt
