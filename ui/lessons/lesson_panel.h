// lesson_panel.h: a lesson in the window: step n of N, its title and text, Prev/Next
// (PageUp/PageDown, which presenter remotes send), Reset step; in an exercise the screen view
// compares the student's picture with the target (ui/lessons/compare_view.h), a live score on
// each edit, Check (passed or not, the term that differs most) and the hints one at a time.
//
// Demonstrates the lecture panel's pattern (ui/lecture_panel.h): one set of actions behind the
// Lesson menu, the keys and the panel, and every change of the scene through the tutor's
// Editor, which carries the step's lock while the step is open. The actions live in
// lesson_actions.cpp, the ImGui drawing in lesson_panel.cpp. Progress (which steps passed,
// each step's last state) goes into the session (core/state/state_json.h), answers into an
// answers file (core/lessons/answers.h).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/lessons/lesson.h"
#include "core/lessons/score.h"
#include "core/state/state_json.h"
#include "ui/layout.h"
#include "ui/lessons/compare_key.h"
#include "ui/lessons/lesson_scorer.h"

namespace gt::ui {

struct TutorState;
struct PanelContext;
enum class Key;

// What the panel needs of the app beyond a frame's PanelContext (set once, by TutorApp).
struct LessonHost {
    std::function<TutorState&(Tutor)> state;          // a tutor's state
    std::function<void(Tutor)> set_tutor;             // show that tutor
    std::function<void(const std::string&)> status;   // an error for the status line
    std::function<void(const std::string&)> note;     // a success note for it
    std::function<void()> cancel_edits;               // end a drag or typing in progress
    std::function<void(bool save_answers)> ask_path;  // the file dialog: Open lesson / Save answers
};

class LessonPanel {
public:
    void attach(LessonHost host) { host_ = std::move(host); }

    // ---- actions (lesson_actions.cpp) ----
    // Opens `lesson` on `step` (1-based; clamped). Progress starts empty.
    void open(Lesson lesson, int step);
    // Opens a built-in's name or a lesson file; on failure the status says why and the lesson
    // open before stays. Returns whether it opened.
    bool open_named(const std::string& name_or_path, int step = 1);
    void close();  // the lock goes, the scene stays
    bool is_open() const { return lesson_.has_value(); }
    const Lesson* lesson() const { return lesson_ ? &*lesson_ : nullptr; }
    int step() const { return step_; }  // 1-based; 0 when no lesson is open
    int steps() const { return lesson_ ? static_cast<int>(lesson_->steps.size()) : 0; }
    const LessonStep* current() const;
    bool in_exercise() const { return current() && current()->is_exercise(); }

    void go_to(int step);  // keeps the step left's state, opens the new one's
    void next() { go_to(step_ + 1); }
    void prev() { go_to(step_ - 1); }
    void reset_step();     // the step's start again (one undo step)
    // Reset progress: the panel asks first (Start over / Keep), then the lesson starts again at
    // step 1, every step from its start, none passed.
    void ask_reset_progress() { confirm_reset_ = is_open(); }
    bool asking_reset_progress() const { return confirm_reset_; }
    void reset_progress();
    // Scores the step at the grading size: passed or not, and the term that differs most.
    void check(PanelContext& c);
    void next_hint();      // one more of the step's hints
    void set_mode(CompareMode m) { mode_ = m; }
    void set_slider(float f);
    void set_blend(float f);
    CompareMode mode() const { return mode_; }
    // Writes an answers file (every exercise with a state, this step's as it is now), with the
    // student's name when one was given.
    bool save_answers(const std::string& path);
    // The student's name for answers files: none until asked (then Save answers asks it), ""
    // when left empty. Kept apart from any one lesson: the session holds it (Session::student).
    const std::optional<std::string>& student() const { return student_; }
    void set_student(std::optional<std::string> name) { student_ = std::move(name); }

    // What the screen view compares with (set in an exercise, else nullopt).
    std::optional<CompareKey> compare_key() const;

    // The live score of the state on screen (nullopt outside an exercise or before a frame).
    std::optional<double> live_mean() const { return live_mean_; }
    int live_scores() const { return live_scores_; }  // scored renders so far (each edit, not each frame)
    const std::optional<StepScore>& last_check() const { return check_; }
    int hints_shown() const { return hints_shown_; }
    bool passed(int step) const { return passed_.count(step) > 0; }
    const std::set<int>& passed_steps() const { return passed_; }

    // The session's part: the lesson, the step, which passed, each step's last state.
    std::optional<LessonProgress> progress() const;
    // Restores it (the lesson loaded by name again); false (and a status) if it does not load.
    bool restore(const LessonProgress& p);

    // ---- per frame (lesson_panel.cpp) ----
    // Before the layout: the live score when the scene changed; a refused edit's reason.
    void update(PanelContext& c);
    void menu_items(PanelContext& c);  // the Lesson menu's items
    void draw(PanelContext& c);        // the panel, and in an exercise the compare overlay
    bool key(Key k, PanelContext& c);  // PageUp/PageDown; false when not a lesson key

    bool panel_open = false;
    // Its layout is still settling (its heights changed in the last frames): draw another frame.
    bool settling() const { return is_open() && panel_open && layout_frames_ > 0; }
    Rect panel_rect() const { return is_open() && panel_open ? panel_rect_ : Rect{}; }
    // Where this frame drew its widgets ("text": the step's scrolling words; "next", "prev",
    // "reset", "reset progress", "start over", "keep", "check", "hint", "mode 0".."mode 3",
    // "slider", "blend"), for tests that click them.
    const std::map<std::string, Rect>& items() const { return items_; }
    // The verdict line Check gave ("" before a Check): what the panel shows.
    std::string verdict() const;
    // The live score as the panel shows it ("difference 3.1/255, passes at 3.0"; "" when none).
    std::string score_text() const;
    void release();  // GL resources, with the context current

private:
    void enter_step(int step);
    void keep_current_state();
    void note_item(const std::string& id);
    void compare_overlay(PanelContext& c);

    LessonHost host_;
    std::optional<Lesson> lesson_;
    int step_ = 0;
    std::set<int> passed_;
    std::map<int, Scene> states_;  // each step's last state
    std::optional<Scene> initial_before_;  // the tutor's reset state before the lesson
    std::optional<std::string> student_;   // the name Save answers writes
    Tutor tutor_ = Tutor::LightMaterial;   // the tutor the step runs in

    CompareMode mode_ = CompareMode::SideBySide;
    float slider_ = 0.5f, blend_ = 0.5f;
    LessonScorer scorer_;
    std::optional<Scene> scored_for_;  // the state the live score is of
    std::optional<double> live_mean_;
    int live_scores_ = 0;
    std::optional<StepScore> check_;
    int hints_shown_ = 0;
    std::string last_refusal_;
    bool confirm_reset_ = false;  // Reset progress asked: the panel asks to confirm

    Rect panel_rect_{};
    float text_h_ = 0, footer_h_ = 0;  // last frame's: the step's words, the buttons below them
    float last_text_h_ = 0;            // the frame before's words, to see them settle
    int layout_frames_ = 0;            // frames still to draw while the heights settle
    int hints_seen_ = 0;               // hints shown when the words were last drawn
    std::map<std::string, Rect> items_;
    bool dragging_slider_ = false;
};

}  // namespace gt::ui
