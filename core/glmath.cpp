// glmath.cpp: gluPerspective and gluLookAt as matrices (the GLU 1.3 specification's formulas).
#include "glmath.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace gt {

glm::dmat4 glu_perspective(double fovy_deg, double aspect, double znear, double zfar) {
    const double f = 1.0 / std::tan(fovy_deg * M_PI / 360.0);
    glm::dmat4 m(0.0);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][2] = (zfar + znear) / (znear - zfar);
    m[2][3] = -1.0;
    m[3][2] = 2.0 * zfar * znear / (znear - zfar);
    return m;
}

glm::dmat4 glu_look_at(double ex, double ey, double ez, double cx, double cy, double cz,
                       double ux, double uy, double uz) {
    const glm::dvec3 eye(ex, ey, ez);
    glm::dvec3 f = glm::dvec3(cx, cy, cz) - eye;
    // GLU would divide by zero here; the tutor must never show NaN, so look down -z.
    f = glm::length(f) > 0 ? glm::normalize(f) : glm::dvec3(0, 0, -1);
    glm::dvec3 up(ux, uy, uz);
    glm::dvec3 s = glm::cross(f, up);
    if (glm::length(s) > 0) s = glm::normalize(s);
    const glm::dvec3 u = glm::cross(s, f);
    glm::dmat4 m(1.0);
    m[0][0] = s.x; m[1][0] = s.y; m[2][0] = s.z;
    m[0][1] = u.x; m[1][1] = u.y; m[2][1] = u.z;
    m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
    // followed by glTranslated(-eye)
    m[3][0] = -glm::dot(s, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = glm::dot(f, eye);
    return m;
}

}  // namespace gt
