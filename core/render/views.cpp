// views.cpp: see views.h.
#include "core/render/views.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "core/models/mesh.h"
#include "core/render/execute.h"
#include "core/render/glmath.h"
#include "core/lighting/reference_lighting.h"

namespace gt {

glm::mat4 WorldCamera::view() const {
    const float y = glm::radians(yaw), p = glm::radians(pitch);
    const glm::vec3 eye(distance * std::cos(p) * std::sin(y), distance * std::sin(p),
                        distance * std::cos(p) * std::cos(y));
    return glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
}

glm::mat4 WorldCamera::projection(float aspect) const {
    return glm::perspective(glm::radians(45.0f), aspect, 0.1f, 100.0f);
}

glm::mat4 view_matrix(const Camera& c) {
    return glm::mat4(glu_look_at(c.eye[0], c.eye[1], c.eye[2], c.center[0], c.center[1],
                                 c.center[2], c.up[0], c.up[1], c.up[2]));
}

glm::mat4 projection_matrix(const Camera& c, float aspect) {
    return glm::mat4(glu_perspective(c.fovy, aspect, c.znear, c.zfar));
}

glm::mat4 model_rotation_matrix(const Scene& s) {
    // glRotatef about x, then y, then z: M = Rx * Ry * Rz.
    glm::mat4 m(1.0f);
    m = glm::rotate(m, glm::radians(s.rotation[0]), glm::vec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(s.rotation[1]), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(s.rotation[2]), glm::vec3(0, 0, 1));
    return m;
}

glm::mat4 model_matrix(const Scene& s) {
    return model_rotation_matrix(s) *
           glm::scale(glm::mat4(1.0f), glm::vec3(s.model_scale[0], s.model_scale[1], s.model_scale[2]));
}

int world_view_tessellation(const Scene& s, const Viewport& vp, const WorldCamera& cam) {
    const int n = s.model.tessellation;
    const bool torus = s.model.name == "torus";
    if (!torus && !is_own_tessellation(s.model.name)) return n;
    // The built-in models are unitized into [-1, 1]^3 about the origin, their largest half-size
    // 1 (GLUT's torus is not, but its outer radius is 1 too), times glScalef's largest factor:
    // that half-size on screen, in pixels, at the world camera's distance, through the world
    // view's own projection (its [1][1]: 1 / tan(fovy/2)).
    const float scale = std::max({std::abs(s.model_scale[0]), std::abs(s.model_scale[1]), std::abs(s.model_scale[2])});
    const float distance = std::max(cam.distance, 1e-3f);
    const float pixels = scale * cam.projection(1.0f)[1][1] / distance * 0.5f * static_cast<float>(vp.height);
    if (torus) {
        // GLUT's torus: as many sides as keep its outline within half a pixel of the
        // circle (a ring of m sides and of radius R pixels strays R (1 - cos(pi / m)) pixels
        // from it). A coarse torus the student asked for is drawn as it is.
        constexpr float kStray = 0.5f, kPi = 3.14159265f;
        if (!(pixels > kStray)) return std::min(n, 3);
        const float sides = std::ceil(kPi / std::acos(1.0f - kStray / pixels));
        return sides >= static_cast<float>(n) ? n : std::max(static_cast<int>(sides), std::min(n, 3));
    }
    constexpr float kFull = 128;  // the half-size in pixels from which the scene's own is drawn
    if (!(pixels < kFull)) return n;
    return std::clamp(static_cast<int>(std::ceil(static_cast<float>(n) * pixels / kFull)), std::min(n, 4), n);
}

namespace {
glm::vec3 marker_position(const glm::vec4& world) {
    if (world.w != 0) return glm::vec3(world) / world.w;
    const glm::vec3 d(world);
    return (glm::length(d) > 0 ? glm::normalize(d) : glm::vec3(0, 0, 1)) * 3.0f;
}
}  // namespace

glm::vec3 light_marker_position(const Scene& s, int light) {
    const glm::vec4 eye = eye_lights(s)[static_cast<size_t>(light)].position;
    return marker_position(glm::inverse(view_matrix(s.camera)) * eye);
}

glm::vec3 light_marker_colour(const Light& l) {
    const glm::vec3 d(l.diffuse[0], l.diffuse[1], l.diffuse[2]);
    const float m = std::max({d.r, d.g, d.b});
    if (m <= 0.001f) return glm::vec3(0.6f);
    return d * (std::max(m, 0.7f) / m);
}

std::vector<GlCall> screen_calls(const Scene& s, const Viewport& vp) {
    LowerOptions lo;
    lo.aspect = static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1));
    lo.viewport_x = vp.x;
    lo.viewport_y = vp.y;
    lo.viewport_width = vp.width;
    lo.viewport_height = vp.height;
    return lower(s, lo);
}

