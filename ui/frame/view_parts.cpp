// view_parts.cpp: see view_parts.h.
#include "view_parts.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/render/execute.h"
#include "core/render/views.h"

namespace gt::ui {

namespace {

// The pixels of the viewport that points under `m` (to clip coordinates) may reach, `margin`
// more on each side, clipped to the viewport; unset when a point is behind the eye (the
// projection of a line or a box through it then bounds nothing).
std::optional<PixelRect> projected(const glm::mat4& m, const std::vector<glm::vec3>& points, const Viewport& vp,
                                   float margin, int fb_h) {
    float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;  // GL window coordinates
    for (const glm::vec3& p : points) {
        const glm::vec4 c = m * glm::vec4(p, 1);
        if (!(c.w > 1e-6f)) return std::nullopt;
        const float x = static_cast<float>(vp.x) + (c.x / c.w + 1) * 0.5f * static_cast<float>(vp.width);
        const float y = static_cast<float>(vp.y) + (c.y / c.w + 1) * 0.5f * static_cast<float>(vp.height);
        if (!std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
    if (points.empty()) return PixelRect{};
    const auto clamp = [](float v, int lo, int hi) {
        return static_cast<int>(std::clamp(v, static_cast<float>(lo), static_cast<float>(hi)));
    };
    const int gx0 = clamp(std::floor(x0 - margin), vp.x, vp.x + vp.width);
    const int gx1 = clamp(std::ceil(x1 + margin), vp.x, vp.x + vp.width);
    const int gy0 = clamp(std::floor(y0 - margin), vp.y, vp.y + vp.height);
    const int gy1 = clamp(std::ceil(y1 + margin), vp.y, vp.y + vp.height);
    return PixelRect{gx0, fb_h - gy1, gx1, fb_h - gy0};
}

// The model's pixels in the view drawn for k: its box under the matrices in effect where the
// view's command list draws it (the world view's: under the world camera, as
// Renderer::draw_world_view runs the list). Empty when the list draws no model.
std::optional<PixelRect> model_pixels(const ViewKey& k, const Box& box, int fb_h) {
    const Viewport& vp = k.viewport;
    Scene s = k.scene;
    if (k.world && s.shading == Shading::Split) s.shading = Shading::FixedFunction;
    if ((k.world && !k.show_model) || box.empty()) return PixelRect{};
    const std::vector<GlCall> calls = screen_calls(s, vp);
    glm::mat4 m(1.0f);
    bool drawn = false;
    if (k.world) {
        GlStateTracker t(k.camera.view() * glm::inverse(view_matrix(s.camera)));
        t.load_projection(k.camera.projection(static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1))));
        for (const GlCall& c : calls) {
            if (c.section == GlSection::Projection) continue;
            t.apply(c);
            if (c.fn == GlFn::DrawModel) {
                m = t.state().projection * t.state().modelview;
                drawn = true;
                break;
            }
        }
    } else {
        const TracedGlState gl = trace_gl_state(calls);
        m = gl.projection * gl.modelview;
        drawn = gl.draws_model;
    }
    if (!drawn) return PixelRect{};
    std::vector<glm::vec3> corners;
    for (int i = 0; i < 8; ++i)
        corners.emplace_back(i & 1 ? box.hi.x : box.lo.x, i & 2 ? box.hi.y : box.lo.y, i & 4 ? box.hi.z : box.lo.z);
    return projected(m, corners, vp, 2 + std::ceil(k.line_width), fb_h);
}

PixelRect join(const PixelRect& a, const PixelRect& b) { return a.empty() ? b : b.empty() ? a : a.united(b); }

}  // namespace

std::optional<PixelRect> changed_view_part(const ViewKey& now, const Box& now_box, const ViewKey& before,
                                           const Box& before_box, int fb_h) {
    if (now.world != before.world || now.gl33 || before.gl33 || now.viewport != before.viewport ||
        now.line_width != before.line_width || now.scene.clear_color != before.scene.clear_color)
        return std::nullopt;
    // An exercise's picture beside the target changes as the student's does, unless the
    // comparison changed or the student's picture is not at the view's own size (side by side).
    if (now.compare != before.compare) return std::nullopt;
    if (now.compare && now.compare->mode == CompareMode::SideBySide && !now.world) {
        // Side by side: the student's picture is a view of its own in the left half; the
        // target's half does not change.
        ViewKey a = now, b = before;
        a.compare.reset();
        b.compare.reset();
        a.viewport = b.viewport = compare_student_part(*now.compare, now.viewport);
        return changed_view_part(a, now_box, b, before_box, fb_h);
    }
    // The split view scissors its halves itself; the world view draws the fixed-function half.
    if (!now.world && (now.scene.shading == Shading::Split || before.scene.shading == Shading::Split))
        return std::nullopt;
    if (now.world && (!(now.camera == before.camera) || now.screen_aspect != before.screen_aspect ||
                      now.show_model != before.show_model))
        return std::nullopt;
    const std::optional<PixelRect> a = model_pixels(now, now_box, fb_h), b = model_pixels(before, before_box, fb_h);
    if (!a || !b) return std::nullopt;
    PixelRect part = join(*a, *b);
    if (!now.world) return part;
    // The overlay's batches that differ (a light's marker, drop line and cone), where they were
    // and where they are. The others are drawn the same into the same pixels.
    const std::vector<OverlayBatch> on = world_overlay(now.scene, now.screen_aspect);
    const std::vector<OverlayBatch> ob = world_overlay(before.scene, before.screen_aspect);
    const Viewport& vp = now.viewport;
    const glm::mat4 m =
        now.camera.projection(static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1))) *
        now.camera.view();
    for (size_t i = 0; i < std::max(on.size(), ob.size()); ++i) {
        if (i < on.size() && i < ob.size() && on[i] == ob[i]) continue;
        for (const std::vector<OverlayBatch>* o : {&on, &ob}) {
            if (i >= o->size()) continue;
            const OverlayBatch& batch = (*o)[i];
            const float margin = 2 + std::ceil(std::max(batch.point_size * 0.5f, now.line_width));
            const std::optional<PixelRect> p = projected(m, batch.vertices, vp, margin, fb_h);
            if (!p) return std::nullopt;
            part = join(part, *p);
        }
    }
    return part;
}

}  // namespace gt::ui
