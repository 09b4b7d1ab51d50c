// inspector_panel.h: "why is this pixel this colour?", in the window.
//
// Demonstrates checking the picture against the equation live: a click on the model in the
// screen view (a press without a drag, or any press in inspector mode, key i) picks a pixel;
// after the views are drawn the pixel is read back with glReadPixels and core/lighting/inspector.h
// evaluates every term of the lighting equation at the surface point under it. The panel lists
// emission, global ambient, per enabled light the attenuation, spot factor, ambient, diffuse
// and specular, their sum, the colour on screen and the difference, and a cross marks the point.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "core/lighting/inspector.h"
#include "core/render/render.h"
#include "ui/layout.h"

namespace gt::ui {

struct PanelContext;
enum class Key;

class InspectorPanel {
public:
    // The pipeline that drew the pixel, the equation there, and what was read back.
    struct Reading {
        bool hit = false;                          // false: the ray misses the model (background)
        Inspection at;                             // valid when hit
        glm::vec3 sum{0};                          // emission + global ambient + every light's sum, unclamped
        std::array<unsigned char, 4> screen{};     // glReadPixels of the pixel, RGBA
        Shading shading = Shading::FixedFunction;  // per pixel: the split's half, or the fallback
        ShadeModel shade_model = ShadeModel::Smooth;
        PolygonMode polygon_mode = PolygonMode::Fill;
        int pixel_x = 0, pixel_y = 0;  // in the screen view, GL pixels, origin top left
        unsigned lights_enabled = 0;   // bit i: GL_LIGHTi was on
    };

    // The screen view's mouse, called right after the view's InvisibleButton. Returns true
    // when the press is the inspector's (inspector mode): the view must not turn the model.
    bool screen_view_input(PanelContext& c);
    // Picks the pixel under a window point of the screen view (logical coordinates).
    void inspect_at(PanelContext& c, float x, float y);
    // After the views are drawn, before ImGui draws over them: reads the pixel back and
    // evaluates the equation for the scene as drawn.
    void after_draw(PanelContext& c, const Viewport& screen);
    // The panel and the marker.
    void draw(PanelContext& c);
    bool key(Key k);

    bool mode = false;  // i: presses in the screen view inspect instead of turning the model
    bool open() const { return point_.has_value(); }
    void close() {
        point_.reset();
        reading_.reset();
        readback_due_ = false;
    }
    // A pixel was picked and not read back yet: the next frame must draw (after_draw reads it).
    bool readback_due() const { return readback_due_; }
    const std::optional<Reading>& reading() const { return reading_; }
    Rect panel_rect() const { return open() ? panel_rect_ : Rect{}; }
    // The marked point, window coordinates (for tests and layout_json).
    std::optional<std::array<float, 2>> marker(const Rect& screen) const;

private:
    std::optional<std::array<float, 2>> point_;  // in the screen view, as a fraction of its size
    std::optional<Reading> reading_;
    float press_x_ = 0, press_y_ = 0;
    bool moved_ = false;
    bool readback_due_ = false;
    Rect panel_rect_{}, placed_for_{};
    Scene last_scene_;  // what reading_'s equation was evaluated for
    int last_width_ = 0, last_height_ = 0;
};

}  // namespace gt::ui
