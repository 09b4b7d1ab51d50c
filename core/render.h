// render.h: the render core. Draws the screen-space view (what the camera sees) and the
// world-space view (the scene from outside: eye, frustum, light, axes, model) into whatever
// GL compatibility context is current: the GLFW window or an OSMesa buffer.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gl_calls.h"
#include "mesh.h"
#include "scene.h"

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

// Builds and caches GPU-side geometry (display lists) per model; one per GL context.
class Renderer {
public:
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // The mesh for a model choice, loaded once and cached. Throws ModelError.
    const Mesh& mesh(const ModelChoice& m);

    // Clears the viewport with the scene's clear colour and draws what the scene's camera sees.
    void draw_screen_view(const Scene& s, const Viewport& vp);
    // The scene from outside: axes, the eye and its frustum, the light(s), the model.
    // screen_aspect: the screen view's width / height, for the frustum drawn.
    void draw_world_view(const Scene& s, const Viewport& vp, const WorldCamera& cam,
                         float screen_aspect = 1.0f, bool show_model = true);

    // Drops cached geometry and programs (call with the owning context current).
    void clear_cache();
    // Changes whenever the programs or cached geometry change (new shader sources, a cleared
    // cache): pictures drawn under another generation may differ.
    unsigned generation() const { return generation_; }

    // The per-pixel Phong program, built on first use. 0 when it failed to compile or link:
    // Phong calls then fall back to fixed function and phong_log() says why.
    unsigned phong_program();
    const std::string& phong_log() const { return phong_log_; }
    // Replaces the shader sources (the shader panel; tests of the failure path).
    void set_phong_sources(std::string vertex, std::string fragment);
    std::string phong_vertex_source() const { return phong_vs_; }
    std::string phong_fragment_source() const { return phong_fs_; }

    // The command list the screen view executes for this viewport (what the echo shows).
    static std::vector<GlCall> screen_calls(const Scene& s, const Viewport& vp);

private:
    unsigned phong_program_ = 0;
    unsigned generation_ = 0;
    bool phong_tried_ = false;
    std::string phong_log_;
    std::string phong_vs_, phong_fs_;
    struct Entry;
    std::map<std::string, std::unique_ptr<Entry>> cache_;
    Entry& entry(const ModelChoice& m);
};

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

}  // namespace gt
