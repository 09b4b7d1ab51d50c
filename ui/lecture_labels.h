// lecture_labels.h: the words the lecture's menus and panel show for its choices (polygon mode,
// shading, where the light moves and the code that makes it so, what a built-in's tessellation
// number means). Text only: no ImGui, no state.
#pragma once

#include <string>

#include "core/state/scene.h"

namespace gt::ui {

const char* polygon_label(PolygonMode m);
const char* shading_label(Shading s);
const char* space_label(LightSpace s);
const char* space_code(LightSpace s);               // the code that places the light so
const char* tessellation_meaning(const std::string& model);  // "" for a model without one

}  // namespace gt::ui
