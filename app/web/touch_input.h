// touch_input.h: a finger on the page's canvas, as the mouse the tutor already understands.
//
// Emscripten's GLFW takes a touch as a press of the left button where the mouse last was, and
// never moves the pointer with a finger, so nothing can be dragged. Here a touch becomes the
// very mouse events the page already handles, given to the canvas, so it takes the mouse's own
// code paths (a drag of a number, an orbit of the world view, a click): one finger moved is a
// left-button drag from where it landed; a tap is a click (two quick taps a double-click,
// which types a value); a finger held still for half a second is a right click (a colour's
// picker); two fingers pinching are the wheel over the point between them (the world view's
// zoom); while a finger is the pointer, every widget takes a press a few pixels around it
// (ImGui's TouchExtraPadding). Touches elsewhere on the page (the accessible mirror) are the browser's as before.
// Touches only the canvas #canvas, listeners on the window and ImGui's style.
#pragma once

namespace gt::web {

// Once, after the GLFW window exists.
void install_touch_input();

}  // namespace gt::web
