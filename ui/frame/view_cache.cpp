// view_cache.cpp: see view_cache.h.
#include "view_cache.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <GL/gl.h>
#endif

namespace gt::ui {

#ifdef __EMSCRIPTEN__

// WebGL 2: the picture is kept in a texture behind a framebuffer object and drawn back with
// glBlitFramebuffer, texel for pixel (no fixed function to draw a textured quad with).
void ViewCache::store(const ViewKey& key) {
    const Viewport& vp = key.viewport;
    if (!texture_) glGenTextures(1, &texture_);
    if (!framebuffer_) glGenFramebuffers(1, &framebuffer_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    if (vp.width != tex_width_ || vp.height != tex_height_) {
        // RGB: the page's canvas has no alpha channel to copy from.
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, vp.width, vp.height, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        tex_width_ = vp.width;
        tex_height_ = vp.height;
    }
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, vp.x, vp.y, vp.width, vp.height);
    glBindTexture(GL_TEXTURE_2D, 0);
    key_ = key;
    valid_ = true;
    ++renders;
}

void ViewCache::draw() {
    const Viewport& vp = key_.viewport;
    GLint drawing_from = 0;  // the frame's framebuffer: the canvas's, or one the page keeps
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &drawing_from);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    glBlitFramebuffer(0, 0, vp.width, vp.height, vp.x, vp.y, vp.x + vp.width, vp.y + vp.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(drawing_from));
    ++reuses;
}

#else

void ViewCache::store(const ViewKey& key) {
    const Viewport& vp = key.viewport;
    glPushAttrib(GL_TEXTURE_BIT);
    if (!texture_) glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    if (tex_width_ != vp.width || tex_height_ != vp.height) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, vp.width, vp.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        tex_width_ = vp.width;
        tex_height_ = vp.height;
    }
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, vp.x, vp.y, vp.width, vp.height);
    glPopAttrib();
    key_ = key;
    valid_ = true;
    ++renders;
}

void begin_texel_for_pixel() {
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_FOG);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_DITHER);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void draw_texture_quad() {
    for (GLenum m : {GL_TEXTURE, GL_PROJECTION, GL_MODELVIEW}) {
        glMatrixMode(m);
        glPushMatrix();
        glLoadIdentity();
    }
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(-1, -1);
    glTexCoord2f(1, 0);
    glVertex2f(1, -1);
    glTexCoord2f(1, 1);
    glVertex2f(1, 1);
    glTexCoord2f(0, 1);
    glVertex2f(-1, 1);
    glEnd();
    for (GLenum m : {GL_TEXTURE, GL_PROJECTION, GL_MODELVIEW}) {
        glMatrixMode(m);
        glPopMatrix();
    }
}

void ViewCache::draw() {
    const Viewport& vp = key_.viewport;
    ++reuses;
    // Nothing between the texel and the pixel, and a quad covering the viewport exactly so that
    // each pixel centre samples its own texel.
    begin_texel_for_pixel();
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    draw_texture_quad();
    glPopAttrib();
}

#endif

void ViewCache::release() {
    if (texture_) glDeleteTextures(1, &texture_);
    texture_ = 0;
#ifdef __EMSCRIPTEN__
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    framebuffer_ = 0;
#endif
    tex_width_ = tex_height_ = 0;
    valid_ = false;
}

}  // namespace gt::ui
