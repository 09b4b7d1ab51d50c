// authoring_actions.cpp: the authoring panel's actions (ui/authoring/authoring_panel.h), the same
// for the Lesson menu and the panel's buttons. The draft changes only through Authoring (one
// undo step each), the scene only through the tutor's Editor.
#include <filesystem>

#include "core/lessons/lesson_writer.h"
#include "ui/authoring/authoring_panel.h"
#include "ui/lessons/lesson_panel.h"
#include "ui/tutor_app.h"

namespace gt::ui {

Editor& AuthoringPanel::editor() { return host_.state(host_.tutor()).editor; }
const Scene& AuthoringPanel::now() { return host_.state(host_.tutor()).scene(); }

bool AuthoringPanel::shown() const {
    return authoring_ && (trial_ || !host_.lesson || !host_.lesson->is_open());
}

void AuthoringPanel::begin_editing(LessonDraft d) {
    if (trial_) back();
    authoring_.emplace(std::move(d));
    problems_.clear();
    checked_for_.reset();
    measured_for_draft_.reset();
    measured_.reset();
    advice_.reset();
}

void AuthoringPanel::start_new() {
    LessonDraft d;
    d.title = "New lesson";
    begin_editing(std::move(d));
    if (host_.note) host_.note("A new lesson: set up the picture, then Add step or Add exercise here");
}

void AuthoringPanel::edit(const Lesson& l, const std::string& path) { begin_editing(draft_of(l, path)); }

bool AuthoringPanel::edit_named(const std::string& name_or_path) {
    try {
        const Lesson l = load_lesson(name_or_path);
        const bool builtin = builtin_lesson_text(name_or_path).has_value();
        edit(l, builtin ? "" : name_or_path);  // a built-in is edited as a copy, saved elsewhere
        if (host_.note)
            host_.note(builtin ? "Editing a copy of " + name_or_path + ": Save lesson asks where it goes"
                               : "Editing " + name_or_path);
        return true;
    } catch (const std::exception& e) {
        if (host_.status) host_.status(e.what());
        return false;
    }
}

bool AuthoringPanel::edit_open_lesson() {
    LessonPanel* lp = host_.lesson;
    if (!lp || !lp->is_open()) return false;
    const Lesson l = *lp->lesson();
    const int step = lp->step();
    const bool builtin = builtin_lesson_text(l.source).has_value();
    lp->close();
    edit(l, builtin ? "" : l.source);
    authoring_->select(step - 1);
    return true;
}

void AuthoringPanel::stop() {
    if (trial_) back();
    authoring_.reset();
    problems_.clear();
    measured_.reset();
    advice_.reset();
}

void AuthoringPanel::add_step() {
    if (!authoring_) return;
    if (host_.cancel_edits) host_.cancel_edits();
    authoring_->add_step(now(), editor());
}

void AuthoringPanel::add_exercise() {
    if (!authoring_) return;
    if (host_.cancel_edits) host_.cancel_edits();
    authoring_->add_exercise(now(), editor());
}

bool AuthoringPanel::set_target() {
    if (!authoring_) return false;
    if (host_.cancel_edits) host_.cancel_edits();
    return authoring_->set_target(now(), editor());
}

bool AuthoringPanel::set_start() {
    if (!authoring_) return false;
    if (host_.cancel_edits) host_.cancel_edits();
    return authoring_->set_start(now(), editor());
}

void AuthoringPanel::load_start() {
    const DraftStep* s = authoring_ ? authoring_->selected_step() : nullptr;
    if (!s) return;
    if (host_.cancel_edits) host_.cancel_edits();
    if (s->state.tutor != host_.tutor() && host_.set_tutor) host_.set_tutor(s->state.tutor);
    editor().replace(s->state, "start of step " + std::to_string(authoring_->selected() + 1));
}

void AuthoringPanel::load_target() {
    const DraftStep* s = authoring_ ? authoring_->selected_step() : nullptr;
    if (!s || !s->target) return;
    if (host_.cancel_edits) host_.cancel_edits();
    if (s->target->tutor != host_.tutor() && host_.set_tutor) host_.set_tutor(s->target->tutor);
    editor().replace(*s->target, "target of step " + std::to_string(authoring_->selected() + 1));
}

void AuthoringPanel::select(int i) {
    if (authoring_) authoring_->select(i);
}

void AuthoringPanel::move(int i, int by) {
    if (authoring_) authoring_->move(i, by, editor());
}
void AuthoringPanel::duplicate(int i) {
    if (authoring_) authoring_->duplicate(i, editor());
}
void AuthoringPanel::remove(int i) {
    if (authoring_) authoring_->remove(i, editor());
}
void AuthoringPanel::set_title(const std::string& t) {
    if (authoring_) authoring_->set_title(t, editor());
}
void AuthoringPanel::set_step_title(const std::string& t) {
    if (authoring_) authoring_->set_step_title(t, editor());
}
void AuthoringPanel::set_step_text(const std::string& t) {
    if (authoring_) authoring_->set_step_text(t, editor());
}
void AuthoringPanel::set_hints(const std::vector<std::string>& h) {
    if (authoring_) authoring_->set_hints(h, editor());
}
void AuthoringPanel::set_pass(float p) {
    if (authoring_) authoring_->set_pass(p, editor());
}
void AuthoringPanel::use_suggested_pass() {
    if (advice_) set_pass(advice_->suggested);
}

void AuthoringPanel::toggle_shader_free() {
    const DraftStep* s = authoring_ ? authoring_->selected_step() : nullptr;
    if (s) authoring_->set_shader_free(!Authoring::shader_free(*s), editor());
}

void AuthoringPanel::toggle_free(const ParamDesc& p, int component) {
    if (!authoring_ || !authoring_->selected_step()) {
        if (host_.status) host_.status("No step to free numbers in: Add exercise here first");
        return;
    }
    if (!may_be_free(p)) {
        if (host_.status) host_.status(p.path + " cannot be free (an answer could name any file or tutor)");
        return;
    }
    authoring_->toggle_free(p, component, editor());
}

bool AuthoringPanel::is_free(const ParamDesc& p, int component) const {
    const DraftStep* s = authoring_ ? authoring_->selected_step() : nullptr;
    return s && Authoring::is_free(*s, p, component);
}

const std::string& AuthoringPanel::path() const {
    static const std::string none;
    return authoring_ ? authoring_->draft().path : none;
}

bool AuthoringPanel::save(const std::string& path) {
    if (!authoring_) return false;
    try {
        const Lesson back = save_lesson(authoring_->draft(), path);
        authoring_->set_path(path);
        if (host_.note)
            host_.note("Saved " + path + ": " + std::to_string(back.steps.size()) + " steps, " +
                       std::to_string(back.exercises()) + " exercises");
        return true;
    } catch (const std::exception& e) {
        if (host_.status) host_.status(e.what());
        return false;
    }
}

bool AuthoringPanel::try_step() {
    if (!authoring_ || !authoring_->selected_step() || !host_.lesson || trial_) return false;
    if (host_.cancel_edits) host_.cancel_edits();
    Trial t;
    for (Tutor tu : {Tutor::LightMaterial, Tutor::LightPosition}) {
        TutorState& ts = host_.state(tu);
        ts.editor.end();
        t.editors[static_cast<size_t>(tu)] = ts.editor;
        t.initial[static_cast<size_t>(tu)] = ts.initial;
    }
    t.tutor = host_.tutor();
    trial_ = std::move(t);
    host_.lesson->open(lesson_of(authoring_->draft()), authoring_->selected() + 1);
    return true;
}

void AuthoringPanel::back() {
    if (!trial_) return;
    if (host_.lesson) host_.lesson->close();
    for (Tutor tu : {Tutor::LightMaterial, Tutor::LightPosition}) {
        TutorState& ts = host_.state(tu);
        ts.editor = *trial_->editors[static_cast<size_t>(tu)];
        ts.initial = trial_->initial[static_cast<size_t>(tu)];
    }
    if (host_.set_tutor) host_.set_tutor(trial_->tutor);
    trial_.reset();
}

bool AuthoringPanel::undo(TutorState& ts) { return authoring_ && !trial_ ? authoring_->undo(ts.editor) : ts.editor.undo(); }
bool AuthoringPanel::redo(TutorState& ts) { return authoring_ && !trial_ ? authoring_->redo(ts.editor) : ts.editor.redo(); }
std::string AuthoringPanel::undo_label(const TutorState& ts) const {
    return authoring_ && !trial_ ? authoring_->undo_label(ts.editor) : ts.editor.undo_label();
}
std::string AuthoringPanel::redo_label(const TutorState& ts) const {
    return authoring_ && !trial_ ? authoring_->redo_label(ts.editor) : ts.editor.redo_label();
}

std::optional<LessonDraft> AuthoringPanel::draft() const {
    if (!authoring_) return std::nullopt;
    return authoring_->draft();
}

void AuthoringPanel::restore(const LessonDraft& d) { begin_editing(d); }

std::optional<Scene> AuthoringPanel::trial_scene(Tutor t) const {
    if (!trial_) return std::nullopt;
    return trial_->editors[static_cast<size_t>(t)]->scene();
}

void AuthoringPanel::release() {
    pictures_.release();
    measure_fbo_.release();
}

}  // namespace gt::ui
