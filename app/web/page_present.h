// page_present.h: how the page's frames reach the screen: the WebGL 2 context they draw with,
// and what is done after a frame that drew. Touches the page's canvases and GL; knows nothing
// of the tutor (the caller gives the rectangles a frame changed).
//
// Software WebGL (SwiftShader, llvmpipe: lab machines, VMs, remote desktops, blocklisted
// GPUs) pays for every pixel the browser is shown, not only for those drawn: a WebGL canvas
// that presents a frame is copied whole and composited whole (at 1280x800 most of a drag
// move's cost). There the page draws into a WebGL canvas that is never shown, and copies only
// the rectangles a frame changed into the shown canvas, a 2D one (Present::Copy), as the
// desktop copies only them to its window on software GL (app/window_present.h). On a GPU the
// shown canvas is the WebGL one and keeps its pixels (Present::Preserve).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "core/render/views.h"

namespace gt::web {

// The ways a frame can reach the screen, chosen with the page's ?present= (for measuring):
//   Copy: frames draw what changed into a WebGL canvas the page does not show (its pixels
//     kept); the changed rectangles are read back (glReadPixels) into the shown 2D canvas.
//   Preserve: the shown canvas is the WebGL one and keeps its pixels (preserveDrawingBuffer);
//     frames draw into it what changed. The browser then copies it whole to show it.
//   Blit: as Preserve, but frames draw into a framebuffer object the page keeps, copied whole
//     into the canvas (glBlitFramebuffer) after each frame that drew.
//   Whole: every frame drawn whole into the shown WebGL canvas (what the page did first).
enum class Present { Copy, Preserve, Blit, Whole };

// "copy", "preserve", "blit" or "whole"; nullopt for anything else.
std::optional<Present> present_named(std::string_view name);

class PagePresenter {
  public:
    // Makes the WebGL 2 context and makes it current: for `asked`, or, without one, Copy when
    // the browser's WebGL is a software one and Preserve otherwise. `shown` is the CSS selector
    // of the page's canvas. Returns false when the browser offers no WebGL 2.
    bool make_context(std::optional<Present> asked, const char* shown);
    Present mode() const { return mode_; }
    // Whether GLFW's window is to make the shown canvas's WebGL context (every mode but Copy:
    // there the shown canvas is a 2D one, and GLFW only takes its input).
    bool window_has_context() const { return mode_ != Present::Copy; }
    // Whether a frame may draw only what changed (the pixels it draws into are kept).
    bool preserves() const { return mode_ != Present::Whole; }
    // Before a frame is drawn, fb_w x fb_h pixels: sizes and binds what it draws into. Returns
    // true when that lost its pixels (a new size), so the frame must draw all.
    bool begin_frame(int fb_w, int fb_h);
    // After a frame that drew: shows the rectangles it changed (GL window coordinates).
    void present(const std::vector<Viewport>& changed, int fb_w, int fb_h);

  private:
    Present mode_ = Present::Preserve;
    int drawn_w_ = 0, drawn_h_ = 0;  // the size begin_frame last set
    unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;  // Blit's
    std::vector<unsigned char> rows_, flipped_;  // Copy's read-back pixels
};

}  // namespace gt::web
