// compositor.cpp: see compositor.h.
#include "compositor.h"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/models/mesh.h"
#include "ui/frame/imgui_backend.h"

namespace gt::ui {

namespace {

// Framebuffer scales at which an integer pixel divided by the scale and multiplied back is
// the same integer, so that ImGui's backend scissors exactly the rectangles cleared.
bool exact_scale(float s) { return s == 1.0f || s == 2.0f; }

// The pixels ImGui's OpenGL backends scissor a draw command to, as they compute them.
PixelRect backend_scissor(const ImVec4& clip, const ImDrawData& dd, int fb_h) {
    const ImVec2 off = dd.DisplayPos, sc = dd.FramebufferScale;
    const float x0 = (clip.x - off.x) * sc.x, y0 = (clip.y - off.y) * sc.y;
    const float x1 = (clip.z - off.x) * sc.x, y1 = (clip.w - off.y) * sc.y;
    if (x1 <= x0 || y1 <= y0) return {};
    const int gx = static_cast<int>(x0), gy = static_cast<int>(static_cast<float>(fb_h) - y1);
    const int gw = static_cast<int>(x1 - x0), gh = static_cast<int>(y1 - y0);
    return {gx, fb_h - gy - gh, gx + gw, fb_h - gy};
}

void mix_hash(size_t& h, const void* data, size_t size) {
    const size_t v = std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), size));
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
}

// What the cleared backdrop depends on: a change draws the whole framebuffer again.
size_t backdrop_signature(const FrameInput& in) {
    size_t h = 0;
    const int fb[2] = {in.fb_width, in.fb_height};
    mix_hash(h, fb, sizeof fb);
    const Backdrop& b = in.backdrop;
    mix_hash(h, b.colour.data(), sizeof b.colour);
    mix_hash(h, b.bar_colour.data(), sizeof b.bar_colour);
    for (const Viewport* v : {&b.bar, &b.panel}) {
        const int r[4] = {v->x, v->y, v->width, v->height};
        mix_hash(h, r, sizeof r);
    }
    return h;
}

