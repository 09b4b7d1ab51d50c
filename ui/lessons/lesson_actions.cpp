// lesson_actions.cpp: the lesson panel's actions (ui/lessons/lesson_panel.h), the same for the
// Lesson menu, the keys and the panel. Every change of the scene goes through the tutor's Editor.
#include <algorithm>

#include "core/lessons/answers.h"
#include "ui/lessons/lesson_panel.h"
#include "ui/tutor_app.h"

namespace gt::ui {

const LessonStep* LessonPanel::current() const {
    if (!lesson_ || step_ < 1 || step_ > steps()) return nullptr;
    return &lesson_->steps[static_cast<size_t>(step_ - 1)];
}

void LessonPanel::keep_current_state() {
    if (!current() || !host_.state) return;
    states_[step_] = host_.state(tutor_).scene();
}

void LessonPanel::enter_step(int step) {
    step_ = step;
    const LessonStep& s = *current();
    tutor_ = s.state.tutor;
    if (host_.cancel_edits) host_.cancel_edits();
    if (host_.set_tutor) host_.set_tutor(tutor_);
    TutorState& ts = host_.state(tutor_);
    if (!initial_before_) initial_before_ = ts.initial;
    Editor& ed = ts.editor;
    ed.end();
    // The step's own start, or where the student left it; locked things always the step's.
    ed.set_lock(std::nullopt);
    const auto kept = states_.find(step);
    ed.replace(kept != states_.end() ? s.apply_free(kept->second) : s.state,
               "lesson step " + std::to_string(step));
    ed.set_lock(s.lock());
    ed.clear_history();
    ts.initial = s.state;  // r and Shift+R go back to the step's start
    check_.reset();
    hints_shown_ = 0;
    scored_for_.reset();
    live_mean_.reset();
}

void LessonPanel::open(Lesson lesson, int step) {
    close();
    confirm_reset_ = false;
    lesson_ = std::move(lesson);
    passed_.clear();
    states_.clear();
    panel_open = true;
    if (lesson_->steps.empty()) {
        lesson_.reset();
        return;
    }
    enter_step(std::clamp(step, 1, steps()));
}

bool LessonPanel::open_named(const std::string& name_or_path, int step) {
    try {
        Lesson l = load_lesson(name_or_path);
        if (step < 1 || step > static_cast<int>(l.steps.size()))
            throw LessonError(name_or_path + ": step " + std::to_string(step) + " is not in the lesson; legal: 1.." +
                              std::to_string(l.steps.size()));
        open(std::move(l), step);
        return true;
    } catch (const std::exception& e) {
        if (host_.status) host_.status(e.what());
        return false;
    }
}

void LessonPanel::close() {
    if (!lesson_) return;
    keep_current_state();
    if (host_.state) {
        TutorState& ts = host_.state(tutor_);
        if (host_.cancel_edits) host_.cancel_edits();
        ts.editor.end();
        ts.editor.set_lock(std::nullopt);
        if (initial_before_) ts.initial = *initial_before_;
    }
    initial_before_.reset();
    lesson_.reset();
    step_ = 0;
    check_.reset();
    live_mean_.reset();
    scored_for_.reset();
}

void LessonPanel::go_to(int step) {
    if (!lesson_ || step < 1 || step > steps() || step == step_) return;
    keep_current_state();
    enter_step(step);
}

void LessonPanel::reset_step() {
    const LessonStep* s = current();
    if (!s) return;
    if (host_.cancel_edits) host_.cancel_edits();
    Editor& ed = host_.state(tutor_).editor;
    ed.end();
    ed.replace(s->state, "reset step " + std::to_string(step_));
    check_.reset();
    hints_shown_ = 0;
}

void LessonPanel::reset_progress() {
    confirm_reset_ = false;
    if (!lesson_) return;
    passed_.clear();
    states_.clear();
    step_ = 0;  // entered afresh, from the step's start
    enter_step(1);
}

void LessonPanel::check(PanelContext& c) {
    const LessonStep* s = current();
    if (!s || !s->is_exercise()) return;
    check_ = scorer_.check(c.renderer, *s, host_.state(tutor_).scene());
    if (!check_) {
        if (host_.status) host_.status("Check needs the desktop's renderer; `gltutor grade` scores this answer");
        return;
    }
    if (check_->passed) passed_.insert(step_);
}

void LessonPanel::next_hint() {
    const LessonStep* s = current();
    if (s && hints_shown_ < static_cast<int>(s->hints.size())) ++hints_shown_;
}

void LessonPanel::set_slider(float f) { slider_ = std::clamp(f, 0.0f, 1.0f); }
void LessonPanel::set_blend(float f) { blend_ = std::clamp(f, 0.0f, 1.0f); }

std::optional<CompareKey> LessonPanel::compare_key() const {
    const LessonStep* s = current();
    if (!s || !s->is_exercise()) return std::nullopt;
    CompareKey k;
    k.mode = mode_;
    k.slider = mode_ == CompareMode::Slider ? slider_ : 0.5f;  // only what the mode draws
    k.blend = mode_ == CompareMode::Onion ? blend_ : 0.5f;
    k.target = *s->target;
    return k;
}

std::string LessonPanel::verdict() const {
    const LessonStep* s = current();
    if (!check_ || !s) return "";
    char mean[64];
    std::snprintf(mean, sizeof mean, "%.1f/255 (pass: %.1f)", check_->mean, static_cast<double>(s->pass));
    if (check_->passed) return std::string("Passed: the pictures differ by ") + mean + ".";
    std::string v = std::string("Not yet: the pictures differ by ") + mean + ".";
    if (!check_->diagnosis.advice.empty()) v += " " + check_->diagnosis.advice + ".";
    return v;
}

bool LessonPanel::save_answers(const std::string& path) {
    if (!lesson_) {
        if (host_.status) host_.status("No lesson is open: its answers are what Save answers writes");
        return false;
    }
    keep_current_state();
    Answers a;
    a.lesson = lesson_->title;
    a.student = student_.value_or("");
    for (const auto& [step, scene] : states_)
        if (step >= 1 && step <= steps() && lesson_->steps[static_cast<size_t>(step - 1)].is_exercise())
            a.states[step] = scene;
    try {
        gt::save_answers(path, a);
    } catch (const std::exception& e) {
        if (host_.status) host_.status(e.what());
        return false;
    }
    if (host_.note) host_.note("Saved the answers to " + path);
    return true;
}

std::optional<LessonProgress> LessonPanel::progress() const {
    if (!lesson_) return std::nullopt;
    LessonProgress p;
    p.lesson = lesson_->source;
    p.step = step_;
    p.passed.assign(passed_.begin(), passed_.end());
    p.states = states_;
    if (host_.state) p.states[step_] = host_.state(tutor_).scene();
    return p;
}

bool LessonPanel::restore(const LessonProgress& p) {
    try {
        Lesson l = load_lesson(p.lesson);
        const int n = static_cast<int>(l.steps.size());
        open(std::move(l), 1);
        if (!lesson_) return false;
        for (int s : p.passed)
            if (s >= 1 && s <= n) passed_.insert(s);
        for (const auto& [s, scene] : p.states)
            if (s >= 1 && s <= n) states_[s] = scene;
        step_ = 0;  // enter the step afresh, from its kept state
        enter_step(std::clamp(p.step, 1, n));
        return true;
    } catch (const std::exception& e) {
        if (host_.status) host_.status(std::string("The session's lesson did not open: ") + e.what());
        return false;
    }
}

void LessonPanel::release() {
    scorer_.release();
}

}  // namespace gt::ui
