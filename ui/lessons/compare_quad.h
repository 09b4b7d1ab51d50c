// compare_quad.h: the compare view's one small GLSL program. It draws a texture over a viewport,
// texel for pixel, opaque or blended over what is there (side by side, the slider, the onion
// skin), or the amplified difference of two pictures of the viewport's size: per channel
// min(255, |a - b| * gain) in 8-bit levels, the student's picture copied from the framebuffer
// on the GPU (no read-back). The same program serves both builds: GLSL 1.20 drawn with an
// immediate-mode quad on the desktop, GLSL ES 3.00 drawn as a vertex-less strip on the web page.
// Touches GL; call everything with the owning context current.
#pragma once

#include <string>

#include "core/render/views.h"

namespace gt::ui {

class CompareQuad {
public:
    CompareQuad() = default;
    CompareQuad(const CompareQuad&) = delete;
    CompareQuad& operator=(const CompareQuad&) = delete;
    ~CompareQuad();

    // `texture` over `vp` (texture coordinates 0..1 across it), only inside `clip`. alpha < 1
    // blends it over the framebuffer (source alpha times the texel's). False, drawing nothing,
    // when the program did not build (log() says why).
    bool draw_texture(unsigned texture, const Viewport& vp, const Viewport& clip, float alpha);
    // min(255, |student - target| * gain) per colour channel over `vp`, only inside `clip`;
    // both textures span `vp`. Alpha 1.
    bool draw_difference(unsigned student, unsigned target, const Viewport& vp, const Viewport& clip, float gain);

    const std::string& log() const { return log_; }
    void release();

    // The two stages' GLSL for this build (the fragment stage is shared, behind a few macros).
    static std::string vertex_source();
    static std::string fragment_source();

private:
    bool ready();
    bool draw(unsigned picture, unsigned student, const Viewport& vp, const Viewport& clip, float alpha, float gain);

    unsigned program_ = 0;
    bool tried_ = false;
    int u_picture_ = -1, u_student_ = -1, u_difference_ = -1, u_alpha_ = -1, u_gain_ = -1;
    std::string log_;
};

}  // namespace gt::ui
