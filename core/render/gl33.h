// gl33.h: the fixed-function pipeline emulated in GLSL 3.30 core: the bridge from the
// glLightfv / glMaterialfv code the tutor teaches to the shaders students write next.
//
// It is driven by the same lowered command list as the fixed-function executor (gl_calls.h):
// GlStateTracker follows the calls as GL does (matrix stacks; each light's position and spot
// direction multiplied by the modelview in effect when its glLightfv ran; front and back
// materials; the light model; shade model; GL_NORMALIZE; glColor), and at each draw_model() the
// state is uploaded as uniforms and the model is drawn from a vertex buffer. One program does
// it all, from one GLSL source: a lighting function shared by
//   - the vertex shader, which evaluates it per vertex (Gouraud; GL_FLAT through `flat`
//     outputs, which take the provoking, last, vertex of each triangle, as GL_FLAT does), and
//   - the fragment shader, which evaluates it per pixel (Phong) when `per_pixel` is set.
// Raster state (clear, depth test, polygon mode and offset, scissor) goes to GL as it is.
//
// The uniforms are named after the C arrays of the fixed-function program (light_pos,
// material_Kd, ...): index i of a light_ uniform is GL_LIGHTi, index 0 of a material_ uniform
// GL_FRONT and 1 GL_BACK. The code exporter (export.h, format gl33) and the window's Shader
// version page print the same names.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/code/gl_calls.h"
#include "core/models/mesh.h"
#include "core/render/views.h"
#include "core/shader/student_program.h"
#include "core/state/scene.h"

namespace gt {

struct TracedGlState;  // core/render/execute.h

// The version line (and precision statements) per target: desktop GLSL 3.30 core, and GLSL ES
// 3.00 for WebGL 2, which takes the same source.
inline constexpr const char* kGlsl330Header = "#version 330 core";
inline constexpr const char* kGlslEs300Header = "#version 300 es\nprecision highp float;\nprecision highp int;";

// The two stages' GLSL, starting with `version_line` (desktop: "#version 330 core"); the lighting
// function and the uniforms it reads come first in both.
std::string gl33_vertex_source(const std::string& version_line = kGlsl330Header);
std::string gl33_fragment_source(const std::string& version_line = kGlsl330Header);
// The shared part alone (uniforms and lit_color), as the Shader version page shows it first,
// and each stage's own part (what follows it in that stage).
const char* gl33_lighting_source();
const char* gl33_vertex_main();
const char* gl33_fragment_main();
// The world view's overlay program (unlit lines and points), after the same version line.
const char* gl33_overlay_vertex_main();
const char* gl33_overlay_fragment_main();

// Draws with the emulator in the current context, which must offer GLSL 3.30 (a 3.3 core
// context, or a compatibility context of 3.0 or later with GLSL 3.30).
// Whether this build's GL has glPolygonMode: desktop GL does; OpenGL ES and WebGL 2 do not.
#ifdef __EMSCRIPTEN__
inline constexpr bool kHasPolygonMode = false;
#else
inline constexpr bool kHasPolygonMode = true;
#endif

class Gl33Renderer {
public:
    // polygon_mode: whether glPolygonMode exists (desktop GL). Without it (OpenGL ES, WebGL)
    // GL_LINE is drawn as each triangle's three edges with GL_LINES, which is what polygon
    // mode GL_LINE rasterises. Without it the shaders are GLSL ES 3.00 (WebGL 2's).
    explicit Gl33Renderer(bool polygon_mode = kHasPolygonMode);
    ~Gl33Renderer();
    Gl33Renderer(const Gl33Renderer&) = delete;
    Gl33Renderer& operator=(const Gl33Renderer&) = delete;

    // The mesh for a model choice, loaded once and cached (the last few drawn: mesh_cache.h).
    // Throws ModelError.
    const Mesh& mesh(const ModelChoice& m);
    // How many models the cache holds now.
    std::size_t cached_models() const;
    // Whether the cache holds the mesh for this choice now (mesh() would not load it).
    bool holds(const ModelChoice& m) const;
    // Takes a mesh loaded elsewhere (off the UI thread, core/jobs/background_job.h) for this
    // choice and uploads it, as mesh() would have after loading it; the mesh that follows is
    // this one. With the context current.
    const Mesh& adopt(const ModelChoice& m, Mesh mesh);


