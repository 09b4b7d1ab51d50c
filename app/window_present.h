// window_present.h: how a drawn frame reaches the window.
//
// On software GL (llvmpipe, softpipe) every pixel drawn and every pixel presented costs CPU:
// there the back buffer is never swapped, so it keeps the last frame's pixels; a frame draws
// only what changed (ui/frame/damage.h) and glXCopySubBufferMESA copies just that to the window.
// Elsewhere (a GPU: the work is not the CPU's, and vsync paces the swap) frames are drawn
// whole and swapped. GLTUTOR_PRESENT=copy or =swap chooses either where it is available.
#pragma once

#include <vector>

#include "core/render/views.h"

struct GLFWwindow;

namespace gt {

class Presenter {
  public:
    // With the window's context current.
    void init();
    // The framebuffer keeps its pixels from frame to frame (frames may draw only what changed).
    bool preserves() const { return copy_ != nullptr; }
    // The frame drawn, fb_w x fb_h pixels: the rectangles it changed (GL window coordinates).
    // Returns whether the framebuffer lost its pixels, so that the next frame must draw all.
    // A frame of a new size is swapped: the swap is when the GL driver takes the window's new
    // size for its buffers (copying a sub-buffer never resizes them).
    bool present(GLFWwindow* w, const std::vector<Viewport>& changed, int fb_w, int fb_h);

  private:
    using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int w, int h);
    CopySubBuffer copy_ = nullptr;
    void* display_ = nullptr;
    unsigned long drawable_ = 0;
    int width_ = 0, height_ = 0; // the size last presented
};

} // namespace gt
