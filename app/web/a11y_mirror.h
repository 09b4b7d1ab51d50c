// a11y_mirror.h: the page's accessible mirror: beside the canvas, the same controls as HTML
// that a screen reader reads and a keyboard operates (ui/a11y/mirror_model.h is the data).
//
// Each number of the code is an element of role spinbutton named in words, with its value,
// range and drawn text; Up/Down step it by its step (Shift: a tenth, PageUp/PageDown: ten),
// Enter sets a typed value, each through the command window's own keyboard path (one undo step
// per press, so the scene changes as a drag would and the picture follows). Switches and
// choices, the table's actions as buttons, the status line with the live score and Check's
// verdict in a live region, and the canvas's text alternative. After each frame the mirror is
// built again and compared with the last: only what changed reaches the page's DOM (nothing at
// all in a frame that changed nothing). Touches the TutorApp it is attached to, through its
// command window, editor and actions, and the elements #gltutor-mirror, #gltutor-live and #canvas.
#pragma once

namespace gt::ui {
class TutorApp;
}

namespace gt::web {

// Once, when the app exists. `wake`: asks the page for a frame after the mirror changed the scene.
void attach_mirror(ui::TutorApp& app, void (*wake)());
// After every build of a frame: the mirror follows what the frame drew.
void update_mirror();

}  // namespace gt::web
