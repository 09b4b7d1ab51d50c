// gl33.cpp: the executor of the fixed-function pipeline in GLSL 3.30 core: it runs a command list
// through GlStateTracker and uploads what it holds at each draw (the GLSL: gl33_source.cpp).
#include "core/render/gl33.h"
#include "core/render/gl33_overlay.h"
#include "core/render/gl33_variant.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <unordered_map>
#include <string>
#include <utility>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include "core/models/vertex_order.h"
#include "core/render/back_faces.h"
#include "core/render/execute.h"
#include "core/render/facing_indices.h"
#include "core/render/glmath.h"
#include "core/render/mesh_cache.h"
#include "core/code/export.h"
#include "core/render/phong.h"

namespace gt {

// ---- the executor ---------------------------------------------------------------------------

namespace {

// Uniform locations, looked up once.
struct Locations {
    GLint lighting, color, normalize_normals, per_pixel, flat_shading, local_viewer, two_side, lmodel_Ka;
    GLint modelview, modelview_projection, normal_matrix;
    GLint light_enabled[kMaxLights], light_pos[kMaxLights], light_Ka[kMaxLights], light_Kd[kMaxLights],
        light_Ks[kMaxLights], light_spot_direction[kMaxLights], light_spot_exponent[kMaxLights],
        light_spot_cutoff[kMaxLights], light_Kc[kMaxLights], light_Kl[kMaxLights], light_Kq[kMaxLights];
    GLint material_Ka[2], material_Kd[2], material_Ks[2], material_Ke[2], material_Se[2];
    std::unordered_map<GLint, std::array<float, 16>> last;  // the values set, by location (UniformWriter)

    explicit Locations(GLuint p) {
        auto at = [p](const std::string& n) { return glGetUniformLocation(p, n.c_str()); };
        lighting = at("lighting");
        color = at("color");
        normalize_normals = at("normalize_normals");
        per_pixel = at("per_pixel");
        flat_shading = at("flat_shading");
        local_viewer = at("local_viewer");
        two_side = at("two_side");
        lmodel_Ka = at("lmodel_Ka");
        modelview = at("modelview");
        modelview_projection = at("modelview_projection");
        normal_matrix = at("normal_matrix");
        for (int i = 0; i < kMaxLights; ++i) {
            const std::string k = "[" + std::to_string(i) + "]";
            light_enabled[i] = at("light_enabled" + k);
            light_pos[i] = at("light_pos" + k);
            light_Ka[i] = at("light_Ka" + k);
            light_Kd[i] = at("light_Kd" + k);
            light_Ks[i] = at("light_Ks" + k);
            light_spot_direction[i] = at("light_spot_direction" + k);
            light_spot_exponent[i] = at("light_spot_exponent" + k);
            light_spot_cutoff[i] = at("light_spot_cutoff" + k);
            light_Kc[i] = at("light_Kc" + k);
            light_Kl[i] = at("light_Kl" + k);
            light_Kq[i] = at("light_Kq" + k);
        }
        for (int f = 0; f < 2; ++f) {
            const std::string k = "[" + std::to_string(f) + "]";
            material_Ka[f] = at("material_Ka" + k);
            material_Kd[f] = at("material_Kd" + k);
            material_Ks[f] = at("material_Ks" + k);
            material_Ke[f] = at("material_Ke" + k);
            material_Se[f] = at("material_Se" + k);
        }
    }
};

// Each uniform set only when its value changes: a program keeps its uniforms, and the two
// views draw with the same lights and materials but for their positions and matrices. On
// WebGL each call is a command the GPU process decodes and validates (about 230 in a drag
// move, of which 40 change). A location of -1 (not in the program) is never set.
class UniformWriter {
  public:
    explicit UniformWriter(Locations& u) : last_(u.last) {}
    void i1(GLint at, int v) {
        if (fresh(at, reinterpret_cast<const float*>(&v), 1)) glUniform1i(at, v);
    }
    void f1(GLint at, float v) {
        if (fresh(at, &v, 1)) glUniform1f(at, v);
    }
    void f3(GLint at, const float* v) {
        if (fresh(at, v, 3)) glUniform3fv(at, 1, v);
    }
    void f4(GLint at, const float* v) {
        if (fresh(at, v, 4)) glUniform4fv(at, 1, v);
    }
    void mat3(GLint at, const float* v) {
        if (fresh(at, v, 9)) glUniformMatrix3fv(at, 1, GL_FALSE, v);
    }
    void mat4(GLint at, const float* v) {
        if (fresh(at, v, 16)) glUniformMatrix4fv(at, 1, GL_FALSE, v);
    }

