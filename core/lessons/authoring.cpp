// authoring.cpp: see authoring.h.
#include "core/lessons/authoring.h"

#include <algorithm>

#include "core/state/param_lock.h"

namespace gt {

namespace {

constexpr size_t kHistoryLimit = 500;  // the Editor's

std::string component_path(const ParamDesc& p, int c) {
    return param_components(p) > 1 ? p.path + "[" + std::to_string(c) + "]" : p.path;
}

void erase_row(std::vector<std::string>& free, const ParamDesc& p) {
    std::erase_if(free, [&](const std::string& f) { return f == p.path || f.rfind(p.path + "[", 0) == 0; });
}

// Every component of a row named one by one becomes the row.
void merge_rows(std::vector<std::string>& free, const ParamDesc& p) {
    const int n = param_components(p);
    if (n < 2) return;
    for (int c = 0; c < n; ++c)
        if (std::find(free.begin(), free.end(), component_path(p, c)) == free.end()) return;
    const auto at = std::find(free.begin(), free.end(), component_path(p, 0)) - free.begin();
    erase_row(free, p);
    free.insert(free.begin() + std::min<long>(at, static_cast<long>(free.size())), p.path);
}

bool is_shader_row(const ParamDesc& p) { return p.path == "shader.vertex" || p.path == "shader.fragment"; }

void free_shader(DraftStep& s, bool free) {
    std::erase_if(s.free, [](const std::string& f) { return f == "shader.vertex" || f == "shader.fragment"; });
    if (free) {
        s.free.push_back("shader.vertex");
        s.free.push_back("shader.fragment");
    }
}

DraftStep new_step(const Scene& now, const std::string& title) {
    DraftStep s;
    s.title = title;
    s.state = now;
    return s;
}

}  // namespace

bool may_be_free(const ParamDesc& p) { return p.path != "tutor" && p.path != "model.name"; }

bool Authoring::is_free(const DraftStep& s, const ParamDesc& p, int component) {
    for (const std::string& f : s.free)
        if (f == p.path || f == component_path(p, component)) return true;
    return false;
}

bool Authoring::shader_free(const DraftStep& s) {
    const ParamDesc* v = find_param("shader.vertex");
    const ParamDesc* f = find_param("shader.fragment");
    return v && f && is_free(s, *v, 0) && is_free(s, *f, 0);
}

const DraftStep* Authoring::selected_step() const {
    const int i = draft_.selected;
    return i >= 0 && i < static_cast<int>(draft_.steps.size()) ? &draft_.steps[static_cast<size_t>(i)] : nullptr;
}

DraftStep* Authoring::step_at_selected() { return const_cast<DraftStep*>(selected_step()); }

void Authoring::select(int i) {
    const int n = static_cast<int>(draft_.steps.size());
    draft_.selected = n == 0 ? 0 : std::clamp(i, 0, n - 1);
}

void Authoring::commit(const LessonDraft& before, std::string label, Editor& ed) {
    if (before == draft_) return;  // nothing changed: no step
    if (!undo_.empty() && undo_.back().after == before && undo_.back().editor_position == ed.position()) {
        Change& last = undo_.back();
        if (typing_ && last.label == label) {  // one more key of the same typing
            last.after = draft_;
            return;
        }
        if (last.before == draft_) {  // taken straight back (a click, then a double-click): no step
            undo_.pop_back();
            return;
        }
    }
    undo_.push_back({before, draft_, std::move(label), ed.position(), ed.last_id()});
    if (undo_.size() > kHistoryLimit) undo_.erase(undo_.begin());
    redo_.clear();
    ed.clear_redo();  // one history: what either would redo came before this change
}

void Authoring::add_step(const Scene& now, Editor& ed) {
    const LessonDraft before = draft_;
    const size_t at = draft_.steps.empty() ? 0 : static_cast<size_t>(draft_.selected) + 1;
    draft_.steps.insert(draft_.steps.begin() + static_cast<long>(at), new_step(now, "Step " + std::to_string(at + 1)));
    draft_.selected = static_cast<int>(at);
    commit(before, "add step " + std::to_string(at + 1), ed);
}

void Authoring::add_exercise(const Scene& now, Editor& ed) {
    const LessonDraft before = draft_;
    const size_t at = draft_.steps.empty() ? 0 : static_cast<size_t>(draft_.selected) + 1;
    DraftStep s = new_step(now, "Exercise " + std::to_string(at + 1));
    s.target = now;  // until Set target here
    draft_.steps.insert(draft_.steps.begin() + static_cast<long>(at), std::move(s));
    draft_.selected = static_cast<int>(at);
    commit(before, "add exercise " + std::to_string(at + 1), ed);
}

bool Authoring::set_target(const Scene& now, Editor& ed) {
    DraftStep* s = step_at_selected();
    if (!s) return false;
    const LessonDraft before = draft_;
    s->target = now;
    // Every row in which start and target differ is free, as a whole (a colour, not a channel).
    for (const ParamDesc& p : param_table()) {
        if (!may_be_free(p)) continue;
        const std::string differs = first_locked_difference(
            s->state, now, [&p](const ParamDesc& q, int) { return &q != &p; });
        if (differs.empty()) continue;
        if (is_shader_row(p)) {
            free_shader(*s, true);  // the shader's text is free as a whole
            continue;
        }
        bool whole = true;
        for (int c = 0; c < param_components(p); ++c) whole = whole && is_free(*s, p, c);
        if (!whole) {
            erase_row(s->free, p);
            s->free.push_back(p.path);
        }
    }
    commit(before, "set target of step " + std::to_string(draft_.selected + 1), ed);
    return true;
}

bool Authoring::set_start(const Scene& now, Editor& ed) {
    DraftStep* s = step_at_selected();
    if (!s) return false;
    const LessonDraft before = draft_;
    s->state = now;
    commit(before, "set start of step " + std::to_string(draft_.selected + 1), ed);
    return true;
}

void Authoring::toggle_free(const ParamDesc& p, int component, Editor& ed) {
    DraftStep* s = step_at_selected();
    if (!s || !may_be_free(p)) return;
    if (is_shader_row(p)) {
        set_shader_free(!shader_free(*s), ed);
        return;
    }
    const LessonDraft before = draft_;
    const int n = param_components(p);
    const std::string one = component_path(p, component);
    const bool row_named = std::find(s->free.begin(), s->free.end(), p.path) != s->free.end();
    const bool was_free = is_free(*s, p, component);
    if (row_named && n > 1) {  // the row without this component
        erase_row(s->free, p);
        for (int c = 0; c < n; ++c)
            if (c != component) s->free.push_back(component_path(p, c));
    } else if (was_free) {
        std::erase(s->free, row_named ? p.path : one);
    } else {
        s->free.push_back(one);
        merge_rows(s->free, p);
    }
    commit(before, std::string(was_free ? "lock " : "free ") + one, ed);
}

void Authoring::set_shader_free(bool free, Editor& ed) {
    DraftStep* s = step_at_selected();
    if (!s) return;
    const LessonDraft before = draft_;
    free_shader(*s, free);
    commit(before, free ? "free the shader" : "lock the shader", ed);
}

void Authoring::set_title(const std::string& t, Editor& ed) {
    const LessonDraft before = draft_;
    draft_.title = t.substr(0, kMaxLessonLineChars);
    commit(before, "lesson title", ed);
}

void Authoring::set_step_title(const std::string& t, Editor& ed) {
    if (DraftStep* s = step_at_selected()) {
        const LessonDraft before = draft_;
        s->title = t.substr(0, kMaxLessonLineChars);
        commit(before, "title of step " + std::to_string(draft_.selected + 1), ed);
    }
}

void Authoring::set_step_text(const std::string& t, Editor& ed) {
    if (DraftStep* s = step_at_selected()) {
        const LessonDraft before = draft_;
        s->text = t.substr(0, kMaxLessonTextChars);
        commit(before, "text of step " + std::to_string(draft_.selected + 1), ed);
    }
}

void Authoring::set_hints(const std::vector<std::string>& h, Editor& ed) {
    if (DraftStep* s = step_at_selected()) {
        const LessonDraft before = draft_;
        s->hints.clear();
        for (const std::string& x : h)
            if (!x.empty() && s->hints.size() < static_cast<size_t>(kMaxLessonHints)) s->hints.push_back(x.substr(0, kMaxLessonLineChars));
        commit(before, "hints of step " + std::to_string(draft_.selected + 1), ed);
    }
}

void Authoring::set_pass(float pass, Editor& ed) {
    if (DraftStep* s = step_at_selected()) {
        const LessonDraft before = draft_;
        s->pass = std::clamp(pass, 0.0f, 255.0f);
        commit(before, "pass of step " + std::to_string(draft_.selected + 1), ed);
    }
}

void Authoring::move(int step, int by, Editor& ed) {
    const int n = static_cast<int>(draft_.steps.size()), to = step + by;
    if (step < 0 || step >= n || to < 0 || to >= n || by == 0) return;
    const LessonDraft before = draft_;
    const DraftStep s = draft_.steps[static_cast<size_t>(step)];
    draft_.steps.erase(draft_.steps.begin() + step);
    draft_.steps.insert(draft_.steps.begin() + to, s);
    draft_.selected = to;
    commit(before, "move step " + std::to_string(step + 1) + " to " + std::to_string(to + 1), ed);
}

void Authoring::duplicate(int step, Editor& ed) {
    const int n = static_cast<int>(draft_.steps.size());
    if (step < 0 || step >= n || n >= kMaxLessonSteps) return;
    const LessonDraft before = draft_;
    const DraftStep s = draft_.steps[static_cast<size_t>(step)];
    draft_.steps.insert(draft_.steps.begin() + step + 1, s);
    draft_.selected = step + 1;
    commit(before, "duplicate step " + std::to_string(step + 1), ed);
}

void Authoring::remove(int step, Editor& ed) {
    const int n = static_cast<int>(draft_.steps.size());
    if (step < 0 || step >= n) return;
    const LessonDraft before = draft_;
    draft_.steps.erase(draft_.steps.begin() + step);
    select(std::min(step, n - 2));
    commit(before, "delete step " + std::to_string(step + 1), ed);
}

bool Authoring::next_undo_is_mine(const Editor& ed) const {
    return !undo_.empty() && !ed.in_transaction() && undo_.back().editor_position == ed.position();
}

bool Authoring::next_redo_is_mine(const Editor& ed) const {
    // Only while the Editor made no step since this change was undone (a new edit ends redo).
    return !redo_.empty() && redo_.back().editor_position == ed.position() && ed.last_id() == redo_.back().editor_last;
}

bool Authoring::undo(Editor& ed) {
    if (!next_undo_is_mine(ed)) return ed.undo();
    Change c = std::move(undo_.back());
    undo_.pop_back();
    draft_ = c.before;
    c.editor_last = ed.last_id();
    redo_.push_back(std::move(c));
    return true;
}

bool Authoring::redo(Editor& ed) {
    if (!redo_.empty() && ed.last_id() != redo_.back().editor_last) redo_.clear();  // a new edit since
    if (!next_redo_is_mine(ed)) return ed.redo();
    Change c = std::move(redo_.back());
    redo_.pop_back();
    draft_ = c.after;
    undo_.push_back(std::move(c));
    return true;
}

std::string Authoring::undo_label(const Editor& ed) const {
    return next_undo_is_mine(ed) ? undo_.back().label : ed.undo_label();
}

std::string Authoring::redo_label(const Editor& ed) const {
    return next_redo_is_mine(ed) ? redo_.back().label : ed.redo_label();
}

}  // namespace gt
