// authoring_panel.h: a lecturer writes a lesson in the window (Lesson > New lesson, Edit
// lesson): steps added from the state on screen (Add step, Add exercise here), a target set
// from it (Set target here: the parameters in which start and target differ become free at
// once), numbers freed and locked by a click in the command window (free numbers marked; the
// shader as a whole by a button), title, text, hints and pass edited here, steps moved,
// duplicated and deleted, each target as a small picture in the step list. gltutor checks as
// the author works (core/lessons/authoring_checks.h) and suggests a pass from measurements of
// the selected exercise. Try it plays the step as a student would, through the lesson panel,
// and returns to authoring; Save lesson writes the lesson format, checked as `lesson show`
// checks it (core/lessons/lesson_writer.h).
//
// Every change is one undo step of core/lessons/authoring.h, whose history sits beside the
// tutor's Editor; the draft is part of the session (autosaved). The panel takes a narrow context:
// the frame's PanelContext, the tutors' states and the lesson panel (Try it, Edit the open
// lesson), and a few of the app's operations (AuthoringHost). The actions are in
// authoring_actions.cpp, the ImGui drawing in authoring_panel.cpp.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "core/lessons/authoring.h"
#include "core/lessons/authoring_checks.h"
#include "core/lessons/lesson.h"
#include "ui/authoring/step_pictures.h"
#include "ui/layout.h"
#include "ui/lessons/compare_view.h"

namespace gt::ui {

struct TutorState;
struct PanelContext;
class LessonPanel;

// What the panel needs of the app (set once, by TutorApp).
struct AuthoringHost {
    std::function<TutorState&(Tutor)> state;         // a tutor's state
    std::function<Tutor()> tutor;                     // the active tutor
    std::function<void(Tutor)> set_tutor;
    std::function<void(const std::string&)> status;  // an error for the status line
    std::function<void(const std::string&)> note;    // a success note
    std::function<void()> cancel_edits;              // end a drag or typing in progress
    std::function<void()> ask_save_path;              // the Save lesson dialog
    std::function<void()> redraw_whole;              // a step picture changed: draw the next frame whole
    LessonPanel* lesson = nullptr;                    // Try it plays a step in it
};

class AuthoringPanel {
public:
    void attach(AuthoringHost host) { host_ = std::move(host); }

    // ---- actions (authoring_actions.cpp) ----
    void start_new();                        // New lesson: no steps yet, titled "New lesson"
    void edit(const Lesson& l, const std::string& path);  // path "": a built-in's copy
    bool edit_named(const std::string& name_or_path);     // a built-in (as a copy) or a file
    bool edit_open_lesson();                 // the lesson panel's lesson, at its step
    void stop();                             // the draft goes (it was saved, or it is not wanted)
    bool active() const { return authoring_.has_value(); }
    // Shown and acting: authoring, and no lesson open in the lesson panel but a Try it.
    bool shown() const;
    const Authoring* authoring() const { return authoring_ ? &*authoring_ : nullptr; }

    void add_step();
    void add_exercise();
    bool set_target();
    bool set_start();
    void load_start();   // the selected step's start into the tutor (one undo step of its Editor)
    void load_target();
    void select(int i);
    void move(int i, int by);
    void duplicate(int i);
    void remove(int i);
    void set_title(const std::string& t);
    void set_step_title(const std::string& t);
    void set_step_text(const std::string& t);
    void set_hints(const std::vector<std::string>& h);
    void set_pass(float p);
    void use_suggested_pass();
    void toggle_shader_free();
    // A click on a number of the command window while authoring: frees or locks it.
    void toggle_free(const ParamDesc& p, int component);
    bool is_free(const ParamDesc& p, int component) const;
    // Save lesson: to `path` (checked first: nothing is written when it does not read back).
    bool save(const std::string& path);
    const std::string& path() const;

    // Try it: the selected step as a student plays it, from its start; back() returns to the
    // state, the undo history and the tutor as they were.
    bool try_step();
    void back();
    bool trying() const { return trial_.has_value(); }

    // Ctrl+Z and Ctrl+Y while authoring: this history's change or the Editor's, whichever came last.
    bool undo(TutorState& ts);
    bool redo(TutorState& ts);
    std::string undo_label(const TutorState& ts) const;
    std::string redo_label(const TutorState& ts) const;

    // The session's part: the draft. What the tutors show during Try it is the trial's: the
    // session keeps the states from before it (trial_scene).
    std::optional<LessonDraft> draft() const;
    void restore(const LessonDraft& d);
    std::optional<Scene> trial_scene(Tutor t) const;

    // Every problem of the draft (no picture needed), and the selected exercise's measured
    // advice once measured (the problems of both in `problems`).
    const std::vector<AuthoringProblem>& problems() const { return problems_; }
    const std::optional<PassAdvice>& advice() const { return advice_; }
    const std::optional<StepMeasurements>& measurements() const { return measured_; }
    int measure_count() const { return measures_; }
    const StepPictures& pictures() const { return pictures_; }

    // ---- per frame (authoring_panel.cpp) ----
    // Before the layout: the checks, the selected exercise measured when it changed.
    void update(PanelContext& c);
    void draw(PanelContext& c);
    Rect panel_rect() const { return shown() ? panel_rect_ : Rect{}; }
    // Where this frame drew its widgets ("step 1", "add step", "set target", "try", "save", "title",
    // "step title", "text", "pass", "suggest", "shader free", "up", "down", "duplicate", "delete",
    // "back", ...), for tests that click them.
    const std::map<std::string, Rect>& items() const { return items_; }
    bool settling() const { return shown() && layout_frames_ > 0; }
    void release();

private:
    struct Trial {
        std::array<std::optional<Editor>, 2> editors;
        std::array<Scene, 2> initial;
        Tutor tutor = Tutor::LightMaterial;
    };
    Editor& editor();
    const Scene& now();
    void begin_editing(LessonDraft d);
    void note_item(const std::string& id);
    void step_list(PanelContext& c);
    void step_editor(PanelContext& c);
    void checks_and_pass(PanelContext& c);
    void text_field(const char* id, const std::string& value, bool multiline, size_t max_chars,
                    const std::function<void(const std::string&)>& apply);

    AuthoringHost host_;
    std::optional<Authoring> authoring_;
    std::optional<Trial> trial_;
    std::vector<AuthoringProblem> problems_, static_problems_;
    std::optional<LessonDraft> checked_for_;
    std::optional<DraftStep> measured_for_draft_;
    std::optional<StepMeasurements> measured_;
    std::optional<PassAdvice> advice_;
    int measures_ = 0;
    PictureTexture measure_fbo_;
    StepPictures pictures_;
    Rect panel_rect_{};
    std::map<std::string, Rect> items_;
    int layout_frames_ = 0;
    int scrolled_to_ = -1;  // the selected step the list last scrolled to
    float last_height_ = 0;
};

}  // namespace gt::ui
