// editor.cpp: edits with undo and redo.
#include "core/state/editor.h"

namespace gt {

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
    undo_.push_back({before, scene_, std::move(label)});
    if (undo_.size() > limit_) undo_.erase(undo_.begin());
    redo_.clear();
}

float Editor::set(const ParamDesc& p, int component, float value) {
    const Scene before = scene_;
    const float stored = set_param(scene_, p, component, value);
    if (!open_) commit(before, "set " + p.path);
    return stored;
}

void Editor::set_text(const ParamDesc& p, const std::string& value) {
    if (p.kind != ParamKind::String) return;
    const Scene before = scene_;
    *p.text(scene_) = value;
    if (!open_) commit(before, "set " + p.path);
}

void Editor::replace(const Scene& s, std::string label) {
    const Scene before = open_ ? tx_before_ : scene_;
    open_ = false;
    scene_ = s;
    commit(before, std::move(label));
}

bool Editor::undo() {
    if (open_) end();
    if (undo_.empty()) return false;
    Step st = std::move(undo_.back());
    undo_.pop_back();
    scene_ = st.before;
    redo_.push_back(std::move(st));
    return true;
}

bool Editor::redo() {
    if (open_) end();
    if (redo_.empty()) return false;
    Step st = std::move(redo_.back());
    redo_.pop_back();
    scene_ = st.after;
    undo_.push_back(std::move(st));
    return true;
}

}  // namespace gt