  private:
    // Whether `at` is to be set to these n values (compared bit for bit), remembering them.
    bool fresh(GLint at, const float* v, size_t n) {
        if (at < 0) return false;
        std::array<float, 16> now{};
        std::memcpy(now.data(), v, n * sizeof(float));
        const auto [it, added] = last_.try_emplace(at, now);
        if (!added && std::memcmp(it->second.data(), now.data(), sizeof now) == 0) return false;
        it->second = now;
        return true;
    }
    std::unordered_map<GLint, std::array<float, 16>>& last_;
};

void upload_materials(Locations& u, const TracedGlState& st) {
    UniformWriter w(u);
    const Material* sides[2] = {&st.front, &st.back};
    for (int f = 0; f < 2; ++f) {
        w.f4(u.material_Ka[f], sides[f]->ambient.data());
        w.f4(u.material_Kd[f], sides[f]->diffuse.data());
        w.f4(u.material_Ks[f], sides[f]->specular.data());
        w.f4(u.material_Ke[f], sides[f]->emission.data());
        w.f1(u.material_Se[f], sides[f]->shininess);
    }
}

// Everything fixed function would read at this draw.
void upload(Locations& u, const TracedGlState& st) {
    UniformWriter w(u);
    w.i1(u.lighting, st.lighting);
    w.f4(u.color, glm::value_ptr(st.color));
    w.i1(u.normalize_normals, st.normalize);
    w.i1(u.per_pixel, st.per_pixel);
    w.i1(u.flat_shading, st.shade_model == ShadeModel::Flat);
    w.i1(u.local_viewer, st.light_model.local_viewer);
    w.i1(u.two_side, st.light_model.two_side);
    w.f4(u.lmodel_Ka, st.light_model.ambient.data());
    for (int i = 0; i < kMaxLights; ++i) {
        const EyeLight& l = st.lights[static_cast<size_t>(i)];
        w.i1(u.light_enabled[i], l.enabled);
        w.f4(u.light_pos[i], glm::value_ptr(l.position));
        w.f4(u.light_Ka[i], l.params.ambient.data());
        w.f4(u.light_Kd[i], l.params.diffuse.data());
        w.f4(u.light_Ks[i], l.params.specular.data());
        w.f3(u.light_spot_direction[i], glm::value_ptr(l.spot_direction));
        w.f1(u.light_spot_exponent[i], l.params.spot_exponent);
        w.f1(u.light_spot_cutoff[i], l.params.spot_cutoff);
        w.f1(u.light_Kc[i], l.params.constant_attenuation);
        w.f1(u.light_Kl[i], l.params.linear_attenuation);
        w.f1(u.light_Kq[i], l.params.quadratic_attenuation);
    }
    upload_materials(u, st);
    // GL's own products: the vertex goes through projection * modelview (one matrix, as
    // fixed function multiplies it), the normal through the inverse transpose.
    const glm::mat4 mvp = st.projection * st.modelview;
    const glm::mat3 nm = gl_normal_matrix(st.modelview);
    w.mat4(u.modelview, glm::value_ptr(st.modelview));
    w.mat4(u.modelview_projection, glm::value_ptr(mvp));
    w.mat3(u.normal_matrix, glm::value_ptr(nm));
}

TracedGlState gouraud(TracedGlState st) {
    st.per_pixel = false;
    return st;
}

}  // namespace

struct Gl33Renderer::MeshBuffers {
    GLuint vao = 0, positions = 0, normals = 0, indices = 0;
    GLuint edges = 0;  // each triangle's three edges as GL_LINES (no glPolygonMode), made on first use
    Mesh mesh;
    bool closed = false;  // a built-in closed surface (back_faces.h): where its box shows its
    Box box;              //   back faces cannot, they are culled
    // A closed surface's triangles in the order SwiftShader's vertex cache shades fewest vertices
    // in (vertex_order.h; GLUT's torus is kept in GLUT's order otherwise), drawn when its back
    // faces are culled: with those left out and the depth test on, two triangles drawn meet at
    // a pixel only along a shared edge, where one covers it, so their order cannot change it.
    std::vector<uint32_t> ordered;  // drawn as those that can face the eye (facing_indices.h)
    FacingIndices facing;
};

struct Gl33Renderer::Gpu {
    GLuint program = 0;
    std::unique_ptr<Locations> u;
    // The same program with per_pixel a constant false, drawn whenever per_pixel is off (see
    // ready()); 0 when the sources do not declare it as gl33_lighting_source() does.
    GLuint per_vertex = 0;
    std::unique_ptr<Locations> per_vertex_u;
    // The per-vertex program again, specialised to each state drawn (gl33_variant.h), built on
    // first use: SwiftShader runs every light's equation for every vertex, and both sides of
    // every branch on a uniform (9 of a drag move's 15 ms of teapot, one light on, before the
    // lights' loop was cut to the lights that are on).
    std::string per_vertex_vs, per_vertex_fs;
    struct Variant {
        GLuint program = 0;
        std::unique_ptr<Locations> u;
    };
    std::map<int, Variant> variants;
    std::string variant_log;  // the messages of the variants that did not build
    void drop_per_vertex() {
        if (per_vertex) glDeleteProgram(per_vertex);
        per_vertex = 0;
        per_vertex_u.reset();
        for (auto& [key, v] : variants)
            if (v.program) glDeleteProgram(v.program);
        variants.clear();
        variant_log.clear();
        per_vertex_vs.clear();
        per_vertex_fs.clear();
    }
    // The per-vertex program for this state: its variant, else the per-vertex program.
    std::pair<GLuint, Locations*> per_vertex_for(const TracedGlState& st);
    MeshCache<MeshBuffers> meshes;
    // The emulator's uniforms in students' #version 330 programs, while generation() stays.
    std::map<GLuint, std::unique_ptr<Locations>> student_u;
    unsigned student_u_generation = 0;
    Gl33Overlay overlay;  // built with the main program
};

std::pair<GLuint, Locations*> Gl33Renderer::Gpu::per_vertex_for(const TracedGlState& st) {
    const std::pair<GLuint, Locations*> plain{per_vertex, per_vertex_u.get()};
    if (!per_vertex || per_vertex_vs.empty()) return plain;
    const int key = gl33_variant_key(st);
    auto it = variants.find(key);
    if (it == variants.end()) {
        Variant v;
        if (const auto src = gl33_variant_sources(per_vertex_vs, per_vertex_fs, st)) {
            const ShaderBuild b = build_program(src->vertex, src->fragment);
            v.program = b.program;  // 0: the per-vertex program draws it
            if (v.program)
                v.u = std::make_unique<Locations>(v.program);
            else
                variant_log += b.log;
        }
        it = variants.emplace(key, std::move(v)).first;
    }
    return it->second.program ? std::pair<GLuint, Locations*>{it->second.program, it->second.u.get()} : plain;
}

Gl33Renderer::Gl33Renderer(bool polygon_mode)
    : gpu_(std::make_unique<Gpu>()), vs_(gl33_vertex_source()), fs_(gl33_fragment_source()),
      polygon_mode_(polygon_mode) {
    if (!polygon_mode) {  // OpenGL ES: WebGL 2's language
        vs_ = gl33_vertex_source(kGlslEs300Header);
        fs_ = gl33_fragment_source(kGlslEs300Header);
    }
    make_students();
}

Gl33Renderer::~Gl33Renderer() = default;  // GL objects die with their context

const std::string& Gl33Renderer::variant_log() const { return gpu_->variant_log; }

namespace {
void delete_programs(GLuint& program, Gl33Overlay& overlay) {
    if (program) glDeleteProgram(program);
    program = 0;
    overlay.release_program();
}
}  // namespace

void Gl33Renderer::set_sources(std::string vertex, std::string fragment) {
    delete_programs(gpu_->program, gpu_->overlay);
    gpu_->drop_per_vertex();
    gpu_->u.reset();
    tried_ = false;
    vs_ = std::move(vertex);
    fs_ = std::move(fragment);
    ++generation_;
}

void Gl33Renderer::delete_buffers(const MeshBuffers& b) {
    glDeleteVertexArrays(1, &b.vao);
    const GLuint buffers[4] = {b.positions, b.normals, b.indices, b.edges};
    glDeleteBuffers(4, buffers);  // GL skips the names that are 0 (none made)
    b.facing.release();
}

std::size_t Gl33Renderer::cached_models() const { return gpu_->meshes.size(); }

void Gl33Renderer::clear_cache() {
    gpu_->meshes.clear(delete_buffers);
    delete_programs(gpu_->program, gpu_->overlay);
    gpu_->drop_per_vertex();
    gpu_->overlay.release();
    gpu_->u.reset();
    gpu_->student_u.clear();
    clear_students();
    tried_ = false;
    ++generation_;
}

bool Gl33Renderer::ready() {
    if (!tried_) {
        tried_ = true;
        const ShaderBuild b = build_program(vs_, fs_);
        log_ = b.log;
        gpu_->program = b.program;
        if (b.program) gpu_->u = std::make_unique<Locations>(b.program);
        // Software GL (SwiftShader, the browser's WebGL without a GPU) runs both sides of a
        // branch on a uniform for every vertex and pixel, so a program that can light per pixel
        // pays for the per-pixel equation at every pixel even when per_pixel is off (a drag on
        // the web page: 67 ms of its GPU process per move, 7 ms without). The same sources with
        // per_pixel declared a constant false draw the Gouraud pictures; one line differs.
        const std::string decl = "uniform bool  per_pixel;", constant = "const bool    per_pixel = false;";
        std::string pv_vs = vs_, pv_fs = fs_;
        const size_t at_vs = pv_vs.find(decl), at_fs = pv_fs.find(decl);
        if (b.program && at_vs != std::string::npos && at_fs != std::string::npos) {
            pv_vs.replace(at_vs, decl.size(), constant);
            pv_fs.replace(at_fs, decl.size(), constant);
            const ShaderBuild pv = build_program(pv_vs, pv_fs);
            gpu_->per_vertex = pv.program;  // else the full program draws everything
            if (pv.program) {
                gpu_->per_vertex_u = std::make_unique<Locations>(pv.program);
                gpu_->per_vertex_vs = std::move(pv_vs);
                gpu_->per_vertex_fs = std::move(pv_fs);
            }
        }
        // The overlay takes the main program's version line (and precision statements).
        const std::string header = vs_.substr(0, vs_.find(gl33_lighting_source()));
        log_ += gpu_->overlay.build(header);
    }
    return gpu_->program != 0;
}

unsigned Gl33Renderer::program() { return ready() ? gpu_->program : 0; }

Gl33Renderer::MeshBuffers& Gl33Renderer::buffers(const ModelChoice& m) {
    const std::string key = model_cache_key(m);
    if (MeshBuffers* held = gpu_->meshes.find(key)) return *held;
    return add_buffers(m, key, load_model(m));  // throws ModelError; nothing is cached then
}

bool Gl33Renderer::holds(const ModelChoice& m) const { return gpu_->meshes.holds(model_cache_key(m)); }

const Mesh& Gl33Renderer::adopt(const ModelChoice& m, Mesh mesh) {
    const std::string key = model_cache_key(m);
    if (MeshBuffers* held = gpu_->meshes.find(key)) return held->mesh;
    return add_buffers(m, key, std::move(mesh)).mesh;
}

Gl33Renderer::MeshBuffers& Gl33Renderer::add_buffers(const ModelChoice& m, const std::string& key, Mesh mesh) {
    MeshBuffers b;
    b.mesh = std::move(mesh);
    // Only gltutor's own models: a file's mesh may pass through itself, where a closed surface
    // can show a back face nearest.
    b.closed = is_builtin_model(m.name) && closed_surface(b.mesh);
    if (b.closed) b.box = mesh_box(b.mesh);
    glGenVertexArrays(1, &b.vao);
    glBindVertexArray(b.vao);
    GLuint buffers[3];
    glGenBuffers(3, buffers);
    b.positions = buffers[0];
    b.normals = buffers[1];
    b.indices = buffers[2];
    auto array = [](GLuint buffer, GLuint location, const std::vector<float>& data) {
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                     GL_STATIC_DRAW);
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    array(b.positions, 0, b.mesh.positions);
    array(b.normals, 1, b.mesh.normals);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(b.mesh.indices.size() * sizeof(uint32_t)),
                 b.mesh.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    if (b.closed) {
        b.ordered.resize(b.mesh.indices.size());
        for (const MeshGroup& g : b.mesh.groups) {
            const std::vector<uint32_t> o = order_for_vertex_cache(b.mesh.indices, g.first_index, g.index_count);
            std::copy(o.begin(), o.end(), b.ordered.begin() + g.first_index);
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return gpu_->meshes.add(key, std::move(b), delete_buffers);
}

const Mesh& Gl33Renderer::mesh(const ModelChoice& m) { return buffers(m).mesh; }

void Gl33Renderer::run(const Scene& s, const Viewport& vp, const std::vector<GlCall>& calls, MeshBuffers& mb,
                       std::optional<glm::mat4> modelview_base, const glm::mat4* projection, bool draw_model) {
    const bool obj_materials = draws_obj_materials(s);
    // The student's program; 0 (none builds): fixed function draws the model, as on the desktop.
    const GLuint student = s.shader.active() ? student_program(s.shader).program : 0;
    if (gpu_->student_u_generation != generation()) gpu_->student_u.clear();  // a program name reused
    gpu_->student_u_generation = generation();
    float listed = 0;                      // the list's glUseProgram: 0 fixed, 1 Phong, 2 the student's
    std::vector<const GlCall*> switches;   // its glUniform1i calls on the student's program
    GLuint in_use = gpu_->program;
    glUseProgram(in_use);
    glBindVertexArray(mb.vao);
    Locations* u = gpu_->u.get();
    GLenum polygon_mode = GL_FILL;
    bool depth_test = false;  // begin_view's
    GlStateTracker t(modelview_base);
    if (projection) t.load_projection(*projection);
    for (const GlCall& c : calls) {
        if (projection && c.section == GlSection::Projection) continue;
        t.apply(c);
        switch (c.fn) {
        case GlFn::ClearColor: glClearColor(c.v[0], c.v[1], c.v[2], c.v[3]); break;
        case GlFn::Clear: glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); break;
        case GlFn::Enable:
        case GlFn::Disable:
            if (c.target == GL_DEPTH_TEST || c.target == GL_SCISSOR_TEST || c.target == GL_POLYGON_OFFSET_FILL)
                (c.fn == GlFn::Enable ? glEnable : glDisable)(c.target);
            if (c.target == GL_DEPTH_TEST) depth_test = c.fn == GlFn::Enable;
            break;  // lighting, lights and GL_NORMALIZE are uniforms now (the tracker has them)
        case GlFn::PolygonMode:
            polygon_mode = c.target;
#ifndef __EMSCRIPTEN__
            if (polygon_mode_) glPolygonMode(GL_FRONT_AND_BACK, c.target);
#endif
            break;
        case GlFn::PolygonOffset: glPolygonOffset(c.v[0], c.v[1]); break;
        case GlFn::UseProgram:
            listed = c.v[0];
            switches.clear();
            break;
        case GlFn::Uniform1i:
            if (c.v[1] == 2) switches.push_back(&c);
            break;
        case GlFn::Scissor:
            glScissor(static_cast<GLint>(c.v[0]), static_cast<GLint>(c.v[1]), static_cast<GLsizei>(c.v[2]),
                      static_cast<GLsizei>(c.v[3]));
            break;
        case GlFn::DrawModel: {
            if (!draw_model) break;
            // Every uniform is uploaded at each draw, so either program can draw it.
            const bool by_student = listed == 2 && student;
            const bool per_vertex = (!t.state().per_pixel || listed == 2) && gpu_->per_vertex;
            auto student_locations = [&]() -> Locations* {  // a #version 330 program's: the emulator's names
                if (!student_takes_emulator_uniforms(student)) return nullptr;
                std::unique_ptr<Locations>& l = gpu_->student_u[student];
                if (!l) l = std::make_unique<Locations>(student);
                return l.get();
            };
            const auto [p, locations] = by_student  ? std::pair<GLuint, Locations*>{student, student_locations()}
                                        : per_vertex ? gpu_->per_vertex_for(t.state())
                                                     : std::pair<GLuint, Locations*>{gpu_->program, gpu_->u.get()};
            if (p != in_use) glUseProgram(in_use = p);
            u = locations;
            // A #version 330 student's program: Gouraud, as the Shader version page draws it.
            if (u) upload(*u, by_student ? gouraud(t.state()) : t.state());
            if (by_student) upload_student(p, t.state(), switches, false);
            const bool edges = !polygon_mode_ && polygon_mode == GL_LINE;
            if (edges && !mb.edges) {
                std::vector<uint32_t> e;
                e.reserve(mb.mesh.indices.size() * 2);
                for (size_t i = 0; i + 2 < mb.mesh.indices.size(); i += 3)
                    for (int k = 0; k < 3; ++k) {
                        e.push_back(mb.mesh.indices[i + static_cast<size_t>(k)]);
                        e.push_back(mb.mesh.indices[i + static_cast<size_t>((k + 1) % 3)]);
                    }
                glGenBuffers(1, &mb.edges);
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mb.edges);
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(e.size() * sizeof(uint32_t)), e.data(),
                             GL_STATIC_DRAW);
            }
            // Back faces that cannot show are left out (glCullFace's GL_BACK, glFrontFace's CCW).
            // Not when lit on both sides: where a back face ties a front one at a silhouette, it
            // shows the back material's colour there.
            // Nor under a student's vertex stage, which may put the vertices anywhere.
            const bool cull = mb.closed && depth_test && polygon_mode == GL_FILL && !edges && !by_student &&
                              !t.state().light_model.two_side &&
                              back_faces_hidden(mb.box, t.state().modelview, t.state().projection);
            const std::vector<FacingIndices::Range>* facing = nullptr;  // and with them out, those facing away
            if (cull) {
                facing = &mb.facing.bind(mb.mesh, mb.ordered, t.state().projection * t.state().modelview, vp.width,
                                         vp.height);
                glEnable(GL_CULL_FACE);
            } else {
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edges ? mb.edges : mb.indices);
            }
            for (size_t gi = 0; gi < mb.mesh.groups.size(); ++gi) {
                const MeshGroup& g = mb.mesh.groups[gi];
                // An OBJ group's material changes the current material, as glMaterialfv would.
                if (obj_materials && g.material) {
                    t.set_material(GL_FRONT_AND_BACK, isolate_material(*g.material, s.terms));  // term isolation too
                    if (u) upload_materials(*u, t.state());
                    if (by_student) upload_student(p, t.state(), switches, true);
                }
                const size_t first = facing ? (*facing)[gi].first : edges ? 2 * size_t{g.first_index} : g.first_index;
                const GLsizei count =
                    static_cast<GLsizei>(facing ? (*facing)[gi].count : edges ? 2 * g.index_count : g.index_count);
                if (count == 0) continue;
                glDrawElements(edges ? GL_LINES : GL_TRIANGLES, count, GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(first * sizeof(uint32_t)));
            }
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mb.indices);  // the vertex array's own
            if (cull) glDisable(GL_CULL_FACE);
            break;
        }
        default: break;  // matrices, lights, materials: the tracker's
        }
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

