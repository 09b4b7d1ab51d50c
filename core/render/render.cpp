// render.cpp: the render core shared by the window and the headless executable.
//
// The screen-space view executes the scene's command list and draws the model. The world-space
// view executes the same list's lighting under an orbiting camera and adds what the eye cannot
// see: the eye itself, its frustum, the lights and the axes.
#include "core/render/render.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/render/execute.h"
#include "core/render/glmath.h"
#include "core/render/phong.h"
#include "core/shader/glsl_source.h"
#include "core/lighting/reference_lighting.h"

namespace gt {

struct Renderer::Entry {
    Mesh mesh;
    // The mesh in three buffer objects (positions, normals, indices), drawn a group range at a
    // time: an OBJ model's own materials are applied between its groups as it is drawn, through
    // term isolation. Buffers, not display lists: uploading 4 million triangles is a copy, where
    // compiling them into a list held the UI thread for seconds once a big model had loaded.
    GLuint buffers[3] = {0, 0, 0};
};

Renderer::Renderer() : phong_vs_(gt::phong_vertex_source()), phong_fs_(gt::phong_fragment_source()) {}
Renderer::~Renderer() = default;  // buffers and programs die with their context

void Renderer::delete_lists(const std::unique_ptr<Entry>& e) { glDeleteBuffers(3, e->buffers); }

void Renderer::clear_cache() {
    cache_.clear(delete_lists);
    ++generation_;
    if (phong_program_) glDeleteProgram(phong_program_);
    phong_program_ = 0;
    phong_tried_ = false;
    student_.clear();
}

StudentPrograms::Drawn Renderer::student_program(const StudentShader& shader) { return student_.get(shader); }

unsigned Renderer::phong_program() {
    if (!phong_tried_) {
        phong_tried_ = true;
        ShaderBuild b = build_program(phong_vs_, phong_fs_);
        phong_program_ = b.program;
        phong_log_ = b.log;
    }
    return phong_program_;
}

void Renderer::set_phong_sources(std::string vertex, std::string fragment) {
    if (phong_program_) glDeleteProgram(phong_program_);
    phong_program_ = 0;
    phong_tried_ = false;
    phong_vs_ = std::move(vertex);
    phong_fs_ = std::move(fragment);
    ++generation_;
}

std::vector<GlCall> Renderer::screen_calls(const Scene& s, const Viewport& vp) { return gt::screen_calls(s, vp); }

namespace {

void apply_group_material(const Material& m) {
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient.data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse.data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m.specular.data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m.emission.data());
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

template <typename T>
void upload(GLenum target, GLuint buffer, const std::vector<T>& data) {
    glBindBuffer(target, buffer);
    glBufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
    glBindBuffer(target, 0);
}

// The triangles of groups [first, last), from the entry's buffers; no binding is left behind
// (glPushAttrib does not save the client state or the buffer bindings).
void draw_groups(const Mesh& m, const GLuint (&buffers)[3], size_t first, size_t last) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    glNormalPointer(GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
    for (size_t i = first; i < last; ++i) {
        const MeshGroup& g = m.groups[i];
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(g.index_count), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(g.first_index * sizeof(uint32_t)));
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

void begin_viewport(const Viewport& vp, const std::optional<Viewport>& scissor) {
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    const Viewport& s = scissor ? *scissor : vp;
    glScissor(s.x, s.y, s.width, s.height);
}

void end_viewport() { glDisable(GL_SCISSOR_TEST); }

}  // namespace

Renderer::Entry& Renderer::entry(const ModelChoice& m) {
    const std::string key = model_cache_key(m);
    if (std::unique_ptr<Entry>* held = cache_.find(key)) return **held;
    return add_entry(key, load_model(m));  // throws ModelError; nothing is cached then
}

Renderer::Entry& Renderer::add_entry(const std::string& key, Mesh mesh) {
    auto e = std::make_unique<Entry>();
    e->mesh = std::move(mesh);
    glGenBuffers(3, e->buffers);
    upload(GL_ARRAY_BUFFER, e->buffers[0], e->mesh.positions);
    upload(GL_ARRAY_BUFFER, e->buffers[1], e->mesh.normals);
    upload(GL_ELEMENT_ARRAY_BUFFER, e->buffers[2], e->mesh.indices);
    return *cache_.add(key, std::move(e), delete_lists);
}

const Mesh& Renderer::mesh(const ModelChoice& m) { return entry(m).mesh; }

bool Renderer::holds(const ModelChoice& m) const { return cache_.holds(model_cache_key(m)); }

const Mesh& Renderer::adopt(const ModelChoice& m, Mesh mesh) {
    const std::string key = model_cache_key(m);
    if (std::unique_ptr<Entry>* held = cache_.find(key)) return (*held)->mesh;
    return add_entry(key, std::move(mesh)).mesh;
}


namespace {
// lightposition shows an OBJ model in its own materials; lightmaterial's panel material
// applies to the whole model.
bool uses_obj_materials(const Scene& s) { return s.tutor == Tutor::LightPosition; }

// What draw_model() draws: the whole model in the scene's material, or each group in its own
// material, as glMaterialfv sets it, with the terms switched off zeroed as in the scene's.
std::function<void()> model_drawing(const Scene& s, const Mesh& mesh, const GLuint (&buffers)[3]) {
    if (!uses_obj_materials(s)) return [&mesh, &buffers] { draw_groups(mesh, buffers, 0, mesh.groups.size()); };
    return [&mesh, &buffers, terms = s.terms] {
        for (size_t i = 0; i < mesh.groups.size(); ++i) {
            if (const auto& m = mesh.groups[i].material) apply_group_material(isolate_material(*m, terms));
            draw_groups(mesh, buffers, i, i + 1);
        }
    };
}
}  // namespace

void Renderer::draw_screen_view(const Scene& s, const Viewport& vp) {
    Entry& e = entry(s.model);
    // Every frame starts from GL's defaults, as a fresh context would: what the list does not
    // set is not left over from the previous frame, so the echo is the whole truth.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    begin_viewport(vp, scissor_);
    ExecuteOptions eo;
    eo.draw_model = model_drawing(s, e.mesh, e.buffers);
    if (s.shading != Shading::FixedFunction) eo.phong_program = phong_program();
    if (s.shader.active()) eo.student_program = student_program(s.shader).program;
    execute(screen_calls(s, vp), eo);
    glUseProgram(0);
    end_viewport();
    glPopAttrib();
}

namespace {

// The overlay's batches (views.h) as fixed function draws them: unlit, in immediate mode.
void draw_overlay(const std::vector<OverlayBatch>& batches) {
    for (const OverlayBatch& b : batches) {
        glColor3fv(glm::value_ptr(b.colour));
        glPointSize(b.point_size);
        if (!b.depth_write) glDepthMask(GL_FALSE);
        glBegin(b.kind == OverlayBatch::Kind::Points     ? GL_POINTS
                : b.kind == OverlayBatch::Kind::LineLoop ? GL_LINE_LOOP
                                                         : GL_LINES);
        for (const glm::vec3& v : b.vertices) glVertex3fv(glm::value_ptr(v));
        glEnd();
        if (!b.depth_write) glDepthMask(GL_TRUE);
    }
    glPointSize(1);
}

}  // namespace

void Renderer::draw_world_view(const Scene& s, const Viewport& vp, const WorldCamera& cam,
                               float screen_aspect, bool show_model) {
    ModelChoice model = s.model;  // as many triangles as the model's size there needs
    model.tessellation = world_view_tessellation(s, vp, cam);
    Entry& e = entry(model);
    // Saved before the viewport's scissor is switched on, so that the pop leaves it off (as the
    // screen view does): a scissor left on would confine the caller's next full clear.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    begin_viewport(vp, scissor_);
    const float aspect = static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1));
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(cam.projection(aspect)));
    // The scene's own lighting code, run under the world camera. The split view is a screen
    // view matter; the world view shows the fixed-function half.
    Scene ws = s;
    if (ws.shading == Shading::Split) ws.shading = Shading::FixedFunction;
    // A 3.30 program reads the emulator's uniforms, which fixed function does not set: the
    // world view shows GL's own lighting of the model then.
    if (ws.shader.active() && glsl_dialect(ws.shader.fragment) == GlslDialect::Core330) ws.shader = {};
    ExecuteOptions eo;
    eo.skip_projection = true;
    eo.modelview_base = cam.view() * glm::inverse(view_matrix(s.camera));
    if (show_model) eo.draw_model = model_drawing(s, e.mesh, e.buffers);
    if (ws.shading == Shading::Phong) eo.phong_program = phong_program();
    if (ws.shader.active()) eo.student_program = student_program(ws.shader).program;
    execute(screen_calls(ws, vp), eo);
    glUseProgram(0);

    // Overlays, unlit, in world coordinates.
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(cam.view()));
    glDisable(GL_LIGHTING);
    draw_overlay(world_overlay(s, screen_aspect));
    end_viewport();
    glPopAttrib();
}

}  // namespace gt
