// back_faces.cpp: see back_faces.h.
#include "core/render/back_faces.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace gt {

bool closed_surface(const Mesh& m) {
    const std::vector<uint32_t>& ix = m.indices;
    const size_t vertices = m.positions.size() / 3;
    if (ix.empty() || ix.size() % 3 != 0) return false;
    // Each vertex's outgoing edges (to the next vertex of each of its triangles), in one array.
    std::vector<uint32_t> first(vertices + 1, 0), to(ix.size());
    for (size_t t = 0; t < ix.size(); ++t) {
        if (ix[t] >= vertices) return false;
        ++first[ix[t] + 1];
    }
    for (size_t v = 0; v < vertices; ++v) first[v + 1] += first[v];
    std::vector<uint32_t> filled(first.begin(), first.end() - 1);
    for (size_t t = 0; t < ix.size(); t += 3)
        for (size_t k = 0; k < 3; ++k) to[filled[ix[t + k]]++] = ix[t + (k + 1) % 3];
    const auto has_edge = [&](uint32_t a, uint32_t b) {
        for (uint32_t e = first[a]; e < first[a + 1]; ++e)
            if (to[e] == b) return true;
        return false;
    };
    for (uint32_t a = 0; a < vertices; ++a)
        for (uint32_t e = first[a]; e < first[a + 1]; ++e) {
            for (uint32_t f = first[a]; f < e; ++f)
                if (to[f] == to[e]) return false;  // the same edge twice the same way
            if (!has_edge(to[e], a)) return false;  // an open edge
        }
    // Six times the enclosed volume, from the origin's tetrahedra: positive when the faces are
    // counter-clockwise seen from outside.
    double volume = 0;
    const auto at = [&](uint32_t i) {
        const size_t p = size_t{i} * 3;
        return glm::dvec3(m.positions[p], m.positions[p + 1], m.positions[p + 2]);
    };
    for (size_t t = 0; t < ix.size(); t += 3) volume += glm::dot(at(ix[t]), glm::cross(at(ix[t + 1]), at(ix[t + 2])));
    return volume > 0;
}

bool back_faces_hidden(const Box& box, const glm::mat4& modelview, const glm::mat4& projection) {
    if (box.empty() || !(glm::determinant(glm::mat3(modelview)) > 0)) return false;  // mirrored: front faces turn clockwise
    const glm::mat4& p = projection;  // p[column][row]
    // x and y scaled by positive factors without rotating them, z turned to face the eye:
    // gluPerspective, glFrustum and glOrtho, under which counter-clockwise on screen is front.
    const bool axes = p[0][0] > 0 && p[1][1] > 0 && p[2][2] < 0 && p[0][1] == 0 && p[0][2] == 0 && p[0][3] == 0 &&
                      p[1][0] == 0 && p[1][2] == 0 && p[1][3] == 0;
    const bool perspective = p[2][3] == -1 && p[3][3] == 0;
    const bool ortho = p[2][3] == 0 && p[3][3] == 1 && p[2][0] == 0 && p[2][1] == 0;
    if (!axes || !(perspective || ortho)) return false;
    const glm::mat4 m = projection * modelview;
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 c =
            m * glm::vec4(i & 1 ? box.hi.x : box.lo.x, i & 2 ? box.hi.y : box.lo.y, i & 4 ? box.hi.z : box.lo.z, 1);
        if (!(c.w > 0 && -c.w < c.z && c.z < c.w)) return false;  // behind the eye, or cut by the near or far plane
    }
    return true;
}

WindowPositions window_positions(const Mesh& m, const glm::mat4& mvp, int width, int height) {
    const glm::dmat4 mat(mvp);
    const size_t vertices = m.positions.size() / 3;
    WindowPositions w;
    w.at.resize(vertices);
    for (size_t v = 0; v < vertices; ++v) {
        const glm::dvec4 c = mat * glm::dvec4(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2], 1.0);
        w.in_front = w.in_front && c.w > 0;
        w.at[v] = {(c.x / c.w + 1) * 0.5 * width, (c.y / c.w + 1) * 0.5 * height};  // GL's viewport transform
    }
    return w;
}

std::vector<uint32_t> facing_triangles(const WindowPositions& w, const std::vector<uint32_t>& indices, size_t first,
                                       size_t count) {
    const size_t vertices = w.at.size();
    std::vector<uint32_t> kept;
    kept.reserve(count);
    for (size_t t = first; t + 2 < first + count; t += 3) {
        const uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        if (!w.in_front || a >= vertices || b >= vertices || c >= vertices) {
            kept.insert(kept.end(), {a, b, c});
            continue;
        }
        const glm::dvec2 ab = w.at[b] - w.at[a], ac = w.at[c] - w.at[a];
        const double twice_area = ab.x * ac.y - ab.y * ac.x;  // > 0: counter-clockwise, a front face
        // Moving each corner by up to an eighth of a pixel in x and y moves a side by up to
        // sqrt(2)/4 of a pixel, and twice the area by less than 3/8 of the two sides' lengths and
        // 1/8 more; a little more for the GPU's own rounding of the transform.
        const double slack = 0.375 * (std::hypot(ab.x, ab.y) + std::hypot(ac.x, ac.y)) + 0.13;
        if (twice_area > -slack) kept.insert(kept.end(), {a, b, c});
    }
    return kept;
}

std::vector<uint32_t> facing_triangles(const Mesh& m, const std::vector<uint32_t>& indices, size_t first, size_t count,
                                       const glm::mat4& mvp, int width, int height) {
    return facing_triangles(window_positions(m, mvp, width, height), indices, first, count);
}

}  // namespace gt
