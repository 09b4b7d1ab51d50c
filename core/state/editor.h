// editor.h: the one path every edit takes, from a widget, a key, a preset or a file. It clamps
// through the parameter table and keeps the undo history: one drag is one step. Under a lock
// (an exercise, core/state/param_lock.h) it changes only free components, whatever the edit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/state/param_lock.h"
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

    // Sets one component through the table (clamped); returns the value stored. A locked
    // component is left as it is (its current value is returned) and refusal() says why.
    float set(const ParamDesc& p, int component, float value);
    // Sets a string parameter (model.name); refused like set() when locked.
    void set_text(const ParamDesc& p, const std::string& value);
    // Replaces the whole scene (preset, reset, file opened) as one step. Under a lock only the
    // free components are taken from `s`; the locked ones keep their values (refusal() then
    // names the first one `s` would have changed).
    void replace(const Scene& s, std::string label);

    // The lock: while set, every edit (set, set_text, replace, undo, redo) changes only the
    // components it calls free. Setting or clearing it changes nothing in the scene; to start an
    // exercise, clear the lock, replace() with the step's start, then set the step's lock.
    void set_lock(std::optional<ParamLock> lock);
    const std::optional<ParamLock>& lock() const { return lock_; }
    bool is_locked(const ParamDesc& p, int component) const { return lock_ && !lock_->is_free(p, component); }
    // Why (p, component) may not change: "lights[0].position is locked in this exercise: only
    // the material may change"; nullopt when it is free.
    std::optional<std::string> locked_reason(const ParamDesc& p, int component) const;
    // Why the last edit was refused, in whole or in part ("" when it was applied entirely). Each
    // edit resets it.
    const std::string& refusal() const { return refusal_; }

    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    bool undo();
    bool redo();
    // Label of the step undo() would revert ("drag material.front.shininess").
    std::string undo_label() const { return undo_.empty() ? "" : undo_.back().label; }
    std::string redo_label() const { return redo_.empty() ? "" : redo_.back().label; }
    size_t undo_depth() const { return undo_.size(); }
    // Where the history stands: the id of the step undo() would revert (0 with none). Ids are
    // never reused, so another history kept beside this one (a lesson being written,
    // core/lessons/authoring.h) can tell whether its own last step came after this one.
    uint64_t position() const { return undo_.empty() ? 0 : undo_.back().id; }
    // The id the newest step ever committed got (0 with none): a step newer than an id.
    uint64_t last_id() const { return next_id_ - 1; }
    // Forgets what redo() would bring back (another history's step came after).
    void clear_redo() { redo_.clear(); }
    // Forgets every step: undo stops here (a lesson's step starts afresh; undoing across it
    // would bring back the free values of the step before).
    void clear_history() {
        undo_.clear();
        redo_.clear();
    }

private:
    struct Step {
        Scene before;
        Scene after;
        std::string label;
        uint64_t id = 0;
    };
    void commit(const Scene& before, std::string label);
    // `s` with its locked components taken from the current scene; notes a refusal.
    Scene through_lock(const Scene& s);

    Scene scene_;
    Scene tx_before_;
    std::string tx_label_;
    bool open_ = false;
    size_t limit_;
    std::optional<ParamLock> lock_;
    std::string refusal_;
    std::vector<Step> undo_, redo_;
    uint64_t next_id_ = 1;
};

}  // namespace gt
