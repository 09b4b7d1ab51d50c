// offscreen.cpp: an OSMesa context for headless rendering (software llvmpipe here).
#include "core/render/offscreen.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdexcept>

namespace gt {

struct OffscreenContext::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<uint8_t> buffer;
};

OffscreenContext::OffscreenContext(int width, int height, GlProfile profile)
    : impl_(std::make_unique<Impl>()) {
    if (profile == GlProfile::Core33) {
        const int attribs[] = {OSMESA_FORMAT,         OSMESA_RGBA,          OSMESA_DEPTH_BITS,
                               24,                    OSMESA_STENCIL_BITS,  8,
                               OSMESA_PROFILE,        OSMESA_CORE_PROFILE,  OSMESA_CONTEXT_MAJOR_VERSION,
                               3,                     OSMESA_CONTEXT_MINOR_VERSION, 3,
                               0};
        impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!impl_->ctx) throw std::runtime_error("cannot create an OpenGL 3.3 core OSMesa context");
    } else {
        // A compatibility profile: the fixed-function pipeline is what the tutor teaches.
        const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                               OSMESA_STENCIL_BITS, 8,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                               0};
        impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!impl_->ctx) impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        if (!impl_->ctx) throw std::runtime_error("cannot create an OSMesa context");
    }
    resize(width, height);
}

OffscreenContext::~OffscreenContext() {
    if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OffscreenContext::resize(int width, int height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        throw std::runtime_error("offscreen size must be 1..16384 in each direction");
    width_ = width;
    height_ = height;
    impl_->buffer.assign(static_cast<size_t>(width) * height * 4, 0);
    make_current();
}

void OffscreenContext::make_current() {
    if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
        throw std::runtime_error("cannot make the OSMesa context current");
}

Image OffscreenContext::read_pixels() const {
    glFinish();
    return read_gl_pixels(width_, height_);
}

}  // namespace gt
