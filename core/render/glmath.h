// glmath.h: the matrices gluPerspective and gluLookAt build, computed as GLU computes them,
// so core needs no libGLU (which would pull libOpenGL into the OSMesa executable).
#pragma once

#include <glm/mat4x4.hpp>

namespace gt {

// Column-major, as glMultMatrixd takes it. glu_perspective is libGLU's matrix bit for bit.
glm::dmat4 glu_perspective(double fovy_deg, double aspect, double znear, double zfar);
glm::dmat4 glu_look_at(double ex, double ey, double ez, double cx, double cy, double cz,
                       double ux, double uy, double uz);

// What gluLookAt really hands GL: libGLU (SGI's reference GLU, Debian's libglu1-mesa) works
// in float, loads this rotation with glMultMatrixf and then calls glTranslated(-eye). The
// executor makes the same two calls, so an exported program that calls the real gluLookAt
// draws the tutor's pixels exactly (glu_look_at above differs in the last bits).
glm::mat4 glu_look_at_rotation(double ex, double ey, double ez, double cx, double cy, double cz,
                               double ux, double uy, double uz);

// glRotatef's matrix as the GL specification writes it, R = u u^T + cos(a) (I - u u^T) + sin(a) S
// with u the unit axis, in float, the angle turned to radians in double (as Mesa does): a
// rotation about a coordinate axis has exact 0s and 1s, as in GL. An axis of length 0 gives the
// identity.
glm::mat4 gl_rotate(float angle_deg, float x, float y, float z);

// The normal matrix, the inverse transpose of the modelview's upper 3x3, as cofactors over the
// determinant: N(r, c) = cofactor(r, c) / det. (The gl33 export computes it with the same
// expressions in C, so the uniforms it sends are these.)
glm::mat3 gl_normal_matrix(const glm::mat4& modelview);

// The modelview times a point, summed in GL's order (m0 x + m4 y + m8 z + m12 w, left to right).
glm::vec4 gl_transform_point(const glm::mat4& m, const glm::vec4& p);

}  // namespace gt
