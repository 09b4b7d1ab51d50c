// authoring.h: the changes a lecturer makes to a lesson being written (core/state/lesson_draft.h)
// in the window: steps added from the state on screen, a target set from it (the parameters in
// which start and target differ become free at once), numbers freed and locked, titles, texts,
// hints and pass edited, steps moved, duplicated and deleted. Each change is one undo step.
//
// Its history sits beside the tutor's Editor (core/state/editor.h), and Ctrl+Z takes back
// whichever came last: a change here notes where the Editor's history stood (Editor::position),
// and undo() undoes this history's last change only while the Editor is still there; otherwise
// the Editor's. No GL, no UI.
#pragma once

#include <string>
#include <vector>

#include "core/state/editor.h"
#include "core/state/lesson_draft.h"
#include "core/state/params.h"

namespace gt {

class Authoring {
public:
    explicit Authoring(LessonDraft d = {}) : draft_(std::move(d)) {}

    const LessonDraft& draft() const { return draft_; }
    int selected() const { return draft_.selected; }  // 0-based
    const DraftStep* selected_step() const;
    void select(int i);  // not a change: which step the panel shows

    // ---- changes (each one undo step; `ed` is the tutor's Editor) ----
    // A text step after the selected one, starting at `now`; it becomes the selected one.
    void add_step(const Scene& now, Editor& ed);
    // An exercise after the selected one: `now` is its start, and its target until set_target.
    void add_exercise(const Scene& now, Editor& ed);
    // `now` becomes the selected step's target (a text step becomes an exercise); every
    // parameter in which the start and `now` differ becomes free. False with no step.
    bool set_target(const Scene& now, Editor& ed);
    // `now` becomes the selected step's start.
    bool set_start(const Scene& now, Editor& ed);
    // Frees or locks one number of the selected step (a whole row for a switch or a choice).
    void toggle_free(const ParamDesc& p, int component, Editor& ed);
    // The student's shader, both stages as a whole.
    void set_shader_free(bool free, Editor& ed);
    void set_title(const std::string& t, Editor& ed);
    void set_step_title(const std::string& t, Editor& ed);
    void set_step_text(const std::string& t, Editor& ed);
    void set_hints(const std::vector<std::string>& h, Editor& ed);
    void set_pass(float pass, Editor& ed);
    void move(int step, int by, Editor& ed);  // by -1: up one, +1: down one
    void duplicate(int step, Editor& ed);
    void remove(int step, Editor& ed);
    // Typing in a field: every change between these two with the same label is one undo step
    // (the draft follows each key, so that the session holds what was typed).
    void begin_typing() { typing_ = true; }
    void end_typing() { typing_ = false; }
    // Where the draft is saved from now on (not a change: Save writes it).
    void set_path(const std::string& path) { draft_.path = path; }

    // ---- undo, the two histories together ----
    bool undo(Editor& ed);
    bool redo(Editor& ed);
    bool can_undo(const Editor& ed) const { return next_undo_is_mine(ed) || ed.can_undo() || ed.in_transaction(); }
    bool can_redo(const Editor& ed) const { return next_redo_is_mine(ed) || ed.can_redo(); }
    std::string undo_label(const Editor& ed) const;
    std::string redo_label(const Editor& ed) const;
    size_t changes() const { return undo_.size(); }  // this history's steps

    // Whether (p, component) is free in step `s` (a whole row or that component is named).
    static bool is_free(const DraftStep& s, const ParamDesc& p, int component);
    static bool shader_free(const DraftStep& s);

private:
    struct Change {
        LessonDraft before, after;
        std::string label;
        uint64_t editor_position = 0;  // where the Editor's history stood
        uint64_t editor_last = 0;      // its newest step then (redo: nothing newer since)
    };
    DraftStep* step_at_selected();
    void commit(const LessonDraft& before, std::string label, Editor& ed);
    bool next_undo_is_mine(const Editor& ed) const;
    bool next_redo_is_mine(const Editor& ed) const;

    LessonDraft draft_;
    std::vector<Change> undo_, redo_;
    bool typing_ = false;
};

// The rows of a parameter table that a step's free list may name (everything but the tutor and
// the model's name, which no answer may change).
bool may_be_free(const ParamDesc& p);

}  // namespace gt
