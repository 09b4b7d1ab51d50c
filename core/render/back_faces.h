// back_faces.h: when a model's back faces cannot show, so that a renderer may leave them out
// (glCullFace(GL_BACK)) and draw the same picture for less: on software GL (SwiftShader, the
// browser's WebGL without a GPU) about a third less for a large torus, whose back faces are
// otherwise set up, rasterised and depth-tested only to lose to the front ones.
//
// A closed surface wound counter-clockwise from outside, seen from outside, shows only its
// front faces: each ray from a pixel enters the solid through a front face before it can meet
// a back face. Where a back and a front face meet at a silhouette, a pixel they both cover at
// equal depth is the edge's colour on either side, since a closed surface's faces share the
// edge's vertices (and so its normals). Pure functions; the emulator (gl33.cpp) applies them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "core/models/mesh.h"

namespace gt {

// Whether the mesh is a closed surface wound counter-clockwise from outside: each edge of a
// triangle, taken by vertex index, is the reverse edge of exactly one other triangle, and the
// volume it encloses is positive. GLUT's torus is; the teapot (open at its spout and lid) and
// a mesh whose faces do not share vertices (the cube's, each face with its own normals) are not.
bool closed_surface(const Mesh& m);

// Whether, with depth testing, back faces of a closed surface whose vertices lie in `box`
// (object coordinates) cannot show under these matrices: the modelview keeps the
// surface's handedness (no mirroring glScalef), the projection is gluPerspective's or
// glOrtho's kind (counter-clockwise on screen is front), and all of the box lies between the
// near and far planes (the eye outside the surface, nothing cut open by the near plane).
bool back_faces_hidden(const Box& box, const glm::mat4& modelview, const glm::mat4& projection);

// Where back_faces_hidden holds: the triangles of indices[first, first + count) that can face
// the eye in a viewport of width x height pixels under `mvp` (projection * modelview), in their
// order. A triangle is left out when its corners turn clockwise on the screen by more than the
// rasteriser's rounding of them (to an eighth of a pixel, and then some) could undo: GL would
// cull it (glCullFace(GL_BACK)), so the picture is the same, and software GL does not shade
// the vertices only the back faces use (about half of a torus's) nor set up those triangles.
std::vector<uint32_t> facing_triangles(const Mesh& m, const std::vector<uint32_t>& indices, size_t first, size_t count,
                                       const glm::mat4& mvp, int width, int height);

// The same in two steps, for a mesh of several groups: where its vertices fall on the screen
// (once a view), then each group's triangles that can face the eye.
struct WindowPositions {
    std::vector<glm::dvec2> at;  // each vertex in window coordinates (pixels)
    bool in_front = true;        // every vertex in front of the eye (w > 0)
};
WindowPositions window_positions(const Mesh& m, const glm::mat4& mvp, int width, int height);
std::vector<uint32_t> facing_triangles(const WindowPositions& at, const std::vector<uint32_t>& indices, size_t first,
                                       size_t count);

}  // namespace gt
