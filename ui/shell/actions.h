// actions.h: every action of the window as one row of one table: its name, its keys, its
// places in the menus, when it is enabled, what it runs. The menu bar (ui/shell/menu_bar.h),
// the keys (ui/shell/shortcuts.h, app/glfw_keys.h) and the F1 list all read this table, so a
// new action is one row, and a menu, its key and the list of keys cannot disagree.
//
// An action runs with an ActionContext: the active tutor, the panels it acts on and a few of
// the app's own operations (ActionHost, wired once by TutorApp). It touches nothing else:
// no action reaches the whole TutorApp.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/state/scene.h"
#include "ui/file_dialogs.h"
#include "ui/lecture_panel.h"
#include "ui/pages.h"

namespace gt::ui {

struct TutorState;
struct Requests;
class CommandWindow;
class InspectorPanel;
class LessonPanel;
class AuthoringPanel;
class MenuBar;
class MenuWriter;
class KeyboardWalk;

// An action of the table. (Named Key because the keys came first: a Key also names the key
// press that runs it, whichever tutor gives that key its meaning; see Shortcuts::key.)
enum class Key {
    M, L, S, R, T, Escape, Lecture /* F5 */, Fullscreen /* F11 */, Undo, Redo,
    C,              // the "All code" page, and back
    V,              // the "Shader version" page, and back
    H,              // the "Shader" page (the student's GLSL), and back
    ResetAll,       // Shift+R: the whole tutor, not just the page
    SaveSession,    // Ctrl+S
    OpenFile,       // Ctrl+O: a session, or one tutor's state file
    CopyCode,       // Ctrl+C: the snippet to the clipboard
    ExportCode,     // Ctrl+E: a .c file
    SaveScreenPng,  // F12: the screen-space view
    SaveWindowPng,  // Shift+F12: the whole window
    // The lecture's controls (ui/lecture_panel.h, ui/inspector_panel.h).
    Flat,           // f: GL_FLAT / GL_SMOOTH
    Wireframe,      // w: fill, wireframe, fill + wireframe
    Shading,        // p: fixed function, per-pixel Phong, split
    Animate,        // a: orbit the selected light
    Inspector,      // i: clicks and drags in the screen view inspect
    Shader,         // g: the GLSL source window
    LecturePanel,   // F6: the lecture controls as a panel
    Light0, Light1, Light2, Light3, Light4, Light5, Light6, Light7,  // 0..7: select a light
    Help,           // F1: the keyboard shortcuts
    PageUp, PageDown,  // a lesson's previous and next step (presenter remotes send these)
    // lightposition's meanings of m and s, and its page.
    ModelInWorld, SwapLightSpace, PositionPage,
    // Menu items without a key.
    SaveSessionAs, OpenObj, Quit, ResetWorldView, Normalize,
    OpenLesson, LessonPanelToggle, LessonReset, LessonCheck, LessonSaveAnswers, LessonClose,
    // Writing a lesson (ui/authoring/authoring_panel.h).
    AuthorNew, AuthorEditOpen, AuthorEditFile, AuthorAddStep, AuthorAddExercise, AuthorSetTarget, AuthorTry,
    AuthorSave, AuthorStop,
    LessonResetProgress, CopyLink,
    MenuBar,        // F10 (or Alt alone): the menu bar from the keyboard
    // The command window's keyboard focus (ui/command_window.h).
    FocusNext, FocusPrev, StepUp, StepDown, StepUpFine, StepDownFine, StepUpTen, StepDownTen,
    TypeValue,      // Enter: type the focused number
    Toggle,         // Space: GL_TRUE <-> GL_FALSE, or the focused colour's picker
};

// A key as every platform can name it: a letter or digit is its lower-case character, any
// other key one of these.
enum KeyName : int {
    kKeyEscape = 256, kKeyEnter, kKeySpace, kKeyTab, kKeyUp, kKeyDown, kKeyPageUp, kKeyPageDown,
    kKeyAlt,  // Alt pressed and released alone
    kKeyF1, kKeyF12 = kKeyF1 + 11,
};
inline constexpr int kShift = 1, kCtrl = 2, kAlt = 4;

struct Chord {
    int key = 0;   // 'a'..'z', '0'..'9' or a KeyName
    int mods = 0;  // kShift | kCtrl | kAlt
    bool operator==(const Chord&) const = default;
};
// "m", "Shift+R", "Ctrl+Shift+Z", "F5", "PageDown", "Esc", "Up".
std::string chord_text(const Chord& c);

// Which tutors a row exists in (or its keys work in).
enum Tutors : int { kLightMaterial = 1, kLightPosition = 2, kBothTutors = 3 };
inline bool in(Tutors set, Tutor t) { return (set & (t == Tutor::LightMaterial ? kLightMaterial : kLightPosition)) != 0; }

// What the actions need of the app itself, wired once by TutorApp (as LessonHost is).
struct ActionHost {
    std::function<void(Page)> set_page;
    std::function<void(Tutor)> set_tutor;
    std::function<void(bool)> set_lecture;
    std::function<void()> reset_page, reset_all;
    std::function<void(bool redo)> undo;
    std::function<void()> copy_code;
    std::function<void()> copy_link;     // the web page's address of this state; unset on the desktop
    std::function<void(FileDialog)> open_dialog;
    std::function<void()> ask_file_to_open, ask_obj_to_open;
    std::function<void()> save_session;  // where it was saved last, or ask the first time
    std::function<void(const std::string&)> apply_preset, open_model;
    std::function<void()> more_frames;   // let the UI settle after a key
    std::function<bool()> cancel_load;   // a model or lesson file being read: stop (whether one was)
};

// What one action runs with: this frame's (or this key's) view of the app.
struct ActionContext {
    const ActionHost& host;
    TutorState& ts;  // the active tutor: its Editor, page, light
    Tutor tutor;
    bool lecture;    // projector mode is on
    PanelContext panel;  // the lecture and lesson panels act with it
    LecturePanel& lecture_panel;
    LessonPanel& lesson;
    AuthoringPanel& authoring;  // a lesson being written
    InspectorPanel& inspector;
    CommandWindow& command;  // the code's keyboard focus
    KeyboardWalk& walk;      // Tab beyond the code, into the panels
    MenuBar& menu_bar;       // F10
    bool& shortcuts_open;    // the F1 window
    Requests& requests;      // quit, fullscreen
    bool dialog_asking;      // a file dialog asks for something: keys but Esc are its text
};

// Where a row is a menu item: the menu ("Lecture") and its order there; a separator before it.
struct Place {
    Place(const char* m, int o, bool sep = false) : menu(m), order(o), separator(sep) {}
    const char* menu;
    int order;
    bool separator;
};

enum class ActionKind {
    Item,     // a menu item (or none): runs
    Submenu,  // its key runs; in a menu it is a submenu of choices (Polygons (w))
};

struct Action {
    Key id = Key::Escape;
    std::string name;          // the menu item's label and the F1 line's words
    std::vector<Chord> keys;   // the first is the one the menu shows
    std::vector<Place> places;
    Tutors tutors = kBothTutors;  // where the row exists
    Tutors key_in = kBothTutors;  // where its keys work (a key that means another thing in the other tutor)
    bool repeats = false;         // a held key repeats it (undo, the arrows)
    std::string f1;               // the F1 line when not the name; rows in a row with the same share one line
    ActionKind kind = ActionKind::Item;
    std::function<bool(const ActionContext&)> enabled;  // unset: always
    std::function<bool(const ActionContext&)> checked;  // unset: not a check item
    std::function<std::string(const ActionContext&)> label;  // unset: the name
    std::function<void(ActionContext&)> run;
    // Submenu: its choices. An Item may draw a widget before itself on the same line (a light's switch).
    std::function<void(ActionContext&, MenuWriter&)> items, before;
};

// The menus of the bar, in its order, and what each holds besides rows: a list of things that
// come and go (materials, models, lessons, presets) drawn at a place among the rows.
struct MenuList {
    const char* menu;
    int order;
    bool separator;
    void (*draw)(ActionContext&, MenuWriter&);
};
const std::vector<const char*>& top_menus();
const std::vector<MenuList>& menu_lists();

const std::vector<Action>& actions();
const Action* find_action(Key k);
// The row a chord runs in a tutor (exact modifiers), or none.
const Action* action_for(const Chord& c, Tutor t);
// The Key a platform reports for a chord, whatever the tutor (Shortcuts::key finds the active
// tutor's meaning): an exact match, else the chord without Shift (Shift+m is m).
std::optional<Key> key_for_chord(const Chord& c);
// The row `k` runs in tutor `t`: k's own where it and its keys exist there, else the row its
// key has in t (Key::M in lightposition is ModelInWorld); none when the key means nothing there.
const Action* action_in(Key k, Tutor t);
// "Ctrl+Y, Ctrl+Shift+Z": every key of a row.
std::string keys_text(const Action& a);
bool enabled(const Action& a, const ActionContext& c);
// Runs it when enabled; returns whether it ran.
bool run(const Action& a, ActionContext& c);

// The F1 list: one line per row with a key (or per group of rows sharing their words).
struct ShortcutLine {
    std::string keys;  // "Ctrl+Z" or "0  1  2 ... 7"
    std::string what;
    std::vector<Key> actions;
};
std::vector<ShortcutLine> shortcut_lines();

}  // namespace gt::ui
