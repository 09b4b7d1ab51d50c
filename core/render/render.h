// render.h: the render core. Draws the screen-space view (what the camera sees) and the
// world-space view (the scene from outside: eye, frustum, light, axes, model) into whatever
// GL compatibility context is current: the GLFW window or an OSMesa buffer.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/code/gl_calls.h"
#include "core/models/mesh.h"
#include "core/state/scene.h"
#include "core/render/mesh_cache.h"
#include "core/render/views.h"
#include "core/shader/student_program.h"

namespace gt {

// Builds and caches GPU-side geometry (buffer objects) per model; one per GL context.
class Renderer {
public:
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // The mesh for a model choice, loaded once and cached (the last few drawn: mesh_cache.h).
    // Throws ModelError.
    const Mesh& mesh(const ModelChoice& m);
    // How many models the cache holds now.
    std::size_t cached_models() const { return cache_.size(); }
    // Whether the cache holds the mesh for this choice now (mesh() would not load it).
    bool holds(const ModelChoice& m) const;
    // Takes a mesh loaded elsewhere (off the UI thread, core/jobs/background_job.h) for this
    // choice and uploads it, as mesh() would have after loading it; the mesh that follows is
    // this one. With the context current.
    const Mesh& adopt(const ModelChoice& m, Mesh mesh);


    // Clears the viewport with the scene's clear colour and draws what the scene's camera sees.
    void draw_screen_view(const Scene& s, const Viewport& vp);
    // The scene from outside: axes, the eye and its frustum, the light(s), the model.
    // screen_aspect: the screen view's width / height, for the frustum drawn.
    void draw_world_view(const Scene& s, const Viewport& vp, const WorldCamera& cam,
                         float screen_aspect = 1.0f, bool show_model = true);

    // While set, a view draws only inside this rectangle of its viewport (GL window
    // coordinates); its other pixels are left as they are.
    void set_scissor(const std::optional<Viewport>& r) { scissor_ = r; }

    // Drops cached geometry and programs (call with the owning context current).
    void clear_cache();
    // Changes whenever the programs or cached geometry change (new shader sources, a cleared
    // cache): pictures drawn under another generation may differ.
    unsigned generation() const { return generation_ + student_.generation(); }

    // The per-pixel Phong program, built on first use. 0 when it failed to compile or link:
    // Phong calls then fall back to fixed function and phong_log() says why.
    unsigned phong_program();
    const std::string& phong_log() const { return phong_log_; }
    // Replaces the shader sources (the shader panel; tests of the failure path).
    void set_phong_sources(std::string vertex, std::string fragment);
    std::string phong_vertex_source() const { return phong_vs_; }
    std::string phong_fragment_source() const { return phong_fs_; }

    // The student's program for this shader (the scene's `shader`), built when its source
    // changes; while it does not build, the last one that did draws (StudentPrograms).
    StudentPrograms::Drawn student_program(const StudentShader& shader);
    // What draws in place of a student's shader that does not build (StudentPrograms).
    void set_student_fallback(const StudentShader& instead) { student_.set_fallback(instead); }
    // A GLSL literal being dragged (StudentPrograms::set_live_literal).
    void set_student_live_literal(std::optional<StudentPrograms::LiveLiteral> live) {
        student_.set_live_literal(std::move(live));
    }

    // The command list the screen view executes for this viewport (what the echo shows).
    static std::vector<GlCall> screen_calls(const Scene& s, const Viewport& vp);

private:
    unsigned phong_program_ = 0;
    unsigned generation_ = 0;
    StudentPrograms student_;
    bool phong_tried_ = false;
    std::optional<Viewport> scissor_;
    std::string phong_log_;
    std::string phong_vs_, phong_fs_;
    struct Entry;
    static void delete_lists(const std::unique_ptr<Entry>& e);  // an entry's buffer objects
    MeshCache<std::unique_ptr<Entry>> cache_;
    Entry& entry(const ModelChoice& m);
    Entry& add_entry(const std::string& key, Mesh mesh);
};

}  // namespace gt
