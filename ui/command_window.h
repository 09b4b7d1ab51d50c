// command_window.h: the "command manipulation window": C code whose numbers you drag.
//
// Demonstrates laying text out by hand with ImGui's draw list so that every number the printer
// reported (gt::NumberSpan) gets a hit rectangle, an invisible button and its parameter's help
// line. Drag horizontally or vertically to change a number (Shift: fine steps), double-click or
// Ctrl-click to type one, click GL_TRUE/GL_FALSE to toggle, right-click a colour (or click its
// swatch) for a colour picker. From the keyboard alone: Tab and Shift+Tab move a focus ring
// through the numbers, switches and swatches in reading order, Up and Down step the focused
// number, Enter types it, Space toggles (command_window_focus.cpp). Every change goes through
// the tutor's gt::Editor.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/code/printer.h"
#include "ui/edit.h"
#include "ui/layout.h"
#include "ui/theme.h"

struct ImFont;

namespace gt::ui {

// Where one span was drawn this frame, for hit-testing by tests (window coordinates).
struct SpanHit {
    Rect rect;   // the hit rectangle (the number plus its padding)
    std::string param_path;
    int component = 0;
    bool is_bool = false;
    std::string text;  // as printed
    bool locked = false;  // the Editor's lock refuses it (an exercise): dimmed, not draggable
    bool free_mark = false;  // marked free in the step being written (ui/authoring/)
};

// While a lesson is written (ui/authoring/authoring_panel.h): which numbers the selected step
// frees, marked in the code, and a click on a number (a press and a release without a drag)
// frees or locks it; a switch or a choice, whose click changes it, with a right-click.
struct FreeMarks {
    std::function<bool(const ParamDesc&, int)> is_free;
    std::function<void(const ParamDesc&, int)> toggle;
};

struct CodeStyle {
    ImFont* font = nullptr;
    float font_px = 16;       // the font's pixel height, after the layout's scale
    float line_height = 19;
    float content_scale = 1;  // drag steps are per logical pixel, divided by this
    bool lecture = false;     // larger drag targets
    CodePalette palette{};
};

// What has the keyboard's focus in the code.
enum class FocusKind { None, Number, Toggle, Swatch };
// The focus ring's colour: the code's text colour, at least 3:1 against its background in both
// themes (tests/test_keyboard_focus.cpp computes the ratio).
unsigned focus_ring_colour(const CodePalette& pal);

// The pixel size of printed code in a font: the longest line and the number of lines.
struct CodeSize {
    float width = 0, height = 0;
};
CodeSize measure_code(const std::string& text, const CodeStyle& st);

class CommandWindow {
public:
    // Draws `code` at the current ImGui cursor (inside a window or child) and handles the
    // mouse. Call once per frame; `ed` is the tutor's editor.
    // `context` names what is shown (tutor and page): lines are compared with the previous
    // frame's only while it stays the same, so switching pages highlights nothing.
    void draw(const CodeText& code, Editor& ed, const CodeStyle& st, const std::string& context = "");
    // The mouse's motion since the last frame, applied to the number being dragged before the
    // frame is laid out (TutorApp calls it after ImGui::NewFrame, before any panel): the code,
    // the views and every panel then show the new value in the frame that saw the motion, not
    // one frame later. Only while last frame's draw saw the drag's number held. The one place
    // a drag's motion is applied (TutorApp calls it every frame).
    void apply_drag_motion(Editor& ed);

    // The help line for what is under the mouse (or being dragged), empty if nothing.
    const std::string& help() const { return help_; }
    // A problem to show in the help line (a typed value that is not a number).
    const std::string& error() const { return error_; }
    const std::vector<SpanHit>& hits() const { return hits_; }
    bool dragging() const { return !drag_path_.empty(); }
    bool typing() const { return !type_path_.empty(); }
    bool picking_colour() const { return !picker_path_.empty(); }
    // Ends any drag, typing or picker (tutor switch, reset).
    void cancel(Editor& ed);
    // Set each frame before draw(): the authoring panel's marks, or none.
    void set_free_marks(std::optional<FreeMarks> m) { marks_ = std::move(m); }

