// damage.cpp: see damage.h.
#include "damage.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace gt::ui {

Viewport to_viewport(const PixelRect& r, int fb_h) { return {r.x0, fb_h - r.y1, r.x1 - r.x0, r.y1 - r.y0}; }

PixelRect to_pixels(const Viewport& vp, int fb_h) { return {vp.x, fb_h - vp.y - vp.height, vp.x + vp.width, fb_h - vp.y}; }

PixelRect PixelRect::intersection(const PixelRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

PixelRect PixelRect::united(const PixelRect& o) const {
    if (empty())
        return o;
    if (o.empty())
        return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

std::vector<PixelRect> subtract(const PixelRect& a, const PixelRect& b) {
    if (!a.intersects(b))
        return {a};
    std::vector<PixelRect> out;
    const PixelRect i = a.intersection(b);
    if (a.y0 < i.y0)
        out.push_back({a.x0, a.y0, a.x1, i.y0}); // above
    if (i.y1 < a.y1)
        out.push_back({a.x0, i.y1, a.x1, a.y1}); // below
    if (a.x0 < i.x0)
        out.push_back({a.x0, i.y0, i.x0, i.y1}); // left
    if (i.x1 < a.x1)
        out.push_back({i.x1, i.y0, a.x1, i.y1}); // right
    return out;
}

PixelRect triangle_pixels(const ImVec2& a, const ImVec2& b, const ImVec2& c, const ImVec2& off, const ImVec2& scale) {
    return {static_cast<int>(std::floor((std::min({a.x, b.x, c.x}) - off.x) * scale.x)) - 1,
            static_cast<int>(std::floor((std::min({a.y, b.y, c.y}) - off.y) * scale.y)) - 1,
            static_cast<int>(std::ceil((std::max({a.x, b.x, c.x}) - off.x) * scale.x)) + 1,
            static_cast<int>(std::ceil((std::max({a.y, b.y, c.y}) - off.y) * scale.y)) + 1};
}

namespace {

// FNV-1a over 32-bit words: fast, and any change of a vertex changes the triangle's hash.
uint64_t hash_words(uint64_t h, const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i + 4 <= bytes; i += 4) {
        uint32_t w;
        std::memcpy(&w, p + i, 4);
        h = (h ^ w) * 0x100000001b3ull;
    }
    return h;
}

} // namespace

std::vector<PixelRect> UiDamage::diff(const ImDrawData& dd, int fb_w, int fb_h) {
    const int cols = (fb_w + kTile - 1) / kTile, rows = (fb_h + kTile - 1) / kTile;
    const bool all = prev_.empty() || cols != cols_ || rows != rows_ || fb_w != fb_w_ || fb_h != fb_h_;
    cols_ = cols;
    rows_ = rows;
    fb_w_ = fb_w;
    fb_h_ = fb_h;
    cur_.assign(static_cast<size_t>(cols) * static_cast<size_t>(rows), 0);
    const ImVec2 off = dd.DisplayPos, scale = dd.FramebufferScale;
    for (int n = 0; n < dd.CmdListsCount; ++n) {
        const ImDrawList* dl = dd.CmdLists[n];
        const ImDrawVert* vtx = dl->VtxBuffer.Data;
        const ImDrawIdx* idx = dl->IdxBuffer.Data;
        for (const ImDrawCmd& cmd : dl->CmdBuffer) {
            // The pixels the cmd may touch: its clip rectangle, one pixel wider each side.
            const float cx0 = (cmd.ClipRect.x - off.x) * scale.x, cy0 = (cmd.ClipRect.y - off.y) * scale.y;
            const float cx1 = (cmd.ClipRect.z - off.x) * scale.x, cy1 = (cmd.ClipRect.w - off.y) * scale.y;
            if (cx1 <= cx0 || cy1 <= cy0)
                continue; // the backend draws nothing
            const PixelRect clip =
                PixelRect{static_cast<int>(std::floor(cx0)) - 1, static_cast<int>(std::floor(cy0)) - 1,
                          static_cast<int>(std::ceil(cx1)) + 1, static_cast<int>(std::ceil(cy1)) + 1}
                    .intersection({0, 0, fb_w, fb_h});
            uint64_t cmd_hash = 0xcbf29ce484222325ull;
            cmd_hash = hash_words(cmd_hash, &cmd.ClipRect, sizeof cmd.ClipRect);
            const uint64_t tex = static_cast<uint64_t>(reinterpret_cast<uintptr_t>(cmd.TextureId));
            cmd_hash = hash_words(cmd_hash, &tex, sizeof tex);
            const ImDrawVert* v = vtx + cmd.VtxOffset;
            const ImDrawIdx* ix = idx + cmd.IdxOffset;
            for (unsigned t = 0; t + 3 <= cmd.ElemCount; t += 3) {
                const ImDrawVert& a = v[ix[t]];
                const ImDrawVert& b = v[ix[t + 1]];
                const ImDrawVert& c = v[ix[t + 2]];
                const PixelRect box = triangle_pixels(a.pos, b.pos, c.pos, off, scale).intersection(clip);
                if (box.empty())
                    continue; // clipped away entirely
                uint64_t h = hash_words(cmd_hash, &a, sizeof a);
                h = hash_words(h, &b, sizeof b);
                h = hash_words(h, &c, sizeof c);
                for (int ty = box.y0 / kTile; ty <= (box.y1 - 1) / kTile; ++ty)
                    for (int tx = box.x0 / kTile; tx <= (box.x1 - 1) / kTile; ++tx) {
                        uint64_t& tile =
                            cur_[static_cast<size_t>(ty) * static_cast<size_t>(cols) + static_cast<size_t>(tx)];
                        tile = (tile ^ h) * 0x9e3779b97f4a7c15ull + 1; // in drawing order
                    }
            }
        }
    }
    std::vector<PixelRect> out;
    if (all) {
        out.push_back({0, 0, fb_w, fb_h});
    } else {
        std::vector<uint8_t> dirty(cur_.size());
        for (size_t i = 0; i < cur_.size(); ++i)
            dirty[i] = cur_[i] != prev_[i];
        out = tiles_to_rects(dirty, cols, rows, kTile, fb_w, fb_h);
    }
    prev_.swap(cur_);
    return out;
}

std::vector<PixelRect> tiles_to_rects(const std::vector<uint8_t>& dirty, int cols, int rows, int tile, int fb_w,
                                      int fb_h) {
    std::vector<PixelRect> done;
    std::vector<PixelRect> open; // runs of the row above, still growing downwards
    for (int r = 0; r < rows; ++r) {
        std::vector<PixelRect> next;
        for (int c = 0; c < cols;) {
            if (!dirty[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)]) {
                ++c;
                continue;
            }
            int e = c;
            while (e < cols && dirty[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(e)])
                ++e;
            PixelRect run{c * tile, r * tile, std::min(e * tile, fb_w), std::min((r + 1) * tile, fb_h)};
            auto above = std::find_if(open.begin(), open.end(),
                                      [&](const PixelRect& o) { return o.x0 == run.x0 && o.x1 == run.x1; });
            if (above != open.end()) {
                run.y0 = above->y0;
                open.erase(above);
            }
            next.push_back(run);
            c = e;
        }
        done.insert(done.end(), open.begin(), open.end());
        open.swap(next);
    }
    done.insert(done.end(), open.begin(), open.end());
    return done;
}

void simplify_rects(std::vector<PixelRect>& rects, size_t max_count, long long join_below) {
    rects.erase(std::remove_if(rects.begin(), rects.end(), [](const PixelRect& r) { return r.empty(); }), rects.end());
    if (rects.size() > 64) { // scattered: one rectangle around all of them
        PixelRect all;
        for (const PixelRect& r : rects)
            all = all.united(r);
        rects = {all};
        return;
    }
    for (;;) {
        size_t bi = 0, bj = 0;
        bool overlap = false;
        long long best = std::numeric_limits<long long>::max();
        for (size_t i = 0; i < rects.size() && !overlap; ++i)
            for (size_t j = i + 1; j < rects.size(); ++j) {
                if (rects[i].intersects(rects[j])) {
                    bi = i, bj = j, overlap = true;
                    break;
                }
                const long long added = rects[i].united(rects[j]).area() - rects[i].area() - rects[j].area();
                if (added < best)
                    best = added, bi = i, bj = j;
            }
        if (!overlap && rects.size() <= max_count && !(best < join_below))
            return;
        rects[bi] = rects[bi].united(rects[bj]);
        rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(bj));
    }
}

} // namespace gt::ui
