// inspector.h: "why is this pixel this colour?" For a pixel of the screen view, finds the
// model's surface point under it and evaluates every term of the lighting equation there.
#pragma once

#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/models/mesh.h"
#include "core/lighting/reference_lighting.h"
#include "core/state/scene.h"

namespace gt {

struct Inspection {
    glm::vec3 object_point{0}, eye_point{0};
    glm::vec3 eye_normal{0};      // as GL transforms it (not renormalized unless GL_NORMALIZE)
    bool front_facing = true;
    int triangle = -1;
    glm::vec3 barycentric{0};
    LightingResult at_point;      // the equation at this very point (what per-pixel Phong gives)
    glm::vec4 gouraud{0};         // the equation at the triangle's vertices, interpolated
                                  // (what fixed-function smooth shading gives)
    glm::vec4 flat{0};            // the equation at the provoking (last) vertex (GL_FLAT)
    // What the pipeline in use should put on screen: gouraud, flat or at_point.color.
    glm::vec4 expected{0};
};

// x, y: pixel coordinates in the screen view, origin top left, pixel centres at +0.5.
// Returns nothing when the ray misses the model. The lights, materials and matrices are those
// the screen view's command list for a width x height viewport leaves in GL (trace_gl_state),
// and the split view's left half counts as fixed function.
std::optional<Inspection> inspect_pixel(const Scene& s, const Mesh& mesh, float x, float y,
                                        int width, int height);

}  // namespace gt
