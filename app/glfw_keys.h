// glfw_keys.h: the tutor's keyboard, from GLFW's key events: one table for the desktop window
// and the web page (whose GLFW is emscripten's), so the two cannot drift apart.
#pragma once

#include <optional>

#include "ui/tutor_app.h"

namespace gt {

// The tutor's key for a GLFW key event (key, action, mods as the key callback gets them), or
// nothing when the event is not one of the tutor's.
std::optional<ui::Key> tutor_key(int key, int action, int mods);

}  // namespace gt