    // What Renderer::draw_screen_view draws, drawn by the emulator: the viewport cleared with
    // the scene's clear colour and the model lit by its command list. Throws ModelError for a
    // model that does not load, std::runtime_error when the program does not build (log()).
    void draw_screen_view(const Scene& s, const Viewport& vp);
    // What Renderer::draw_world_view draws: the scene's lighting under the orbiting camera,
    // then the overlay of views.h (axes, eye, frustum, lights), unlit.
    void draw_world_view(const Scene& s, const Viewport& vp, const WorldCamera& cam, float screen_aspect = 1.0f,
                         bool show_model = true);

    // The compiler's and linker's messages of the last build; empty when it built cleanly.
    const std::string& log() const { return log_; }
    // The messages of the per-vertex programs specialised to a state drawn (gl33_variant.h) that
    // did not build, each state then drawn by the unspecialised program (the same pixels,
    // slower on software GL); empty when every one built.
    const std::string& variant_log() const;
    // Builds the program if it is not built yet; false (and log()) when it fails.
    bool ready();

    // Replaces the shader sources (tests: a deliberately wrong emulator must fail the truth test).
    void set_sources(std::string vertex, std::string fragment);
    const std::string& vertex_source() const { return vs_; }
    const std::string& fragment_source() const { return fs_; }
    // The program (0 when it does not build), as Renderer::phong_program: the emulator is the
    // per-pixel program too (its per_pixel uniform).
    unsigned program();
    // Renderer's names for the per-pixel program, so that the UI takes either renderer.
    unsigned phong_program() { return program(); }
    const std::string& phong_log() const { return log_; }
    std::string phong_vertex_source() const { return vs_; }
    std::string phong_fragment_source() const { return fs_; }
    // Changes whenever the program, a student's program or cached geometry change, as
    // Renderer::generation().
    unsigned generation() const;

    // As Renderer::student_program: the student's shader of the lecture's dialect translated to
    // this renderer's GLSL (core/shader/glsl_translate.h), its built-ins uploaded from the
    // command list's state at each draw (gl33_student.cpp); its diagnostics at the student's
    // lines, as the desktop's. Programs are held as StudentPrograms holds them.
    StudentPrograms::Drawn student_program(const StudentShader& shader);
    // What draws in place of a student's shader that does not build (StudentPrograms).
    void set_student_fallback(const StudentShader& instead);
    // As Renderer's: a GLSL literal being dragged. Not taken here yet: each value the drag
    // reaches is translated and compiled as any other source is.
    void set_student_live_literal(std::optional<StudentPrograms::LiveLiteral>) {}

    // As Renderer::set_scissor: while set, a view draws only inside this rectangle.
    void set_scissor(const std::optional<Viewport>& r) { scissor_ = r; }

    // Drops buffers and the program (call with the owning context current).
    void clear_cache();

private:
    struct Gpu;  // the programs, their uniform locations, one vertex array per mesh
    std::unique_ptr<Gpu> gpu_;
    std::string log_;
    std::string vs_, fs_;
    bool tried_ = false;
    bool polygon_mode_ = true;
    std::optional<Viewport> scissor_;
    unsigned generation_ = 0;
    struct MeshBuffers;
    static void delete_buffers(const MeshBuffers& b);  // a mesh's vertex array and buffers
    MeshBuffers& buffers(const ModelChoice& m);
    MeshBuffers& add_buffers(const ModelChoice& m, const std::string& key, Mesh mesh);
    MeshBuffers& begin(const Scene& s, const Viewport& vp);  // the program built, a fresh raster state
    // Draws `calls` (s lowered) into the viewport vp that begin() set up.
    void run(const Scene& s, const Viewport& vp, const std::vector<GlCall>& calls, MeshBuffers& mb,
             std::optional<glm::mat4> modelview_base, const glm::mat4* projection, bool draw_model);
    void draw_overlay(const std::vector<OverlayBatch>& batches, const glm::mat4& view_projection);
    // The students' programs (gl33_student.cpp).
    struct Students;
    struct StudentsDeleter {
        void operator()(Students* s) const;
    };
    std::unique_ptr<Students, StudentsDeleter> students_;
    void make_students();
    void clear_students();
    // Whether a student's program reads the emulator's own uniforms (a #version 330 shader, the
    // Shader version's names) rather than the lecture's built-ins.
    bool student_takes_emulator_uniforms(unsigned program) const;
    // The lecture's built-ins for this draw (materials_only: after an OBJ group's material), and
    // the command list's glUniform1i calls on the student's program.
    void upload_student(unsigned program, const TracedGlState& st, const std::vector<const GlCall*>& switches,
                        bool materials_only);
};

}  // namespace gt