// Everything the frame's pixels depend on besides the views: ImGui's draw data (every
// vertex, index, clip rectangle and texture) over the backdrop's signature.
size_t ui_signature(const ImDrawData* dd, size_t backdrop) {
    size_t h = backdrop;
    auto mix = [&h](const void* data, size_t size) { mix_hash(h, data, size); };
    if (!dd) return h;
    mix(&dd->DisplayPos, sizeof dd->DisplayPos);
    mix(&dd->DisplaySize, sizeof dd->DisplaySize);
    mix(&dd->FramebufferScale, sizeof dd->FramebufferScale);
    for (int i = 0; i < dd->CmdListsCount; ++i) {
        const ImDrawList* dl = dd->CmdLists[i];
        mix(dl->VtxBuffer.Data, static_cast<size_t>(dl->VtxBuffer.Size) * sizeof(ImDrawVert));
        mix(dl->IdxBuffer.Data, static_cast<size_t>(dl->IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : dl->CmdBuffer) {
            mix(&cmd.ClipRect, sizeof cmd.ClipRect);
            mix(&cmd.TextureId, sizeof cmd.TextureId);
            const unsigned counts[3] = {cmd.VtxOffset, cmd.IdxOffset, cmd.ElemCount};
            mix(counts, sizeof counts);
        }
    }
    return h;
}

void clear_pixels(const PixelRect& r, const std::array<float, 4>& colour, int fb_h) {
    if (r.empty()) return;
    glEnable(GL_SCISSOR_TEST);
    const Viewport v = to_viewport(r, fb_h);
    glScissor(v.x, v.y, v.width, v.height);
    glClearColor(colour[0], colour[1], colour[2], 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

}  // namespace

Compositor::Compositor(ViewPainter& painter, bool preserved_framebuffer, bool skip_unchanged)
    : painter_(painter), preserve_(preserved_framebuffer), skip_unchanged_(skip_unchanged) {}

Compositor::~Compositor() {
    for (ViewCache& c : cache_) c.release();
}

void Compositor::invalidate_views() {
    for (ViewCache& c : cache_) c.invalidate();
    for (auto& k : last_rendered_) k.reset();
}

bool Compositor::draw(const FrameInput& in) {
    // Nothing to draw when the frame would be the one on screen: the same draw data over the
    // same views, and nothing to read back from the framebuffer.
    const size_t backdrop = backdrop_signature(in);
    const size_t ui = ui_signature(in.ui, backdrop);
    // The views on screen are these keys' pictures whether or not their cache holds them: the
    // frame after a drag event, the same again, draws nothing instead of rendering the views
    // a second time (the cache keeps a picture once it is rendered twice: at the next frame
    // that must draw, a hover say).
    const bool views_on_screen = last_ && last_->views == in.views;
    if (skip_unchanged_ && !force_full_ && views_on_screen && ui == last_ui_ && !in.readback_due) return false;
    bool full = !preserve_ || force_full_ || !last_ || backdrop != last_backdrop_;
    std::array<bool, 2> views = {true, true};
    const std::vector<PixelRect> damage = find_damage(in, full, views);
    force_full_ = false;
    last_ui_ = ui;
    last_backdrop_ = backdrop;
    last_ = in;
    last_->ui = nullptr;  // valid only until ImGui's next frame
    last_->after_views = last_->after_ui = nullptr;
    damage_gl_.clear();
    for (const PixelRect& r : damage) damage_gl_.push_back(to_viewport(r, in.fb_height));
    // Nothing changed after all (what differs is clipped away): the framebuffer holds the frame.
    if (damage.empty() && !in.readback_due) return !skip_unchanged_;

    paint(in, full, damage, views);
    ++counters_.frames_drawn;
    if (!full) ++counters_.partial_frames;
    return true;
}

void Compositor::redraw_whole(ImDrawData* ui) {
    if (!last_) return;
    invalidate_views();
    scissor_ = {};
    FrameInput in = *last_;
    in.ui = ui;
    paint(in, true, {}, {true, true});
}

std::vector<PixelRect> Compositor::find_damage(const FrameInput& in, bool& full, std::array<bool, 2>& views) {
    const ImDrawData* dd = in.ui;
    const int fb_w = in.fb_width, fb_h = in.fb_height;
    views = {true, true};
    scissor_ = {};
    if (!dd || !exact_scale(dd->FramebufferScale.x) || !exact_scale(dd->FramebufferScale.y) ||
        dd->DisplayPos.x != std::floor(dd->DisplayPos.x) || dd->DisplayPos.y != std::floor(dd->DisplayPos.y))
        full = true;
    if (full) {
        ui_damage_.forget();
        if (dd && preserve_) ui_damage_.diff(*dd, fb_w, fb_h);  // what the next frame compares with
        return {{0, 0, fb_w, fb_h}};
    }
    std::vector<PixelRect> damage = ui_damage_.diff(*dd, fb_w, fb_h);
    std::array<PixelRect, 2> rect;
    for (size_t v = 0; v < 2; ++v) {
        rect[v] = to_pixels(in.views[v].viewport, fb_h);
        views[v] = in.views[v] != last_->views[v];
    }
    // The screen view's pixels are read back (the inspector, a PNG) before ImGui draws over it.
    if (in.readback_due) views[0] = true;
    // When only the lighting changed (a light or a material dragged), only the pixels of the
    // model and of the light's marker change: the rest of a view is the same before and after.
    std::array<std::optional<PixelRect>, 2> part;
    for (size_t v = 0; v < 2; ++v) {
        if (!views[v] || (v == 0 && in.readback_due)) continue;
        const ViewKey& before = last_->views[v];
        try {
            part[v] = changed_view_part(in.views[v], painter_.model_box(in.views[v].scene.model), before,
                                        painter_.model_box(before.scene.model), fb_h);
        } catch (const ModelError&) {
        }
        if (part[v] && part[v]->empty()) views[v] = false;
    }
    for (size_t v = 0; v < 2; ++v)
        if (views[v]) damage.push_back(part[v] ? *part[v] : rect[v]);
    // A view under a changed part of the UI is cleared there, so it is drawn again (from its
    // cached picture when it holds one) and all of it joins the damage.
    const auto box_of = [&](size_t v) {  // the bounding box of a view's damaged pixels
        PixelRect b{};
        for (const PixelRect& r : damage) b = b.united(r.intersection(rect[v]));
        return b;
    };
    for (bool more = true; more;) {
        simplify_rects(damage, 8);
        more = false;
        // A view drawn in part is drawn inside that box, all of which is then damage (ImGui
        // draws over all of it).
        for (size_t v = 0; v < 2 && !more; ++v) {
            if (!views[v] || !part[v]) continue;
            const PixelRect b = box_of(v);
            if (std::none_of(damage.begin(), damage.end(), [&](const PixelRect& r) { return r.intersection(b) == b; })) {
                damage.push_back(b);
                more = true;
            }
        }
        if (more) continue;
        for (size_t v = 0; v < 2; ++v) {
            if (views[v]) continue;
            for (const PixelRect& r : damage)
                if (r.intersects(rect[v])) {
                    views[v] = more = true;
                    damage.push_back(rect[v]);
                    break;
                }
        }
    }
    for (size_t v = 0; v < 2; ++v)
        if (views[v] && part[v]) {
            const PixelRect b = box_of(v);
            if (b != rect[v]) scissor_[v] = b;
        }
    return damage;
}

// ImGui's draw data drawn inside the rectangles, in one pass: each draw list's commands are
// repeated for every rectangle, each clipped to it and given only its triangles that reach
// into it, so that the pixels inside the rectangles are a full frame's and none outside are
// touched. The rectangles do not overlap (simplify_rects), so drawing one list for all of them
// before the next keeps each pixel's drawing order. One pass uploads each list's vertices once
// and sets the backend's state once (on WebGL a state query waits for the GPU process), where
// a pass per rectangle did so for each. Each command's clip rectangle is first snapped to the
// pixels the backend scissors it to in a full frame.
void Compositor::render_ui_in(ImDrawData& dd, const std::vector<PixelRect>& rects) const {
    if (rects.empty()) return;
    const int fb_h = static_cast<int>(dd.DisplaySize.y * dd.FramebufferScale.y);
    const ImVec2 off = dd.DisplayPos, sc = dd.FramebufferScale;
    auto display_rect = [&](const PixelRect& p) {
        return ImVec4(static_cast<float>(p.x0) / sc.x + off.x, static_cast<float>(p.y0) / sc.y + off.y,
                      static_cast<float>(p.x1) / sc.x + off.x, static_cast<float>(p.y1) / sc.y + off.y);
    };
    // Each list's own commands and indices, put back after the pass.
    std::vector<ImVector<ImDrawCmd>> commands(static_cast<size_t>(dd.CmdListsCount));
    std::vector<ImVector<ImDrawIdx>> indices(static_cast<size_t>(dd.CmdListsCount));
    std::vector<ImDrawList*> drawn;
    for (int n = 0; n < dd.CmdListsCount; ++n) {
        ImDrawList* dl = dd.CmdLists[n];
        const size_t i = static_cast<size_t>(n);
        commands[i].swap(dl->CmdBuffer);
        indices[i].swap(dl->IdxBuffer);
        ImVector<ImDrawCmd>& out_cmds = dl->CmdBuffer;
        ImVector<ImDrawIdx>& out_idx = dl->IdxBuffer;
        out_cmds.clear();
        out_idx.clear();
        const ImDrawIdx* idx = indices[i].Data;
        for (const PixelRect& r : rects) {
            for (const ImDrawCmd& was : commands[i]) {
                if (was.UserCallback) {
                    out_cmds.push_back(was);
                    continue;
                }
                const PixelRect c = backend_scissor(was.ClipRect, dd, fb_h).intersection(r);
                if (c.empty()) continue;
                ImDrawCmd cmd = was;
                cmd.IdxOffset = static_cast<unsigned>(out_idx.Size);
                cmd.ElemCount = 0;
                // The triangles whose bounding box (a pixel wider) meets the rectangle, in order.
                const ImDrawVert* v = dl->VtxBuffer.Data + was.VtxOffset;
                for (unsigned t = 0; t + 3 <= was.ElemCount; t += 3) {
                    const ImDrawIdx* tri = idx + was.IdxOffset + t;
                    if (!triangle_pixels(v[tri[0]].pos, v[tri[1]].pos, v[tri[2]].pos, off, sc).intersects(c)) continue;
                    out_idx.push_back(tri[0]);
                    out_idx.push_back(tri[1]);
                    out_idx.push_back(tri[2]);
                    cmd.ElemCount += 3;
                }
                if (cmd.ElemCount == 0) continue;
                cmd.ClipRect = display_rect(c);
                out_cmds.push_back(cmd);
            }
        }
        if (!out_cmds.empty()) drawn.push_back(dl);
    }
    // Only the lists that draw in the rectangles: the backend uploads every list it is given.
    ImDrawData pass = dd;
    pass.CmdLists = drawn.data();
    pass.CmdListsCount = static_cast<int>(drawn.size());
    if (!drawn.empty()) imgui_gl_render(&pass);
    for (int n = 0; n < dd.CmdListsCount; ++n) {
        ImDrawList* dl = dd.CmdLists[n];
        dl->CmdBuffer.swap(commands[static_cast<size_t>(n)]);
        dl->IdxBuffer.swap(indices[static_cast<size_t>(n)]);
    }
}

// The frame's pixels: the backdrop, the views flagged, ImGui's draw data; everywhere (full)
// or only inside the damage rectangles.
void Compositor::paint(const FrameInput& in, bool full, const std::vector<PixelRect>& damage,
                       std::array<bool, 2> views) {
    // The whole framebuffer is cleared at once (software GL clears a whole buffer without
    // shading a pixel; a scissored clear is a drawn quad), then the small menu bar; the views
    // clear their own rectangles. A frame that draws only what changed clears just those
    // rectangles.
    const Backdrop& bd = in.backdrop;
    const int fb_h = in.fb_height;
    const PixelRect bar = to_pixels(bd.bar, fb_h);
    if (full) {
        glClearColor(bd.colour[0], bd.colour[1], bd.colour[2], 1);
        glDisable(GL_SCISSOR_TEST);  // the whole buffer, whatever the last frame left on
        glClear(GL_COLOR_BUFFER_BIT);
        clear_pixels(bar, bd.bar_colour, fb_h);
    } else {
        // Not where a view is drawn again: it clears its own rectangle.
        std::vector<PixelRect> background = damage;
        for (size_t v = 0; v < 2; ++v) {
            if (!views[v]) continue;
            std::vector<PixelRect> rest;
            for (const PixelRect& r : background)
                for (const PixelRect& p : subtract(r, to_pixels(in.views[v].viewport, fb_h))) rest.push_back(p);
            background.swap(rest);
        }
        for (const PixelRect& r : background) {
            clear_pixels(r, bd.colour, fb_h);
            clear_pixels(r.intersection(bar), bd.bar_colour, fb_h);
        }
    }
    draw_views(in, views);
    if (in.after_views) in.after_views();
    if (in.ui) {
        if (full)
            imgui_gl_render(in.ui);
        else
            render_ui_in(*in.ui, damage);
    }
    if (in.after_ui) in.after_ui();
}

// Each view from its cached picture when that is still what it shows, else rendered. A
// picture is kept once the view renders the same twice running: while a drag or an orbit
// changes it every frame, a copy would only cost (on software GL a copy of the pixels costs
// about half a render).
void Compositor::draw_views(const FrameInput& in, std::array<bool, 2> views) {
    for (size_t v = 0; v < 2; ++v) {
        if (!views[v]) continue;
        ViewCache& cache = cache_[v];
        const ViewKey& key = in.views[v];
        if (cache.holds(key)) {
            cache.draw();
            continue;
        }
        ++counters_.view_renders;
        // Only a part of the view: the rest of it on screen is this picture already.
        const std::optional<PixelRect>& part = scissor_[v];
        std::optional<Viewport> scissor;
        if (part) {
            scissor = to_viewport(*part, in.fb_height);
            ++counters_.view_parts;
        }
        const ViewKey drawn = painter_.render_view(key, scissor);
        if (part) {
            // What is outside the part still has the last frame's UI over it: not a picture to keep.
            last_rendered_[v].reset();
        } else if (last_rendered_[v] && *last_rendered_[v] == drawn) {
            cache.store(drawn);
            last_rendered_[v].reset();
        } else {
            last_rendered_[v] = drawn;
        }
    }
}

}  // namespace gt::ui
