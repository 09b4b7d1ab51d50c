// compare_view.h: an exercise's screen view: the student's picture and the target's, compared
// in one of four modes (ui/lessons/compare_key.h). The target is drawn by the same renderer as
// the student's picture, into a texture of its own, and rendered again only when it or its size
// changes (a new step, a resized window, side by side on or off); the student's picture is
// drawn into the framebuffer as the plain screen view is, and the target's texture drawn over
// it or beside it by one small shader program (ui/lessons/compare_quad.h), the same on the
// desktop and on the web page. Touches GL.
#pragma once

#include <optional>

#include "core/render/views.h"
#include "ui/lessons/compare_key.h"
#include "ui/lessons/compare_quad.h"
#include "ui/view_renderer.h"

namespace gt::ui {

// A picture kept in a texture, rendered through a framebuffer object with a depth buffer.
class PictureTexture {
public:
    PictureTexture() = default;
    PictureTexture(const PictureTexture&) = delete;
    PictureTexture& operator=(const PictureTexture&) = delete;
    ~PictureTexture();  // with the GL context current

    // Binds the framebuffer object (width x height, colour and depth), as the view port.
    // Until unbind(), GL draws into the texture.
    void bind(int width, int height);
    void unbind();
    unsigned texture() const { return texture_; }
    int width() const { return width_; }
    int height() const { return height_; }
    void release();

private:
    void ensure(int width, int height);
    unsigned texture_ = 0, framebuffer_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
    int bound_from_ = 0;  // the framebuffer that was bound before bind()
};

class CompareView {
public:
    // Draws the student's scene compared with the target, as `key` says, into `vp` of the
    // current framebuffer (only inside `scissor` when set, GL window coordinates).
    void draw(ViewRenderer& r, const Scene& student, const CompareKey& key, const Viewport& vp,
              const std::optional<Viewport>& scissor);
    int target_renders() const { return target_renders_; }  // for tests: once per step and size
    void release();

private:
    // The target rendered at this size (kept while the scene, size and renderer stay).
    const PictureTexture& target_picture(ViewRenderer& r, const Scene& target, int width, int height);

    PictureTexture target_, student_;  // student_: the student's picture, for the difference
    CompareQuad quad_;
    std::optional<Scene> target_scene_;
    unsigned target_generation_ = 0;
    int target_renders_ = 0;
};

}  // namespace gt::ui
