// editor.cpp: edits with undo and redo, through the lock when there is one.
#include "core/state/editor.h"

namespace gt {

namespace {

// What set() reports for a component it leaves alone.
float current_value(const Scene& s, const ParamDesc& p, int component) {
    switch (p.kind) {
    case ParamKind::Float: return p.floats_of(s)[component];
    case ParamKind::Bool: return *p.flag(const_cast<Scene&>(s)) ? 1.0f : 0.0f;
    case ParamKind::Int:
    case ParamKind::Choice: return static_cast<float>(p.get_int(s));
    case ParamKind::String: break;
    }
    return 0;
}

}  // namespace

Editor::Editor(Scene s, size_t history_limit) : scene_(std::move(s)), limit_(history_limit) {}

void Editor::begin(std::string label) {
    if (open_) return;
    open_ = true;
    tx_before_ = scene_;
    tx_label_ = std::move(label);
}

void Editor::end() {
    if (!open_) return;
    open_ = false;
    commit(tx_before_, std::move(tx_label_));
}

void Editor::commit(const Scene& before, std::string label) {
    if (before == scene_) return;  // a click that changed nothing is no step
    undo_.push_back({before, scene_, std::move(label), next_id_++});
    if (undo_.size() > limit_) undo_.erase(undo_.begin());
    redo_.clear();
}

void Editor::set_lock(std::optional<ParamLock> lock) { lock_ = std::move(lock); }

std::optional<std::string> Editor::locked_reason(const ParamDesc& p, int component) const {
    if (!is_locked(p, component)) return std::nullopt;
    const std::string name = param_components(p) > 1 ? p.path + "[" + std::to_string(component) + "]" : p.path;
    return name + " is " + (lock_->reason.empty() ? std::string("locked") : lock_->reason);
}

Scene Editor::through_lock(const Scene& s) {
    if (!lock_) return s;
    const std::string locked = first_locked_difference(scene_, s, lock_->may_change);
    if (!locked.empty()) {
        const ParamDesc* p = find_param(locked);
        int c = 0;
        if (!p) {  // "path[i]"
            const auto b = locked.rfind('[');
            p = find_param(locked.substr(0, b));
            c = std::stoi(locked.substr(b + 1));
        }
        refusal_ = p ? locked_reason(*p, c).value_or(locked) : locked;
    }
    return merge_free(scene_, s, lock_->may_change);
}

float Editor::set(const ParamDesc& p, int component, float value) {
    refusal_.clear();
    if (auto why = locked_reason(p, component)) {
        refusal_ = *why;
        return current_value(scene_, p, component);
    }
    const Scene before = scene_;
    const float stored = set_param(scene_, p, component, value);
    if (!open_) commit(before, "set " + p.path);
    return stored;
}

void Editor::set_text(const ParamDesc& p, const std::string& value) {
    refusal_.clear();
    if (p.kind != ParamKind::String) return;
    if (auto why = locked_reason(p, 0)) {
        refusal_ = *why;
        return;
    }
    const Scene before = scene_;
    *p.text(scene_) = value;
    if (!open_) commit(before, "set " + p.path);
}

void Editor::replace(const Scene& s, std::string label) {
    refusal_.clear();
    const Scene before = open_ ? tx_before_ : scene_;
    open_ = false;
    scene_ = through_lock(s);
    commit(before, std::move(label));
}

bool Editor::undo() {
    if (open_) end();
    refusal_.clear();
    if (undo_.empty()) return false;
    Step st = std::move(undo_.back());
    undo_.pop_back();
    scene_ = through_lock(st.before);
    redo_.push_back(std::move(st));
    return true;
}

bool Editor::redo() {
    if (open_) end();
    refusal_.clear();
    if (redo_.empty()) return false;
    Step st = std::move(redo_.back());
    redo_.pop_back();
    scene_ = through_lock(st.after);
    undo_.push_back(std::move(st));
    return true;
}

}  // namespace gt
