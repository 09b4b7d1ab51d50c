// facing_indices.cpp: see facing_indices.h.
#include "core/render/facing_indices.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>

#include "core/render/back_faces.h"

namespace gt {

const std::vector<FacingIndices::Range>& FacingIndices::bind(const Mesh& m, const std::vector<uint32_t>& ordered,
                                                             const glm::mat4& mvp, int width, int height) {
    ++uses_;
    for (View& v : views_)
        if (v.buffer && v.mvp == mvp && v.width == width && v.height == height) {
            v.last_used = uses_;
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, v.buffer);
            return v.groups;
        }
    // The view drawn least lately makes way.
    View& v = *std::min_element(views_.begin(), views_.end(),
                                [](const View& a, const View& b) { return a.last_used < b.last_used; });
    std::vector<uint32_t> kept;
    kept.reserve(ordered.size());
    v.groups.clear();
    const WindowPositions at = window_positions(m, mvp, width, height);
    for (const MeshGroup& g : m.groups) {
        const std::vector<uint32_t> facing = facing_triangles(at, ordered, g.first_index, g.index_count);
        v.groups.push_back({kept.size(), facing.size()});
        kept.insert(kept.end(), facing.begin(), facing.end());
    }
    if (!v.buffer) glGenBuffers(1, &v.buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, v.buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(std::max<size_t>(kept.size(), 1) * sizeof(uint32_t)),
                 kept.empty() ? nullptr : kept.data(), GL_DYNAMIC_DRAW);
    v.mvp = mvp;
    v.width = width;
    v.height = height;
    v.last_used = uses_;
    return v.groups;
}

void FacingIndices::release() const {
    for (const View& v : views_)
        if (v.buffer) glDeleteBuffers(1, &v.buffer);
}

}  // namespace gt
