// facing_indices.h: for a closed surface drawn with its back faces culled, an index buffer of
// only its triangles that can face the eye (back_faces.h's facing_triangles) in each of the
// last two views drawn, made again when a view's matrices or viewport change. Software GL
// (SwiftShader, the browser's WebGL without a GPU) then neither shades the vertices only the
// back faces use nor sets up those triangles to cull them. Touches GL buffer objects only; the
// emulator (gl33.cpp) binds and draws them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/models/mesh.h"

namespace gt {

class FacingIndices {
  public:
    struct Range {
        size_t first = 0, count = 0;  // in indices
    };
    // Binds as the GL_ELEMENT_ARRAY_BUFFER the indices to draw `m` with under `mvp` (projection
    // * modelview) in a viewport of width x height pixels: the triangles of `ordered` (m's
    // indices, each group's in the order to draw it) that can face the eye. Returns each of
    // m.groups' range in it. A GL context current, the same one every call.
    const std::vector<Range>& bind(const Mesh& m, const std::vector<uint32_t>& ordered, const glm::mat4& mvp, int width,
                                   int height);
    // Deletes the buffers made (with their context current).
    void release() const;

  private:
    struct View {
        unsigned buffer = 0;
        glm::mat4 mvp{0.0f};
        int width = -1, height = -1;
        std::vector<Range> groups;
        unsigned last_used = 0;
    };
    std::array<View, 2> views_;
    unsigned uses_ = 0;
};

}  // namespace gt
