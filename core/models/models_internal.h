// models_internal.h: helpers shared by the files in core/models/ (not part of core's API).
//
// MeshBuilder collects vertices and counter-clockwise triangles for the built-in models; the
// teapot lives in its own file because of its patch table.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/models/mesh.h"

namespace gt::models {

class MeshBuilder {
public:
    // Adds a vertex; the normal is normalized here so every model gets unit normals.
    uint32_t vertex(const glm::dvec3& p, const glm::dvec3& n) {
        const double len = glm::length(n);
        const glm::dvec3 u = len > 0 && std::isfinite(len) ? n / len : glm::dvec3(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
            mesh_.positions.push_back(static_cast<float>(p[k]));
            mesh_.normals.push_back(static_cast<float>(u[k]));
        }
        return static_cast<uint32_t>(mesh_.positions.size() / 3 - 1);
    }
    // Adds a triangle given counter-clockwise as seen from outside.
    void triangle(uint32_t a, uint32_t b, uint32_t c) {
        mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
    }
    uint32_t vertex_count() const { return static_cast<uint32_t>(mesh_.positions.size() / 3); }
    void reserve(size_t vertices, size_t triangles) {
        mesh_.positions.reserve(3 * vertices);
        mesh_.normals.reserve(3 * vertices);
        mesh_.indices.reserve(3 * triangles);
    }
    // The mesh with one group covering every triangle (no material of its own).
    Mesh finish() {
        MeshGroup g;
        g.index_count = static_cast<uint32_t>(mesh_.indices.size());
        mesh_.groups = {g};
        return std::move(mesh_);
    }

private:
    Mesh mesh_;
};

// Newell's teapot, spout along +x and lid up +y, not yet unitized. `per_patch` is clamped to
// 1..64 subdivisions per patch side.
Mesh make_teapot(int per_patch);

}  // namespace gt::models
