// compositor.h: what a frame draws again, apart from what the UI shows.
//
// Demonstrates a frame compositor with a narrow interface. Its owner (TutorApp, or a test)
// builds ImGui's frame, then tells it what each 3D view shows (a ViewKey: the scene, its
// camera, its viewport) and how to render one (a ViewPainter), what lies under the windows
// (the backdrop's cleared colours) and hands it ImGui's draw data. The compositor decides:
// nothing when the frame is the one on screen; else, when the framebuffer keeps its pixels,
// only the damaged rectangles (ImGui's changed tiles, ui/frame/damage.h; the views' changed
// parts, ui/frame/view_parts.h), each view drawn from its cached picture when it still
// shows it (ui/frame/view_cache.h). It knows no menus, panels or tutors; may touch GL and
// ImGui's renderer backend, nothing else.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "core/render/render.h"
#include "ui/frame/damage.h"
#include "ui/frame/view_cache.h"
#include "ui/frame/view_parts.h"

struct ImDrawData;

namespace gt::ui {

// How the views are rendered: the compositor's one way to the render core.
class ViewPainter {
  public:
    virtual ~ViewPainter() = default;
    // Renders the view `key` describes into key.viewport of the current framebuffer; only
    // inside `scissor` (GL window coordinates) when set. Returns the key of what was drawn:
    // `key`, with the renderer's generation after the render and what in fact drew it.
    virtual ViewKey render_view(const ViewKey& key, const std::optional<Viewport>& scissor) = 0;
    // The model's bounding box in object coordinates (the model was loaded for a view drawn
    // with it). May throw ModelError: the view is then drawn whole.
    virtual Box model_box(const ModelChoice& model) = 0;
};

// What lies under ImGui's windows and the views: cleared, not drawn (on software GL a
// blended quad over a third of the window costs more than the rest of the frame).
struct Backdrop {
    std::array<float, 4> colour{};      // the window's background, everywhere
    std::array<float, 4> bar_colour{};  // the menu bar's, over `bar`
    Viewport bar{};                     // GL window coordinates
    Viewport panel{};                   // the command window: when it moves, all is drawn again
};

// One frame, as the owner built it.
struct FrameInput {
    int fb_width = 1, fb_height = 1;
    std::array<ViewKey, 2> views{};  // screen, world: what each shows, and where (key.viewport)
    Backdrop backdrop{};
    ImDrawData* ui = nullptr;        // ImGui::GetDrawData() after ImGui::Render()
    // Pixels are to be read back this frame: it is drawn, and the screen view whole.
    bool readback_due = false;
    // Called in every frame drawn: after the views (before ImGui draws over them) and after
    // ImGui, the moments to read pixels back.
    std::function<void()> after_views, after_ui;
};

// What the compositor has done, for tests and the layout JSON.
struct FrameCounters {
    int frames_drawn = 0;    // frames that changed the framebuffer
    int view_renders = 0;    // views rendered (not drawn from the view cache)
    int partial_frames = 0;  // frames that drew only what changed
    int view_parts = 0;      // views drawn only where their lighting or overlay changed
};

class Compositor {
  public:
    // preserved_framebuffer: the framebuffer keeps each frame's pixels until the next one
    // draws (glXCopySubBufferMESA, an offscreen context), so a frame may draw only the damage.
    // skip_unchanged: a frame identical to the one on screen draws nothing (a window);
    // otherwise every frame draws (offscreen users that read each frame's pixels).
    Compositor(ViewPainter& painter, bool preserved_framebuffer, bool skip_unchanged);
    ~Compositor();  // with the GL context current: deletes the cached pictures
    Compositor(const Compositor&) = delete;
    Compositor& operator=(const Compositor&) = delete;

    // Draws what changed since the last frame drawn. Returns whether the platform should
    // present: false when nothing was drawn and skip_unchanged is set.
    bool draw(const FrameInput& in);
    // The last frame drawn again, whole: the backdrop cleared, both views rendered afresh,
    // all of `ui` (tests compare it with a frame that drew only what changed).
    void redraw_whole(ImDrawData* ui);

    // The framebuffer's pixels were lost (exposed, resized, a new font texture): the next
    // frame draws whole.
    void invalidate() { force_full_ = true; }
    // Forget the views' pictures: the next frame renders them afresh.
    void invalidate_views();
    const ViewCache& view_cache(bool world) const { return cache_[world ? 1 : 0]; }
    // Where the last frame drawn changed the framebuffer, GL window coordinates; the whole of
    // it unless the framebuffer is preserved. Empty when nothing changed.
    const std::vector<Viewport>& damage() const { return damage_gl_; }
    const FrameCounters& counters() const { return counters_; }

  private:
    // The views to draw and the rectangles to draw again; full: everything (one rectangle).
    std::vector<PixelRect> find_damage(const FrameInput& in, bool& full, std::array<bool, 2>& views);
    void paint(const FrameInput& in, bool full, const std::vector<PixelRect>& damage, std::array<bool, 2> views);
    void draw_views(const FrameInput& in, std::array<bool, 2> views);
    void render_ui_in(ImDrawData& dd, const std::vector<PixelRect>& rects) const;

    ViewPainter& painter_;
    bool preserve_ = false, skip_unchanged_ = false;
    bool force_full_ = true;
    UiDamage ui_damage_;
    size_t last_backdrop_ = 0, last_ui_ = 0;  // signatures of the last frame drawn
    std::optional<FrameInput> last_;          // the last frame drawn (its views, backdrop, size)
    std::array<ViewCache, 2> cache_;          // screen, world
    std::array<std::optional<ViewKey>, 2> last_rendered_;  // rendered once, not yet kept
    // Screen, world: set when this frame draws the view only inside this rectangle.
    std::array<std::optional<PixelRect>, 2> scissor_;
    std::vector<Viewport> damage_gl_;
    FrameCounters counters_;
};

}  // namespace gt::ui