namespace {

// Polygons filled again (desktop GL; OpenGL ES has only filled polygons).
void fill_polygons(bool polygon_mode) {
#ifndef __EMSCRIPTEN__
    if (polygon_mode) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
#endif
    (void)polygon_mode;
}

// A fresh context's raster state, as the fixed-function views start from.
void begin_view(const Viewport& vp, const std::optional<Viewport>& scissor, bool polygon_mode) {
    fill_polygons(polygon_mode);
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    const Viewport& sc = scissor ? *scissor : vp;
    glScissor(sc.x, sc.y, sc.width, sc.height);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glPolygonOffset(0, 0);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

void end_view(bool polygon_mode) {
    fill_polygons(polygon_mode);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
}

}  // namespace

Gl33Renderer::MeshBuffers& Gl33Renderer::begin(const Scene& s, const Viewport& vp) {
    if (!ready()) throw std::runtime_error("the GLSL 3.30 emulator does not build: " + log_);
    MeshBuffers& mb = buffers(s.model);
    begin_view(vp, scissor_, polygon_mode_);
    return mb;
}

void Gl33Renderer::draw_screen_view(const Scene& s, const Viewport& vp) {
    run(s, vp, screen_calls(s, vp), begin(s, vp), std::nullopt, nullptr, true);
    end_view(polygon_mode_);
}

void Gl33Renderer::draw_world_view(const Scene& s, const Viewport& vp, const WorldCamera& cam, float screen_aspect,
                                   bool show_model) {
    // As Renderer::draw_world_view: the scene's own lighting code under the world camera, the
    // fixed-function half of a split, the model with as many triangles as its size there needs.
    Scene ws = s;
    if (ws.shading == Shading::Split) ws.shading = Shading::FixedFunction;
    ws.model.tessellation = world_view_tessellation(s, vp, cam);
    MeshBuffers& mb = begin(ws, vp);
    const float aspect = static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1));
    const glm::mat4 projection = cam.projection(aspect);
    run(ws, vp, screen_calls(ws, vp), mb, cam.view() * glm::inverse(view_matrix(s.camera)), &projection, show_model);
    fill_polygons(polygon_mode_);
    draw_overlay(world_overlay(s, screen_aspect), projection * cam.view());
    end_view(polygon_mode_);
}

void Gl33Renderer::draw_overlay(const std::vector<OverlayBatch>& batches, const glm::mat4& view_projection) {
    gpu_->overlay.draw(batches, view_projection);
}

}  // namespace gt
