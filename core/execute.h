// execute.h: runs a GL command list in the current context. The only place lighting state
// reaches GL.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gl_calls.h"
#include "reference_lighting.h"

namespace gt {

struct ExecuteOptions {
    // For the world-space view: skip the Projection section, and make every modelview
    // glLoadIdentity load this matrix instead, world_camera * inverse(scene_view), so that the
    // scene's own gluLookAt then yields the world camera and light positions given in the
    // scene's eye space land where they really are.
    std::optional<glm::mat4> modelview_base;
    bool skip_projection = false;
    bool skip_setup = false;  // glClearColor etc.
    // What draw_model() draws (the renderer's display list); nothing when unset.
    std::function<void()> draw_model;
    // The per-pixel Phong program (0: not available, so its calls fall back to fixed function).
    unsigned phong_program = 0;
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
    // The matrices in effect at the first draw_model() (identity when nothing is drawn).
    glm::mat4 projection{1.0f}, modelview{1.0f};
    bool draws_model = false;
};
TracedGlState trace_gl_state(const std::vector<GlCall>& calls);

}  // namespace gt
