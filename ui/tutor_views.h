// tutor_views.h: the window's two 3D views, as the compositor asks for them: what each shows
// for the active tutor (its ViewKey) and how to render one, by the fixed-function renderer or,
// on the Shader version page, by the GLSL 3.30 emulator (ui/frame/compositor.h). Owns both
// renderers; touches GL through them only.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/render/gl33.h"
#include "ui/frame/compositor.h"
#include "ui/lessons/compare_view.h"
#include "ui/view_renderer.h"

namespace gt::ui {

struct TutorState;

class TutorViews : public ViewPainter {
  public:
    ~TutorViews() override;  // with the GL context current

    ViewRenderer& renderer() { return renderer_; }
    // A mesh loaded off the UI thread (ui/shell/background_loads.h), uploaded now; the views
    // draw it from the next frame on.
    const Mesh& adopt(const ModelChoice& m, Mesh mesh) { return renderer_.adopt(m, std::move(mesh)); }
    // An exercise's screen view: the student's picture compared with the target's.
    const CompareView& compare_view() const { return compare_; }
    // The screen view is drawn by the shader version's own shaders (its page is shown), unless
    // they do not build here: fixed function draws then, for good.
    bool screen_by_gl33(bool shader_page) const { return shader_page && !gl33_failed_; }
    // What a view shows for this tutor; screen, world: the two views' viewports this frame.
    ViewKey key(bool world, const TutorState& ts, const Viewport& screen, const Viewport& world_vp, float line_width,
                bool shader_page);
    // The two views rendered directly, no cache (the benchmark's baseline).
    void draw_both(const TutorState& ts, const Viewport& screen, const Viewport& world, float line_width);
    // Why the shader version's screen view fell back to fixed function, once; else "".
    std::string take_note() { return std::exchange(note_, {}); }

    ViewKey render_view(const ViewKey& key, const std::optional<Viewport>& scissor) override;
    Box model_box(const ModelChoice& model) override;

  private:
    ViewRenderer renderer_;
    Gl33Renderer gl33_;
    CompareView compare_;
    bool gl33_failed_ = false;
    std::string note_;
    std::vector<std::pair<ModelChoice, Box>> model_boxes_;  // of the models drawn lately
};

}  // namespace gt::ui
