// view_panels.h: the input over the two 3D views (the render core draws the views themselves,
// under ImGui, through the compositor): dragging the screen view turns the model (one edit
// step per drag, through the tutor's Editor) or, in inspector mode, picks pixels; dragging the
// world view orbits its camera and the wheel zooms (a way of looking, not an edit). Each view's
// name is drawn in its corner.
#pragma once

#include "ui/layout.h"

namespace gt::ui {

class TutorApp;

// One view's transparent window over r (window coordinates); screen: the screen-space view.
void view_panel(TutorApp& app, const char* id, const Rect& r, bool screen);

}  // namespace gt::ui
