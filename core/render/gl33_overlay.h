// gl33_overlay.h: the emulator's world-view overlay (views.h's axes, eye, frustum and lights):
// one unlit program and one streamed buffer, in the GL context current when built. It touches
// only its own program, vertex array and buffer, and leaves none of them bound.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/render/views.h"

namespace gt {

class Gl33Overlay {
public:
    // Builds the program after `header` (the main program's version line and precision
    // statements); "" when it built, else the driver's log. Any earlier program is dropped.
    std::string build(const std::string& header);
    void release_program();  // the program only (new sources: built again after)
    void release();          // the program and the buffers
    bool ready() const { return program_ != 0; }
    // Draws the batches, one draw call each, through `view_projection`.
    void draw(const std::vector<OverlayBatch>& batches, const glm::mat4& view_projection);

private:
    unsigned program_ = 0, vao_ = 0, vbo_ = 0;
    int view_projection_ = -1, point_size_ = -1, color_ = -1;
};

}  // namespace gt
