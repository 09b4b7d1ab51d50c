// edit.h: small helpers the panels share around gt::Editor (core/state/editor.h), the one path every
// edit takes: it clamps through the parameter table and keeps the undo history (one drag, one
// step). The panels only ever read the Scene; they change it through an Editor.
#pragma once

#include "core/state/editor.h"
#include "core/state/params.h"
#include "core/state/scene.h"

namespace gt::ui {

// The current value of one component, whatever the parameter's kind (Bool: 0 or 1).
float param_value(const Scene& s, const ParamDesc& p, int component);

// A colour parameter: four components in [0, 1] (light and material colours, clear colour).
bool is_colour(const ParamDesc& p);

}  // namespace gt::ui
