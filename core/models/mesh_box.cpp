// mesh_box.cpp: mesh_box (mesh.h).
#include <cmath>

#include <glm/common.hpp>

#include "core/models/mesh.h"

namespace gt {

Box mesh_box(const Mesh& m) {
    Box b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (size_t i = 0; i + 2 < m.positions.size(); i += 3) {
        const glm::vec3 p(m.positions[i], m.positions[i + 1], m.positions[i + 2]);
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    return b;
}

}  // namespace gt
