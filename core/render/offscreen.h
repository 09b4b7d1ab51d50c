// offscreen.h: an OSMesa context with an RGBA buffer, for headless rendering and tests.
//
// Only the gltutor-headless executable and the tests link libOSMesa; this file compiles into
// core, but calling it from an executable linked against libGL fails to link, on purpose.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/image/image.h"

namespace gt {

// Compatibility: fixed function and GLSL (the tutor's renderer). Core33: an OpenGL 3.3 core
// profile, where only shaders draw (the GLSL 3.30 emulator of core/render/gl33.h).
enum class GlProfile { Compatibility, Core33 };

class OffscreenContext {
public:
    // Creates an OSMesa context of the given size and profile, with a 24-bit depth buffer, and
    // makes it current. Throws std::runtime_error on failure.
    OffscreenContext(int width, int height, GlProfile profile = GlProfile::Compatibility);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    void make_current();
    // Resizes the buffer (contents undefined) and makes it current.
    void resize(int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }
    // The pixels after glFinish, top row first (as PNG stores them).
    Image read_pixels() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int width_ = 0, height_ = 0;
};

}  // namespace gt
