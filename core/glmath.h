// glmath.h: the matrices gluPerspective and gluLookAt build, computed as GLU computes them,
// so core needs no libGLU (which would pull libOpenGL into the OSMesa executable).
#pragma once

#include <glm/mat4x4.hpp>

namespace gt {

// Column-major, as glMultMatrixd takes it.
glm::dmat4 glu_perspective(double fovy_deg, double aspect, double znear, double zfar);
glm::dmat4 glu_look_at(double ex, double ey, double ez, double cx, double cy, double cz,
                       double ux, double uy, double uz);

}  // namespace gt