namespace {

using Kind = OverlayBatch::Kind;

OverlayBatch& batch(std::vector<OverlayBatch>& out, Kind kind, glm::vec3 colour, float point_size = 1,
                    bool depth_write = true) {
    out.push_back(OverlayBatch{kind, colour, point_size, depth_write, {}});
    return out.back();
}

void add_line(OverlayBatch& b, const glm::vec3& p, const glm::vec3& q) {
    b.vertices.push_back(p);
    b.vertices.push_back(q);
}

void add_axes(std::vector<OverlayBatch>& out) {
    add_line(batch(out, Kind::Lines, {0.9f, 0.3f, 0.3f}), {0, 0, 0}, {1.5f, 0, 0});
    add_line(batch(out, Kind::Lines, {0.3f, 0.9f, 0.3f}), {0, 0, 0}, {0, 1.5f, 0});
    add_line(batch(out, Kind::Lines, {0.3f, 0.5f, 1.0f}), {0, 0, 0}, {0, 0, 1.5f});
}

// The eye as a point, and the frustum as the NDC cube mapped back to the world.
void add_eye_and_frustum(std::vector<OverlayBatch>& out, const Scene& s, float aspect) {
    const glm::mat4 eye_to_world = glm::inverse(view_matrix(s.camera));
    const Camera& cam = s.camera;
    const glm::vec3 eye(cam.eye[0], cam.eye[1], cam.eye[2]);
    const float focus = glm::length(glm::vec3(cam.center[0], cam.center[1], cam.center[2]) - eye);
    const float t = std::tan(glm::radians(cam.fovy) * 0.5f);
    // Corners of the frustum's cross-section at eye-space depth d, in world coordinates.
    auto section = [&](float d, glm::vec3 c[4]) {
        for (int i = 0; i < 4; ++i) {
            const float sx = (i == 1 || i == 2) ? 1.0f : -1.0f, sy = i >= 2 ? 1.0f : -1.0f;
            c[i] = glm::vec3(eye_to_world * glm::vec4(sx * d * t * aspect, sy * d * t, -d, 1));
        }
    };
    auto loop = [&](const glm::vec3 c[4], glm::vec3 colour) {
        batch(out, Kind::LineLoop, colour).vertices.assign(c, c + 4);
    };
    glm::vec3 near_c[4], mid_c[4], far_c[4];
    section(cam.znear, near_c);
    const float mid = std::clamp(focus, cam.znear, cam.zfar);
    section(mid, mid_c);
    section(cam.zfar, far_c);
    // Bright up to the point looked at; the rest of the way to the far plane dimmed, so the
    // far plane (8 units away by default) does not swamp the picture.
    const glm::vec3 bright(1.0f, 0.85f, 0.3f), dim(0.45f, 0.4f, 0.2f);
    loop(near_c, bright);
    loop(mid_c, bright);
    OverlayBatch& rays = batch(out, Kind::Lines, bright);
    for (int i = 0; i < 4; ++i) add_line(rays, eye, mid_c[i]);
    loop(far_c, dim);
    OverlayBatch& beyond = batch(out, Kind::Lines, dim);
    for (int i = 0; i < 4; ++i) add_line(beyond, mid_c[i], far_c[i]);
    // The viewing direction.
    add_line(batch(out, Kind::Lines, bright), eye, eye + glm::vec3(eye_to_world * glm::vec4(0, 0, -mid, 0)));
    batch(out, Kind::Points, glm::vec3(1.0f), 9).vertices.push_back(eye);
}

void add_lights(std::vector<OverlayBatch>& out, const Scene& s) {
    // Where the screen view's command list puts each light (in eye space), taken back to the
    // world: the markers cannot disagree with the lighting, whatever the light space.
    const glm::mat4 eye_to_world = glm::inverse(view_matrix(s.camera));
    const auto eye = eye_lights(s);
    for (int i = 0; i < kMaxLights; ++i) {
        const Light& l = s.lights[i];
        if (!l.enabled) continue;
        const glm::vec4 p = eye_to_world * eye[static_cast<size_t>(i)].position;
        const glm::vec3 dir = glm::mat3(eye_to_world) * eye[static_cast<size_t>(i)].spot_direction;
        const glm::vec3 colour = light_marker_colour(l);
        const glm::vec3 pos = marker_position(p);
        if (p.w == 0) {
            // A directional light: a line from far away toward the origin.
            add_line(batch(out, Kind::Lines, colour), pos, glm::vec3(0));
            batch(out, Kind::Points, colour, 7).vertices.push_back(pos);
            continue;
        }
        // Points are of odd sizes: fixed function centres an even-sized point on a pixel
        // corner that OpenGL 3 and WebGL round the other way, a row or column apart.
        // A drop line to the floor (y = 0) helps place the light in depth; the marker on top,
        // over a dark rim (so a pale light reads on the pale model) that leaves the depth
        // buffer alone: the marker itself, at the same depth, must still pass.
        add_line(batch(out, Kind::Lines, {0.6f, 0.6f, 0.3f}), pos, glm::vec3(pos.x, 0, pos.z));
        batch(out, Kind::Points, glm::vec3(0.05f), 13, false).vertices.push_back(pos);
        batch(out, Kind::Points, colour, 11).vertices.push_back(pos);
        if (l.is_spot() && glm::length(dir) > 0) {
            // The spot cone: a ring at distance 1.5 along the direction, at the cutoff angle.
            const glm::vec3 d = glm::normalize(dir);
            const glm::vec3 a =
                glm::normalize(glm::cross(d, std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
            const glm::vec3 b = glm::cross(d, a);
            const float len = 1.5f, r = len * std::tan(glm::radians(std::min(l.spot_cutoff, 89.0f)));
            const glm::vec3 cone(1.0f, 0.9f, 0.4f);
            OverlayBatch& spokes = batch(out, Kind::Lines, cone);
            for (int k = 0; k < 8; ++k) {
                const float t = k * 0.785398f;
                add_line(spokes, pos, pos + d * len + (a * std::cos(t) + b * std::sin(t)) * r);
            }
            OverlayBatch& ring = batch(out, Kind::LineLoop, cone);
            for (int k = 0; k < 32; ++k) {
                const float t = k * 0.19635f;
                ring.vertices.push_back(pos + d * len + (a * std::cos(t) + b * std::sin(t)) * r);
            }
        }
    }
}

}  // namespace

std::vector<OverlayBatch> world_overlay(const Scene& s, float screen_aspect) {
    std::vector<OverlayBatch> out;
    add_axes(out);
    add_eye_and_frustum(out, s, screen_aspect);
    add_lights(out, s);
    return out;
}

}  // namespace gt
