// views.h: what both views show, as numbers and geometry, with no GL: the cameras, the
// viewport, the screen view's command list, and the world view's overlay (the eye, its frustum,
// the lights and the axes). The fixed-function Renderer (render.h) and the GLSL emulator
// (gl33.h, the web page's renderer) both draw from these, so the two cannot disagree.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/code/gl_calls.h"
#include "core/state/scene.h"

namespace gt {

// An orbit camera for the world-space view.
struct WorldCamera {
    float yaw = 35;     // degrees about +y
    float pitch = 25;   // degrees above the xz plane
    float distance = 14;
    bool operator==(const WorldCamera&) const = default;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;  // what draw_world_view loads
};

struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;  // GL window coordinates (origin bottom left)
    bool operator==(const Viewport&) const = default;
};

// The tessellation the world view draws the scene's model with, in viewport `vp` under `cam`:
// the scene's own when the model is large there, fewer when it is small (in proportion to its
// size on screen; full from a half-size of 128 pixels), so that a small model is not drawn with
// more triangles than pixels (on software GL each triangle costs about the same, whatever its
// size). The models gltutor tessellates itself, and GLUT's torus with as many sides as keep its
// outline within half a pixel of the circle (never more than the scene's own); a file's model
// is drawn as it is.
int world_view_tessellation(const Scene& s, const Viewport& vp, const WorldCamera& cam);

// The command list the screen view executes for this viewport (what the echo shows).
std::vector<GlCall> screen_calls(const Scene& s, const Viewport& vp);

// The scene camera's viewing matrix (gluLookAt) and projection (gluPerspective).
glm::mat4 view_matrix(const Camera& c);
glm::mat4 projection_matrix(const Camera& c, float aspect);
// The model's rotation (glRotatef x, y, z), and with its glScalef: what the Model section does.
glm::mat4 model_rotation_matrix(const Scene& s);
glm::mat4 model_matrix(const Scene& s);
// Where the world view draws light i's marker, in world coordinates: the eye-space position the
// screen view's command list gives it, taken back through the viewing transform (a directional
// light's marker sits 3 units out along its direction).
glm::vec3 light_marker_position(const Scene& s, int light);
// A light's marker colour in the world view (and in the UI's light buttons): its diffuse hue,
// lifted so that a dim light still shows; grey for a black one (GL's default for lights 1..7).
glm::vec3 light_marker_colour(const Light& l);


// One primitive batch of the world view's unlit overlay, in world coordinates: GL_LINES
// (vertex pairs), GL_LINE_LOOP or GL_POINTS of one colour.
struct OverlayBatch {
    enum class Kind { Lines, LineLoop, Points } kind = Kind::Lines;
    glm::vec3 colour{1.0f};
    float point_size = 1;     // GL_POINTS: glPointSize
    bool depth_write = true;  // false: glDepthMask(GL_FALSE) while drawn
    std::vector<glm::vec3> vertices;
    bool operator==(const OverlayBatch&) const = default;
};
// The overlay in drawing order: axes, the eye and its frustum, each enabled light's marker
// (and a spot's cone). screen_aspect: the screen view's width / height, for the frustum.
std::vector<OverlayBatch> world_overlay(const Scene& s, float screen_aspect);

}  // namespace gt
