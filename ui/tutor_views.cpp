// tutor_views.cpp: see tutor_views.h.
#include "tutor_views.h"

#include <GL/gl.h>

#include "core/models/mesh.h"
#include "core/shader/glsl_source.h"
#include "ui/tutor_app.h"

namespace gt::ui {

TutorViews::~TutorViews() {
    compare_.release();
    renderer_.clear_cache();
}

ViewKey TutorViews::key(bool world, const TutorState& ts, const Viewport& screen, const Viewport& world_vp,
                        float line_width, bool shader_page) {
    ViewKey k;
    k.world = world;
    k.scene = ts.scene();
    k.viewport = world ? world_vp : screen;
    k.line_width = line_width;
    k.renderer_generation = renderer_.generation();
    // A student's GLSL 3.30 program reads the Shader version's uniforms, which only the emulator
    // sets: the emulator draws the screen view for it too.
    const StudentShader& sh = ts.scene().shader;
    const bool core330 = sh.active() && glsl_dialect(sh.fragment) == GlslDialect::Core330;
    k.gl33 = !world && screen_by_gl33(shader_page || core330);
    if (world) {
        k.camera = ts.world_camera;
        k.screen_aspect = static_cast<float>(screen.width) / static_cast<float>(screen.height);
        k.show_model = ts.show_model_in_world;
    }
    return k;
}

void TutorViews::draw_both(const TutorState& ts, const Viewport& screen, const Viewport& world, float line_width) {
    // Lecture: lines a projector does not wash out (the render core leaves the width alone).
    glLineWidth(line_width);
    renderer_.draw_screen_view(ts.scene(), screen);
    renderer_.draw_world_view(ts.scene(), world, ts.world_camera,
                              static_cast<float>(screen.width) / static_cast<float>(screen.height),
                              ts.show_model_in_world);
}

ViewKey TutorViews::render_view(const ViewKey& key, const std::optional<Viewport>& scissor) {
    glLineWidth(key.line_width);
    bool drawn_by_gl33 = false;
    if (key.gl33) {
        try {
            // A model loaded off the UI thread is adopted by the main renderer: the emulator
            // takes a copy rather than reading the file again here.
            if (!gl33_.holds(key.scene.model) && renderer_.holds(key.scene.model))
                gl33_.adopt(key.scene.model, renderer_.mesh(key.scene.model));
            gl33_.draw_screen_view(key.scene, key.viewport);
            drawn_by_gl33 = true;
        } catch (const ModelError&) {
            throw;
        } catch (const std::exception& e) {
            gl33_failed_ = true;  // no GLSL 3.30 here: fixed function draws from now on
            note_ = std::string("The shader version's screen view is drawn by fixed function: ") + e.what();
        }
    }
    // The compositor never asks for a part of the GLSL 3.30 view (ui/frame/view_parts.h).
    if (!drawn_by_gl33) renderer_.set_scissor(scissor);
    if (key.world)
        renderer_.draw_world_view(key.scene, key.viewport, key.camera, key.screen_aspect, key.show_model);
    else if (key.compare && !drawn_by_gl33)
        compare_.draw(renderer_, key.scene, *key.compare, key.viewport, scissor);
    else if (!drawn_by_gl33)
        renderer_.draw_screen_view(key.scene, key.viewport);
    renderer_.set_scissor(std::nullopt);
    // The render may have built a program or geometry: key it by what it was drawn with.
    ViewKey drawn = key;
    drawn.renderer_generation = renderer_.generation();
    drawn.gl33 = drawn_by_gl33;
    return drawn;
}

// The model's box, kept for the models drawn lately.
Box TutorViews::model_box(const ModelChoice& m) {
    for (const auto& [model, box] : model_boxes_)
        if (model == m) return box;
    const Box box = mesh_box(renderer_.mesh(m));  // loaded already: a view was drawn with it
    if (model_boxes_.size() >= 4) model_boxes_.erase(model_boxes_.begin());
    model_boxes_.emplace_back(m, box);
    return box;
}

}  // namespace gt::ui
