// compare_view.cpp: see compare_view.h.
#include "ui/lessons/compare_view.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#endif

#include <algorithm>
#include <cmath>

namespace gt::ui {

const char* compare_mode_name(CompareMode m) {
    switch (m) {
    case CompareMode::SideBySide: return "side by side";
    case CompareMode::Slider: return "slider";
    case CompareMode::Onion: return "onion skin";
    case CompareMode::Difference: return "difference";
    }
    return "";
}

// ---- PictureTexture -------------------------------------------------------------------------

PictureTexture::~PictureTexture() { release(); }

void PictureTexture::release() {
    if (texture_) glDeleteTextures(1, &texture_);
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    texture_ = framebuffer_ = depth_ = 0;
    width_ = height_ = 0;
}

void PictureTexture::ensure(int width, int height) {
    if (texture_ && width == width_ && height == height_) return;
    if (!texture_) glGenTextures(1, &texture_);
    GLint was = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &was);
    glBindTexture(GL_TEXTURE_2D, texture_);
#ifdef __EMSCRIPTEN__
    // RGB, as the page's canvas is (it has no alpha channel).
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
#else
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
#endif
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(was));
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    depth_ = 0;
    width_ = width;
    height_ = height;
}

void PictureTexture::bind(int width, int height) {
    ensure(width, height);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound_from_);
    if (!framebuffer_) glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    if (!depth_) {
        glGenRenderbuffers(1, &depth_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
}

void PictureTexture::unbind() { glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(bound_from_)); }

// ---- CompareView ----------------------------------------------------------------------------

Viewport compare_student_part(const CompareKey& key, const Viewport& vp) {
    if (key.mode != CompareMode::SideBySide) return vp;
    return {vp.x, vp.y, std::max(1, vp.width / 2), vp.height};
}

Viewport compare_target_part(const CompareKey& key, const Viewport& vp) {
    if (key.mode != CompareMode::SideBySide) return vp;
    const int left = std::max(1, vp.width / 2);
    return {vp.x + left, vp.y, std::max(1, vp.width - left), vp.height};
}

void CompareView::release() {
    target_.release();
    student_.release();
    quad_.release();
    target_scene_.reset();
}

const PictureTexture& CompareView::target_picture(ViewRenderer& r, const Scene& target, int width, int height) {
    if (target_scene_ && *target_scene_ == target && target_.width() == width && target_.height() == height &&
        target_generation_ == r.generation())
        return target_;
    target_.bind(width, height);
    r.set_scissor(std::nullopt);
    r.draw_screen_view(target, {0, 0, width, height});
    target_.unbind();
    target_scene_ = target;
    target_generation_ = r.generation();
    ++target_renders_;
    return target_;
}

namespace {

Viewport intersect(const Viewport& a, const Viewport& b) {
    const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const int x1 = std::min(a.x + a.width, b.x + b.width), y1 = std::min(a.y + a.height, b.y + b.height);
    return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

}  // namespace

void CompareView::draw(ViewRenderer& r, const Scene& student, const CompareKey& key, const Viewport& vp,
                       const std::optional<Viewport>& scissor) {
    const Viewport own = compare_student_part(key, vp), theirs = compare_target_part(key, vp);
    const Viewport clip = scissor ? intersect(*scissor, vp) : vp;
    const PictureTexture& target = target_picture(r, key.target, theirs.width, theirs.height);
    if (key.mode == CompareMode::Difference) {
        // |student - target| amplified, per channel, where the view is drawn this frame (a
        // drag: the model's part of it). The student's picture is drawn as the target's is,
        // into a texture of its own (so that two equal scenes give equal pixels, the depth
        // buffer included), and the program reads both: nothing goes through the CPU.
        if (clip.width <= 0 || clip.height <= 0) return;
        student_.bind(vp.width, vp.height);
        r.set_scissor(Viewport{clip.x - vp.x, clip.y - vp.y, clip.width, clip.height});
        r.draw_screen_view(student, {0, 0, vp.width, vp.height});
        r.set_scissor(std::nullopt);
        student_.unbind();
        quad_.draw_difference(student_.texture(), target.texture(), vp, clip, kDifferenceGain);
        return;
    }
    r.set_scissor(scissor);
    r.draw_screen_view(student, own);
    r.set_scissor(std::nullopt);
    switch (key.mode) {
    case CompareMode::SideBySide: quad_.draw_texture(target.texture(), theirs, intersect(clip, theirs), 1); break;
    case CompareMode::Slider: {
        // The student's picture left of the slider, the target's right of it.
        const int split = vp.x + static_cast<int>(std::lround(std::clamp(key.slider, 0.0f, 1.0f) * vp.width));
        quad_.draw_texture(target.texture(), vp, intersect(clip, {split, vp.y, vp.x + vp.width - split, vp.height}), 1);
        break;
    }
    case CompareMode::Onion:
        quad_.draw_texture(target.texture(), vp, clip, std::clamp(key.blend, 0.0f, 1.0f));
        break;
    case CompareMode::Difference: break;  // above
    }
}

}  // namespace gt::ui
