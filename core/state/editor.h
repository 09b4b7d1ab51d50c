// editor.h: the one path every edit takes, from a widget, a key, a preset or a file. It clamps
// through the parameter table and keeps the undo history: one drag is one step.
#pragma once

#include <string>
#include <vector>

#include "core/state/params.h"
#include "core/state/scene.h"

namespace gt {

class Editor {
public:
    explicit Editor(Scene s, size_t history_limit = 500);

    const Scene& scene() const { return scene_; }

    // A transaction: everything between begin() and end() is one undo step (a drag).
    // Edits outside a transaction are a step each.
    void begin(std::string label);
    void end();
    bool in_transaction() const { return open_; }

    // Sets one component through the table (clamped); returns the value stored.
    float set(const ParamDesc& p, int component, float value);
    // Sets a string parameter (model.name).
    void set_text(const ParamDesc& p, const std::string& value);
    // Replaces the whole scene (preset, reset, file opened) as one step.
    void replace(const Scene& s, std::string label);

    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    bool undo();
    bool redo();
    // Label of the step undo() would revert ("drag material.front.shininess").
    std::string undo_label() const { return undo_.empty() ? "" : undo_.back().label; }
    std::string redo_label() const { return redo_.empty() ? "" : redo_.back().label; }
    size_t undo_depth() const { return undo_.size(); }

private:
    struct Step {
        Scene before;
        Scene after;
        std::string label;
    };
    void commit(const Scene& before, std::string label);

    Scene scene_;
    Scene tx_before_;
    std::string tx_label_;
    bool open_ = false;
    size_t limit_;
    std::vector<Step> undo_, redo_;
};

}  // namespace gt
