// damage.h: which parts of the window a frame has to draw again, when the framebuffer keeps
// the last frame's pixels (a window that presents with glXCopySubBufferMESA, an offscreen
// context).
//
// The UI's part is found by comparing ImGui's draw data with the last frame's, tile by tile:
// each triangle (its three vertices, its texture and its clip rectangle) is hashed into every
// tile its clipped bounding box touches, in drawing order. A tile whose hash changed holds
// pixels that differ; the others are the same pixels as on screen. The views' part is decided
// by the compositor from their keys (ui/frame/compositor.h, ui/frame/view_cache.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/render/views.h"

struct ImDrawData;
struct ImVec2;

namespace gt::ui {

// Framebuffer pixels, top-left origin: [x0, x1) x [y0, y1).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    bool intersects(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    PixelRect intersection(const PixelRect& o) const;
    PixelRect united(const PixelRect& o) const;
    long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
    bool operator==(const PixelRect&) const = default;
};

// The same pixels in GL window coordinates (origin bottom left) of a framebuffer fb_h tall,
// and back.
Viewport to_viewport(const PixelRect& r, int fb_h);
PixelRect to_pixels(const Viewport& vp, int fb_h);

// The parts of a that are not in b: up to four rectangles.
std::vector<PixelRect> subtract(const PixelRect& a, const PixelRect& b);

// The pixels an ImGui triangle (display coordinates) may touch, and one more on each side.
PixelRect triangle_pixels(const ImVec2& a, const ImVec2& b, const ImVec2& c, const ImVec2& display_pos,
                          const ImVec2& framebuffer_scale);

class UiDamage {
  public:
    static constexpr int kTile = 32; // pixels

    // The tiles where this frame's triangles differ from the last call's, as rectangles (the
    // whole framebuffer on the first call, after forget() and when the size changed).
    std::vector<PixelRect> diff(const ImDrawData& dd, int fb_w, int fb_h);
    void forget() { prev_.clear(); }

  private:
    int cols_ = 0, rows_ = 0, fb_w_ = 0, fb_h_ = 0;
    std::vector<uint64_t> prev_, cur_;
};

// Rectangles covering the set tiles of a cols x rows grid of `tile`-pixel tiles, clipped to
// the framebuffer: the runs of each row, joined with the rows below that have the same run.
std::vector<PixelRect> tiles_to_rects(const std::vector<uint8_t>& dirty, int cols, int rows, int tile, int fb_w,
                                      int fb_h);

// At most max_count rectangles covering all of `rects`: the pair whose union adds the least
// area is joined until few enough are left, and while a union adds fewer than join_below
// pixels (for a copy that costs as much per rectangle as that many pixels). Overlapping
// rectangles are joined first, so no pixel is covered twice (a pixel drawn twice would blend
// ImGui's text twice).
void simplify_rects(std::vector<PixelRect>& rects, size_t max_count, long long join_below = 0);

} // namespace gt::ui
