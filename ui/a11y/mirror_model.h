// mirror_model.h: the window as a screen reader is told it, as plain data: the accessible
// mirror the web page keeps beside its canvas (app/web/a11y_mirror.h puts it into the page).
//
// Built from what the window itself uses, never restated: every number, switch and choice the
// command window drew this frame (CommandWindow::hits(), with the text as printed), described
// by the parameter table (core/state/params.h: range, step, help); every action of the one
// table (ui/shell/actions.h) as a button, its label, enabled and checked as the menus show them;
// the status line, the lesson's live score and Check's verdict; and a sentence saying what the
// canvas shows. diff() says what changed since the last frame, so that only that touches the page.
// This file reads the parts it is given and changes nothing.
#pragma once

#include <string>
#include <vector>

#include "core/state/editor.h"
#include "core/state/params.h"
#include "ui/command_window.h"
#include "ui/shell/actions.h"

namespace gt::ui {

enum class MirrorRole {
    Number, // role spinbutton: Up/Down step it, a typed value sets it
    Switch, // GL_TRUE/GL_FALSE, glEnable/glDisable: role switch
    Choice, // GL_SMOOTH/GL_FLAT and the other names: a list to choose from
    Button, // an action of the table
};

struct MirrorItem {
    std::string key; // the command window's focus key ("lights[0].position#2"), or "action:N"
    MirrorRole role = MirrorRole::Number;
    std::string group;      // "Code", or the action's menu ("File", "Lesson"; "Keys" for none)
    std::string name;       // in words: "light 0 position, z"; an action's label
    std::string text;       // as drawn: "2.00", "GL_TRUE"; an action's keys ("Ctrl+Z")
    std::string help;       // the help line; a locked number: why it is locked
    float value = 0;        // Number, Switch (0/1), Choice (the index)
    float min = 0, max = 0; // the legal range (max infinite: none)
    float step = 0;         // ParamDesc::step: what Up and Down move it by
    std::vector<std::string> choices; // Choice: the names, by index
    bool disabled = false;            // locked in an exercise; an action that cannot run now
    bool checked = false;             // a switch on; an action shown checked in its menu
    bool checkable = false;           // an action that is on or off (a check item in its menu)
    bool operator==(const MirrorItem &) const = default;
};

// The sentences: the status line (or the code's own error), the lesson's live score and
// verdict (the live region), and the canvas's text alternative.
struct MirrorText {
    std::string status, score, verdict;
    std::string canvas;
    bool operator==(const MirrorText &) const = default;
};

struct Mirror {
    std::vector<MirrorItem> items;
    MirrorText text;
};

// "light 0 position, x", "front material diffuse, green", "light model two side", "rotation, y".
std::string param_words(const ParamDesc &p, int component);

// The numbers, switches and choices of the code as the command window drew them, in its order.
std::vector<MirrorItem> code_items(const std::vector<SpanHit> &spans, const Editor &ed);

// The table's actions that exist in this tutor and run from a menu or a key, as buttons (the
// command window's own keyboard walk and Quit, which a page cannot do, left out: the mirror is
// that walk).
std::vector<MirrorItem> action_items(const ActionContext &c);

// What the canvas shows, in a sentence or two (its text alternative).
struct Shown {
    Tutor tutor = Tutor::LightMaterial;
    std::string page;  // "Material"
    std::string model; // "torus"
    std::vector<int> lights_on;
    bool lecture = false;
    std::string lesson; // "lecture11", empty when none is open
    int step = 0, steps = 0;
    std::string step_title;
    bool exercise = false;
    std::string score; // the live score as the lesson panel shows it
};
std::string describe_canvas(const Shown &s);

// What changed from one frame's mirror to the next: the items' order (structure: the page
// changed, a light went on), which items (by index in `after`), which sentences.
struct MirrorDiff {
    bool structure = false;
    std::vector<size_t> changed;
    bool status = false, live = false, canvas = false;
    bool empty() const { return !structure && changed.empty() && !status && !live && !canvas; }
};
MirrorDiff diff(const Mirror &before, const Mirror &after);

} // namespace gt::ui
