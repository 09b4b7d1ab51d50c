// view_parts.h: the part of a 3D view that changes between two of its pictures.
//
// Demonstrates drawing less than a whole view: while a light or a material is dragged, the
// model's shape does not move, so the screen view changes only where the model is, and the
// world view there and where the light's marker (and its cone, its drop line) was and is. The
// rest of the view is the same pixels before and after, and need not be drawn. The parts are
// found conservatively: the model's bounding box and the overlay's changed vertices under the
// view's own matrices, a few pixels wider for wide lines, points and rounding.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "core/models/mesh.h"
#include "ui/frame/damage.h"
#include "ui/frame/view_cache.h"

namespace gt::ui {

// The pixels (top-left origin, in a framebuffer fb_h tall) that differ between the view drawn
// for `before` and the same view drawn for `now`, each with its model's box: an empty
// rectangle when none do. Unset when that is not known to be less than the whole view: the
// two differ in more than lighting and the overlay (the viewport, clear colour, line width,
// camera, the split view, the GLSL 3.30 screen view), or a point to bound is behind the eye.
std::optional<PixelRect> changed_view_part(const ViewKey& now, const Box& now_box, const ViewKey& before,
                                           const Box& before_box, int fb_h);

}  // namespace gt::ui
