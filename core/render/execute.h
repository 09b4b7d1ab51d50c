// execute.h: runs a GL command list in the current context. The only place lighting state
// reaches GL.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/code/gl_calls.h"
#include "core/lighting/reference_lighting.h"

namespace gt {

struct ExecuteOptions {
    // For the world-space view: skip the Projection section, and make every modelview
    // glLoadIdentity load this matrix instead, world_camera * inverse(scene_view), so that the
    // scene's own gluLookAt then yields the world camera and light positions given in the
    // scene's eye space land where they really are.
    std::optional<glm::mat4> modelview_base;
    bool skip_projection = false;
    bool skip_setup = false;  // glClearColor etc.
    // What draw_model() draws (the renderer's model buffers); nothing when unset.
    std::function<void()> draw_model;
    // The per-pixel Phong program (0: not available, so its calls fall back to fixed function).
    unsigned phong_program = 0;
    // The student's program (core/shader/student_program.h); 0 likewise.
    unsigned student_program = 0;
};

void execute(const std::vector<GlCall>& calls, const ExecuteOptions& opt = {});

// What executing `calls` in a fresh context leaves in GL's lighting state, computed on the CPU
// call by call as GL computes it: every glLightfv(GL_POSITION / GL_SPOT_DIRECTION) is multiplied
// by the modelview current when it runs, whatever pushes, rotations or gluLookAt came before.
// The inspector and the reference read lights from here, so they cannot drift from the render.
struct TracedGlState {
    std::array<EyeLight, kMaxLights> lights{};  // GL's defaults where the list sets nothing
    Material front{}, back{};
    LightModel light_model{};
    ShadeModel shade_model = ShadeModel::Smooth;
    bool normalize = false;
    bool lighting = false;          // glEnable(GL_LIGHTING)
    glm::vec4 color{1, 1, 1, 1};    // glColor3f: what an unlit vertex has
    bool per_pixel = false;         // the Phong program is in use (glUseProgram)
    // The matrices in effect at the first draw_model() (identity when nothing is drawn).
    glm::mat4 projection{1.0f}, modelview{1.0f};
    bool draws_model = false;
};
TracedGlState trace_gl_state(const std::vector<GlCall>& calls);

// Fixed function's state, one call at a time: the matrix stacks and everything the lighting
// equation reads. trace_gl_state runs a whole list through it; the GLSL 3.30 emulator
// (core/render/gl33.h) runs a list through it and uploads what it holds at each draw_model().
// Matrices are built as GL builds them (glmath.h), in float.
class GlStateTracker {
public:
    // modelview_base: what a modelview glLoadIdentity loads, as ExecuteOptions::modelview_base.
    explicit GlStateTracker(std::optional<glm::mat4> modelview_base = std::nullopt);
    void apply(const GlCall& c);
    // glLoadMatrixf on the projection stack (the world view's own projection).
    void load_projection(const glm::mat4& m);
    // The state now; its projection and modelview are the current tops of the stacks.
    const TracedGlState& state() const { return st_; }
    // Changes the current material as glMaterialfv(face, ...) would (an OBJ group's material).
    void set_material(uint32_t face, const Material& m);

private:
    TracedGlState st_;
    std::vector<glm::mat4> modelview_{glm::mat4(1.0f)}, projection_{glm::mat4(1.0f)};
    std::optional<glm::mat4> modelview_base_;
    uint32_t matrix_mode_;
    glm::mat4& top();
};

}  // namespace gt
