// glmath.cpp: gluPerspective and gluLookAt as matrices (the GLU 1.3 specification's formulas).
#include "core/render/glmath.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace gt {

glm::dmat4 glu_perspective(double fovy_deg, double aspect, double znear, double zfar) {
    // libGLU's expressions in libGLU's order (cos / sin, not 1 / tan), so the doubles it
    // passes to glMultMatrixd are these, bit for bit.
    const double radians = fovy_deg / 2 * M_PI / 180;
    const double delta_z = zfar - znear, sine = std::sin(radians);
    glm::dmat4 m(1.0);
    if (delta_z == 0 || sine == 0 || aspect == 0) return m;  // GLU leaves the matrix alone
    const double cotangent = std::cos(radians) / sine;
    m[0][0] = cotangent / aspect;
    m[1][1] = cotangent;
    m[2][2] = -(zfar + znear) / delta_z;
    m[2][3] = -1;
    m[3][2] = -2 * znear * zfar / delta_z;
    m[3][3] = 0;
    return m;
}

namespace {

// libGLU's helpers: float arithmetic, sqrt in double, a zero vector left alone.
void glu_normalize(float v[3]) {
    const float r = static_cast<float>(std::sqrt(static_cast<double>(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])));
    if (r == 0.0f) return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

void glu_cross(const float a[3], const float b[3], float out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

glm::mat4 glu_look_at_rotation(double ex, double ey, double ez, double cx, double cy, double cz,
                               double ux, double uy, double uz) {
    float forward[3] = {static_cast<float>(cx - ex), static_cast<float>(cy - ey), static_cast<float>(cz - ez)};
    float up[3] = {static_cast<float>(ux), static_cast<float>(uy), static_cast<float>(uz)};
    float side[3];
    glu_normalize(forward);
    glu_cross(forward, up, side);
    glu_normalize(side);
    glu_cross(side, forward, up);
    glm::mat4 m(1.0f);
    for (int i = 0; i < 3; ++i) {
        m[i][0] = side[i];
        m[i][1] = up[i];
        m[i][2] = -forward[i];
    }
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

glm::mat4 gl_rotate(float angle_deg, float x, float y, float z) {
    glm::mat4 m(1.0f);
    const float len = std::sqrt(x * x + y * y + z * z);
    if (len == 0.0f) return m;
    if (len != 1.0f) {
        x /= len;
        y /= len;
        z /= len;
    }
    const float radians = static_cast<float>(angle_deg * M_PI / 180.0);
    const float s = std::sin(radians), c = std::cos(radians);
    const float u[3] = {x, y, z};
    // S, the cross-product matrix of u: S v = u x v.
    const float skew[3][3] = {{0, -z, y}, {z, 0, -x}, {-y, x, 0}};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            const float uu = u[row] * u[col];
            m[col][row] = uu + c * ((row == col ? 1.0f : 0.0f) - uu) + s * skew[row][col];
        }
    return m;
}

glm::mat3 gl_normal_matrix(const glm::mat4& m) {
    auto a = [&](int r, int c) { return m[c % 3][r % 3]; };
    float cof[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            cof[r][c] = a(r + 1, c + 1) * a(r + 2, c + 2) - a(r + 1, c + 2) * a(r + 2, c + 1);
    const float det = a(0, 0) * cof[0][0] + a(0, 1) * cof[0][1] + a(0, 2) * cof[0][2];
    glm::mat3 n(1.0f);
    if (det == 0.0f) return n;  // a degenerate modelview (a scale of 0): no inverse to take
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) n[c][r] = cof[r][c] / det;
    return n;
}

glm::vec4 gl_transform_point(const glm::mat4& m, const glm::vec4& p) {
    glm::vec4 out;
    for (int r = 0; r < 4; ++r) out[r] = m[0][r] * p.x + m[1][r] * p.y + m[2][r] * p.z + m[3][r] * p.w;
    return out;
}

}  // namespace gt
