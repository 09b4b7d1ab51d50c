// shortcuts.h: the keyboard: the shortcut keys the platform reports, what each does (through
// TutorApp's actions, the same the menus call) and the F1 window that lists them all.
#pragma once

namespace gt::ui {

class TutorApp;

// Shortcut keys, as the platform reports them (it maps its own key codes to these).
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
};

class Shortcuts {
  public:
    // A shortcut key; ignored while a field takes text, and while a dialog asks for something
    // (but Esc, which closes it).
    void key(TutorApp& app, Key k);
    // The F1 window, when open.
    void window();
    bool open = false;
};

}  // namespace gt::ui
