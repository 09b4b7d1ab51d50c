// render.h: the render core. Draws the screen-space view (what the camera sees) and the
// world-space view (the scene from outside: eye, frustum, light, axes, model) into whatever
// GL compatibility context is current: the GLFW window or an OSMesa buffer.
#pragma once

#include <map>
#include <memory>
#include <string>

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
    glm::mat4 view() const;
};

struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;  // GL window coordinates (origin bottom left)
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
                         float screen_aspect = 1.0f);

    // Drops cached geometry (call with the owning context current).
    void clear_cache();

private:
    struct Entry;
    std::map<std::string, std::unique_ptr<Entry>> cache_;
    Entry& entry(const ModelChoice& m);
    void draw_mesh(const Scene& s, Entry& e, bool use_obj_materials);
};

// The scene camera's viewing matrix (gluLookAt) and projection (gluPerspective).
glm::mat4 view_matrix(const Camera& c);
glm::mat4 projection_matrix(const Camera& c, float aspect);

}  // namespace gt
