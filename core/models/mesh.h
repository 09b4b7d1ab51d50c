// mesh.h: triangle meshes as the render core draws them, and where they come from.
//
// A Mesh is plain data (no GL): positions, per-vertex normals, triangle indices and groups
// that may carry their own material (OBJ usemtl). The render core uploads it once into a
// display list; the code exporter writes the same triangles into C.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/state/scene.h"

namespace gt {

struct MeshGroup {
    uint32_t first_index = 0;  // into Mesh::indices
    uint32_t index_count = 0;  // a multiple of 3
    std::string material_name;
    std::optional<Material> material;  // set when the OBJ's MTL gave one
};

struct Mesh {
    std::vector<float> positions;  // x y z per vertex
    std::vector<float> normals;    // x y z per vertex, unit length
    std::vector<uint32_t> indices; // 3 per triangle, counter-clockwise front faces
    std::vector<MeshGroup> groups; // cover indices; at least one
    std::vector<std::string> warnings;  // e.g. "soccerball.mtl: not found, using the panel's material"

    size_t vertex_count() const { return positions.size() / 3; }
    size_t triangle_count() const { return indices.size() / 3; }
};

// A mesh's bounding box in object coordinates; empty for a mesh without vertices.
struct Box {
    glm::vec3 lo{1}, hi{0};
    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
};
Box mesh_box(const Mesh& m);

// An error loading a model: what() is one line, "FILE:LINE: problem" where a line is known.
struct ModelError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Names of the built-in models, in menu order.
const std::vector<std::string>& builtin_model_names();
bool is_builtin_model(const std::string& name);
// A built-in model whose triangles gltutor lays out itself (the teapot, the sphere, ...): not
// GLUT's torus, which is glutSolidTorus vertex for vertex and in GLUT's order (an export says
// glutSolidTorus and draws the same pixels). Its order and, in a small world view, its
// tessellation are gltutor's to choose.
bool is_own_tessellation(const std::string& name);

// The classic tutors' OBJ models that ship with gltutor (soccerball, al), loaded by name from
// models/NAME.obj in the data folder (core/models/data_dir.h). Not tessellated: drawn as loaded.
const std::vector<std::string>& classic_model_names();
bool is_classic_model(const std::string& name);

// Every model known by name: the built-ins, then the classic models (`gltutor models`).
std::vector<std::string> model_names();

// The OBJ file of a classic model. Throws ModelError when the data folder is not found.
std::string classic_model_path(const std::string& name);

// Builds a built-in model at a tessellation level (clamped to the model's legal range),
// fitted to the view: centred at the origin, largest half-extent 1 (except the torus, which
// is GLUT's glutSolidTorus(0.25, 0.75, n, n) as is, so the default view is the classic one).
Mesh make_builtin_model(const std::string& name, int tessellation);

class Progress;  // core/jobs/progress.h

// Loads a Wavefront OBJ (and its MTL) and unitizes it. Throws ModelError. `progress` (may be
// null) is told how far it has come (by the bytes parsed, then the faces built) and is checked
// at least every tenth of a second: a cancel request throws gt::Cancelled.
Mesh load_obj_model(const std::string& path, Progress* progress = nullptr);

// What identifies the mesh a ModelChoice loads, for caches: the name, and a built-in's tessellation.
std::string model_cache_key(const ModelChoice& m);

// The model a ModelChoice names: a built-in, a classic model, or an OBJ path. Throws ModelError
// (or gt::Cancelled, as load_obj_model).
Mesh load_model(const ModelChoice& choice, Progress* progress = nullptr);

// Centre at the origin and scale so the largest half-extent is 1.
void unitize(Mesh& m);

}  // namespace gt