    // ---- the keyboard focus (command_window_focus.cpp) ----
    // One thing the keyboard can reach, in reading order, as the last frame drew it.
    struct FocusTarget {
        std::string key;  // "material.front.diffuse#1"; a swatch: "swatch:material.front.diffuse"
        FocusKind kind = FocusKind::None;
        std::string path;
        int component = 0;
        Rect rect;
    };
    // Tab / Shift+Tab: the next or previous target (from none: the first or the last; at either
    // end it wraps). ImGui's own keyboard focus is let go, so that the keys are the code's alone.
    void focus_next(bool back);
    void clear_focus() { focus_.clear(); }
    // The focus on the target with this key (as the page's accessible mirror focuses a number);
    // false, and the focus unchanged, when the code drawn last has no such target.
    bool focus_key(const std::string& key);
    // The focus is on the last target (back: the first): Tab goes on beyond the code.
    bool focus_at_end(bool back) const {
        return !focus_.empty() && !targets_.empty() && (back ? targets_.front() : targets_.back()).key == focus_;
    }
    bool has_focus() const { return !focus_.empty(); }
    FocusKind focus_kind() const;
    const FocusTarget* focused() const;  // as last drawn; nullptr when none
    const std::vector<FocusTarget>& focus_targets() const { return targets_; }
    // Up/Down: the focused number by `steps` of its ParamDesc::step (in drag space, clamped),
    // as one undo step; a switch or a choice goes to its next or previous value. A locked
    // number refuses, and error() says why.
    void step_focused(Editor& ed, float steps);
    // Enter (enter = true) or Space: a number is typed in place (Enter only), a switch toggles,
    // a colour opens its picker.
    void activate_focused(Editor& ed, bool enter);
    // A value typed for (path, component), as the field Enter and a double-click open takes it:
    // one undo step, clamped; text that is not a number changes nothing and error() says so,
    // naming the parameter and its legal range; a locked number refuses, and error() says why.
    // Returns whether the value was set.
    bool type_value(Editor& ed, const ParamDesc& p, int component, const std::string& text);

    // Lines whose text changed recently fade from highlighted to plain over this long (the
    // fade holds while a number is dragged).
    static constexpr double kHighlightSeconds = 1.0;
    static constexpr double kHighlightSteps = 16;
    // The highlight strength of each line drawn last frame, 0 (none) to 1 (just changed).
    std::vector<float> line_highlights() const;
    // True while a highlight is fading: the platform must keep drawing frames until it is gone.
    // False during a drag, whose fade holds.
    bool highlighting() const;

private:
    void draw_colour_picker(Editor& ed);
    // Toggles a switch or moves a choice by `dir` (+1, -1), one undo step (a click, Space, Up).
    void toggle(Editor& ed, const ParamDesc& p, const std::string& path, int component, int dir);
    // The keyboard's targets of this frame, the focus kept or let go, and its help line.
    void update_focus(const Editor& ed, std::vector<FocusTarget> swatches);
    void draw_focus_ring(const CodeStyle& st);
    std::vector<FocusTarget> targets_;
    std::string focus_;         // the focused target's key, or empty
    bool focus_moved_ = false;  // it moved since the last frame: scroll it into view
    void track_changed_lines(const std::string& text, const std::string& context, double now);
    std::vector<SpanHit> hits_;
    std::optional<FreeMarks> marks_;
    std::string last_toggle_key_;  // the number a click freed or locked last, and when
    double last_toggle_time_ = -1e9;
    // The last frame's lines and when each last changed (ImGui time; -inf: not recently).
    std::vector<std::string> prev_lines_;
    std::vector<double> changed_at_;
    std::string prev_context_;
    double now_ = 0;
    std::string help_, error_;
    // The drag in progress: which value, and where it is in "drag space" (see drag_start).
    std::string drag_path_;
    std::string drag_param_;  // drag_path_'s parameter
    int drag_component_ = 0;
    float drag_acc_ = 0;
    float drag_start_value_ = 0;  // the number when the press began (a click moves nothing)
    float drag_scale_ = 1;    // the content scale the drag's steps are divided by
    bool drag_held_ = false;  // last frame's draw saw the drag's number held
    // Typing a value in place.
    std::string type_path_;
    int type_component_ = 0;
    char type_buf_[32] = {};
    bool type_focus_ = false;
    // The colour picker open, on which parameter.
    std::string picker_path_;
    bool picker_open_requested_ = false;
};

// A drag works in "drag space": the spot cutoff's 180 sits just above 90 there, so dragging
// down from "off" goes straight to 90 and dragging up past 90 turns the spotlight off.
float drag_start(const ParamDesc& p, float value);
float drag_to_value(const ParamDesc& p, float acc);
float drag_clamp(const ParamDesc& p, float acc);

}  // namespace gt::ui
