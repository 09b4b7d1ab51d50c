// param_lock.h: which numbers of a scene may change, as a predicate over the parameter table's
// (row, component) pairs. An exercise locks everything but its free parameters; the Editor
// (core/state/editor.h) refuses edits of locked components, and grading copies only the free
// components of an answer over the step's start (core/lessons/lesson.h). No GL, no UI.
#pragma once

#include <functional>
#include <string>

#include "core/state/params.h"
#include "core/state/scene.h"

namespace gt {

// component: 0..count-1 for Float rows; 0 for every other kind (Bool, Int, Choice, String).
using MayChange = std::function<bool(const ParamDesc& p, int component)>;

struct ParamLock {
    MayChange may_change;  // true: this component is free
    // Why the others are locked, for the student: "locked in this exercise: only the material
    // may change".
    std::string reason;

    bool is_free(const ParamDesc& p, int component) const { return !may_change || may_change(p, component); }
};

// The components a row has: count for Float, 1 otherwise.
int param_components(const ParamDesc& p);

// `base` with every component that `may_change` allows taken from `from`; the rest stay as in
// `base`. Covers every field of a Scene (each is a row of the parameter table).
Scene merge_free(const Scene& base, const Scene& from, const MayChange& may_change);

// The first (row, component) where a and b differ and may_change refuses, as "path" or
// "path[i]"; empty when every difference is free.
std::string first_locked_difference(const Scene& a, const Scene& b, const MayChange& may_change);

}  // namespace gt
