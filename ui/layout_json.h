// layout_json.h: what the last frame drew where, as JSON: the layout's rectangles, every
// number's hit rectangle, the menus, the panels, the code, the status line and the frame
// counters. Tests that drive the real window with xdotool read it (app/window.cpp writes it
// to GLTUTOR_LAYOUT_FILE); it reads TutorApp and changes nothing.
#pragma once

#include <string>

namespace gt::ui {

class TutorApp;

std::string layout_json(const TutorApp& app);

}  // namespace gt::ui
