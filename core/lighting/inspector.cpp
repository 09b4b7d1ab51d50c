// inspector.cpp: a ray through the pixel, the nearest triangle it hits, and the reference
// equation at that point and at the triangle's corners. Everything GL would use comes from
// tracing the command list the screen view executes, never from the Scene directly.
#include "core/lighting/inspector.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "core/render/execute.h"
#include "core/render/render.h"

namespace gt {

namespace {

glm::vec3 vertex(const Mesh& m, uint32_t i) {
    return {m.positions[i * 3], m.positions[i * 3 + 1], m.positions[i * 3 + 2]};
}
glm::vec3 normal(const Mesh& m, uint32_t i) {
    return {m.normals[i * 3], m.normals[i * 3 + 1], m.normals[i * 3 + 2]};
}

// Möller–Trumbore; returns t and the barycentric weights of (v1, v2).
bool intersect(const glm::vec3& o, const glm::vec3& d, const glm::vec3& v0, const glm::vec3& v1,
               const glm::vec3& v2, float& t, float& u, float& v) {
    const glm::vec3 e1 = v1 - v0, e2 = v2 - v0;
    const glm::vec3 p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) return false;
    const float inv = 1.0f / det;
    const glm::vec3 s = o - v0;
    u = glm::dot(s, p) * inv;
    if (u < 0 || u > 1) return false;
    const glm::vec3 q = glm::cross(s, e1);
    v = glm::dot(d, q) * inv;
    if (v < 0 || u + v > 1) return false;
    t = glm::dot(e2, q) * inv;
    return t > 0;
}

}  // namespace

std::optional<Inspection> inspect_pixel(const Scene& s, const Mesh& mesh, float x, float y,
                                        int width, int height) {
    // The very command list the screen view executes for this viewport, traced as GL runs it:
    // lights where each glLightfv put them, the materials, and the matrices at draw_model().
    const TracedGlState gl = trace_gl_state(screen_calls(s, {0, 0, width, height}));
    const glm::mat4& modelview = gl.modelview;
    const glm::mat4& proj = gl.projection;
    const glm::mat4 inv = glm::inverse(proj * modelview);
    const float nx = 2 * x / width - 1, ny = 1 - 2 * y / height;
    glm::vec4 a = inv * glm::vec4(nx, ny, -1, 1), b = inv * glm::vec4(nx, ny, 1, 1);
    const glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::vec3(b) / b.w - origin;

    float best = std::numeric_limits<float>::infinity(), bu = 0, bv = 0;
    int hit = -1;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        float tt, u, v;
        if (intersect(origin, dir, vertex(mesh, mesh.indices[t * 3]), vertex(mesh, mesh.indices[t * 3 + 1]),
                      vertex(mesh, mesh.indices[t * 3 + 2]), tt, u, v) &&
            tt < best) {
            best = tt;
            bu = u;
            bv = v;
            hit = static_cast<int>(t);
        }
    }
    if (hit < 0) return std::nullopt;

    // Which pipeline drew this pixel: the split view's left half is fixed function.
    const bool per_pixel = s.shading == Shading::Phong ||
                           (s.shading == Shading::Split && static_cast<int>(x) >= width / 2);

    // Which material the triangle is drawn with: the list's glMaterialfv, except that
    // lightposition's display list sets each OBJ group's own (GL_FRONT_AND_BACK, as given). A
    // group without one keeps what was current, which for the split's second draw is what the
    // first draw's groups left.
    Material front = gl.front, back = gl.back;
    if (s.tutor == Tutor::LightPosition) {
        const int draws = s.shading == Shading::Split && per_pixel ? 2 : 1;
        bool found = false;
        for (int d = 0; d < draws && !found; ++d)
            for (const MeshGroup& g : mesh.groups) {
                if (g.material) front = back = *g.material;
                if (d + 1 == draws && hit * 3u >= g.first_index && hit * 3u < g.first_index + g.index_count) {
                    found = true;
                    break;
                }
            }
    }

    Inspection r;
    r.triangle = hit;
    r.barycentric = {1 - bu - bv, bu, bv};
    const uint32_t idx[3] = {mesh.indices[hit * 3], mesh.indices[hit * 3 + 1], mesh.indices[hit * 3 + 2]};
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(modelview)));
    auto eye_n = [&](const glm::vec3& n) {
        glm::vec3 e = normal_matrix * n;
        return gl.normalize && glm::length(e) > 0 ? glm::normalize(e) : e;
    };
    glm::vec3 obj_p(0), obj_n(0);
    for (int k = 0; k < 3; ++k) {
        obj_p += r.barycentric[k] * vertex(mesh, idx[k]);
        obj_n += r.barycentric[k] * normal(mesh, idx[k]);
    }
    r.object_point = obj_p;
    r.eye_point = glm::vec3(modelview * glm::vec4(obj_p, 1));
    // Facing as GL decides it: the winding of the triangle in window coordinates.
    glm::vec2 w[3];
    for (int k = 0; k < 3; ++k) {
        glm::vec4 c = proj * modelview * glm::vec4(vertex(mesh, idx[k]), 1);
        w[k] = glm::vec2(c) / c.w;
    }
    const float area = (w[1].x - w[0].x) * (w[2].y - w[0].y) - (w[2].x - w[0].x) * (w[1].y - w[0].y);
    r.front_facing = area > 0;
    const auto& lights = gl.lights;
    // Per-pixel: the interpolated normal, renormalized as the Phong shader does.
    r.eye_normal = eye_n(glm::length(obj_n) > 0 ? glm::normalize(obj_n) : obj_n);
    const glm::vec3 phong_n = glm::length(r.eye_normal) > 0 ? glm::normalize(r.eye_normal) : r.eye_normal;
    r.at_point = evaluate_lighting(lights, front, back, gl.light_model, r.eye_point,
                                   per_pixel ? phong_n : r.eye_normal, r.front_facing);
    glm::vec4 corner[3];
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 pe = glm::vec3(modelview * glm::vec4(vertex(mesh, idx[k]), 1));
        corner[k] = evaluate_lighting(lights, front, back, gl.light_model, pe, eye_n(normal(mesh, idx[k])),
                                      r.front_facing)
                        .color;
        r.gouraud += r.barycentric[k] * corner[k];
    }
    r.flat = corner[2];
    if (per_pixel)
        r.expected = r.at_point.color;
    else
        r.expected = gl.shade_model == ShadeModel::Flat ? r.flat : r.gouraud;
    return r;
}

}  // namespace gt
