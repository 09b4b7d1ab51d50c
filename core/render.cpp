// render.cpp: the render core shared by the window and the headless executable.
//
// The screen-space view executes the scene's command list and draws the model. The world-space
// view executes the same list's lighting under an orbiting camera and adds what the eye cannot
// see: the eye itself, its frustum, the lights and the axes.
#include "render.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "execute.h"
#include "glmath.h"
#include "phong.h"
#include "reference_lighting.h"

namespace gt {

struct Renderer::Entry {
    Mesh mesh;
    GLuint list_with_materials = 0;  // OBJ materials applied per group
    GLuint list_plain = 0;           // the scene's material for the whole model
};

glm::mat4 WorldCamera::view() const {
    const float y = glm::radians(yaw), p = glm::radians(pitch);
    const glm::vec3 eye(distance * std::cos(p) * std::sin(y), distance * std::sin(p),
                        distance * std::cos(p) * std::cos(y));
    return glm::lookAt(eye, glm::vec3(0), glm::vec3(0, 1, 0));
}

glm::mat4 WorldCamera::projection(float aspect) const {
    return glm::perspective(glm::radians(45.0f), aspect, 0.1f, 100.0f);
}

glm::mat4 view_matrix(const Camera& c) {
    return glm::mat4(glu_look_at(c.eye[0], c.eye[1], c.eye[2], c.center[0], c.center[1],
                                 c.center[2], c.up[0], c.up[1], c.up[2]));
}

glm::mat4 model_rotation_matrix(const Scene& s) {
    // glRotatef about x, then y, then z: M = Rx * Ry * Rz.
    glm::mat4 m(1.0f);
    m = glm::rotate(m, glm::radians(s.rotation[0]), glm::vec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(s.rotation[1]), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(s.rotation[2]), glm::vec3(0, 0, 1));
    return m;
}

glm::mat4 model_matrix(const Scene& s) {
    return model_rotation_matrix(s) *
           glm::scale(glm::mat4(1.0f), glm::vec3(s.model_scale[0], s.model_scale[1], s.model_scale[2]));
}

namespace {
glm::vec3 marker_position(const glm::vec4& world) {
    if (world.w != 0) return glm::vec3(world) / world.w;
    const glm::vec3 d(world);
    return (glm::length(d) > 0 ? glm::normalize(d) : glm::vec3(0, 0, 1)) * 3.0f;
}
}  // namespace

glm::vec3 light_marker_position(const Scene& s, int light) {
    const glm::vec4 eye = eye_lights(s)[static_cast<size_t>(light)].position;
    return marker_position(glm::inverse(view_matrix(s.camera)) * eye);
}

glm::vec3 light_marker_colour(const Light& l) {
    const glm::vec3 d(l.diffuse[0], l.diffuse[1], l.diffuse[2]);
    const float m = std::max({d.r, d.g, d.b});
    if (m <= 0.001f) return glm::vec3(0.6f);
    return d * (std::max(m, 0.7f) / m);
}

glm::mat4 projection_matrix(const Camera& c, float aspect) {
    return glm::mat4(glu_perspective(c.fovy, aspect, c.znear, c.zfar));
}

Renderer::Renderer() : phong_vs_(gt::phong_vertex_source()), phong_fs_(gt::phong_fragment_source()) {}
Renderer::~Renderer() = default;  // display lists and programs die with their context

void Renderer::clear_cache() {
    for (auto& [key, e] : cache_) {
        if (e->list_plain) glDeleteLists(e->list_plain, 1);
        if (e->list_with_materials) glDeleteLists(e->list_with_materials, 1);
    }
    cache_.clear();
    ++generation_;
    if (phong_program_) glDeleteProgram(phong_program_);
    phong_program_ = 0;
    phong_tried_ = false;
}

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

std::vector<GlCall> Renderer::screen_calls(const Scene& s, const Viewport& vp) {
    LowerOptions lo;
    lo.aspect = static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1));
    lo.viewport_x = vp.x;
    lo.viewport_y = vp.y;
    lo.viewport_width = vp.width;
    lo.viewport_height = vp.height;
    return lower(s, lo);
}

namespace {

void apply_group_material(const Material& m) {
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient.data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse.data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m.specular.data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m.emission.data());
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

GLuint compile_mesh(const Mesh& m, bool with_materials) {
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m.positions.data());
    glNormalPointer(GL_FLOAT, 0, m.normals.data());
    for (const MeshGroup& g : m.groups) {
        if (with_materials && g.material) apply_group_material(*g.material);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(g.index_count), GL_UNSIGNED_INT,
                       m.indices.data() + g.first_index);
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glEndList();
    return list;
}

void begin_viewport(const Viewport& vp) {
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(vp.x, vp.y, vp.width, vp.height);
}

void end_viewport() { glDisable(GL_SCISSOR_TEST); }

}  // namespace

Renderer::Entry& Renderer::entry(const ModelChoice& m) {
    const std::string key = model_cache_key(m);
    auto it = cache_.find(key);
    if (it != cache_.end()) return *it->second;
    auto e = std::make_unique<Entry>();
    e->mesh = load_model(m);  // throws ModelError; nothing is cached then
    e->list_plain = compile_mesh(e->mesh, false);
    e->list_with_materials = compile_mesh(e->mesh, true);
    return *cache_.emplace(key, std::move(e)).first->second;
}

const Mesh& Renderer::mesh(const ModelChoice& m) { return entry(m).mesh; }


namespace {
// lightposition shows an OBJ model in its own materials; lightmaterial's panel material
// applies to the whole model.
bool uses_obj_materials(const Scene& s) { return s.tutor == Tutor::LightPosition; }
}  // namespace

void Renderer::draw_screen_view(const Scene& s, const Viewport& vp) {
    Entry& e = entry(s.model);
    // Every frame starts from GL's defaults, as a fresh context would: what the list does not
    // set is not left over from the previous frame, so the echo is the whole truth.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    begin_viewport(vp);
    ExecuteOptions eo;
    const GLuint list = uses_obj_materials(s) ? e.list_with_materials : e.list_plain;
    eo.draw_model = [list] { glCallList(list); };
    if (s.shading != Shading::FixedFunction) eo.phong_program = phong_program();
    execute(screen_calls(s, vp), eo);
    glUseProgram(0);
    end_viewport();
    glPopAttrib();
}

namespace {

void line(const glm::vec3& a, const glm::vec3& b) {
    glVertex3fv(glm::value_ptr(a));
    glVertex3fv(glm::value_ptr(b));
}

void draw_axes() {
    glBegin(GL_LINES);
    glColor3f(0.9f, 0.3f, 0.3f);
    line({0, 0, 0}, {1.5f, 0, 0});
    glColor3f(0.3f, 0.9f, 0.3f);
    line({0, 0, 0}, {0, 1.5f, 0});
    glColor3f(0.3f, 0.5f, 1.0f);
    line({0, 0, 0}, {0, 0, 1.5f});
    glEnd();
}

// The eye as a small camera glyph, and the frustum as the NDC cube mapped back to the world.
void draw_eye_and_frustum(const Scene& s, float aspect) {
    const glm::mat4 view = view_matrix(s.camera);
    const glm::mat4 eye_to_world = glm::inverse(view);
    const Camera& cam = s.camera;
    const glm::vec3 eye(cam.eye[0], cam.eye[1], cam.eye[2]);
    const float focus = glm::length(glm::vec3(cam.center[0], cam.center[1], cam.center[2]) - eye);
    const float t = std::tan(glm::radians(cam.fovy) * 0.5f);
    // Corners of the frustum's cross-section at eye-space depth d, in world coordinates.
    auto section = [&](float d, glm::vec3 out[4]) {
        for (int i = 0; i < 4; ++i) {
            const float sx = (i == 1 || i == 2) ? 1.0f : -1.0f, sy = i >= 2 ? 1.0f : -1.0f;
            out[i] = glm::vec3(eye_to_world * glm::vec4(sx * d * t * aspect, sy * d * t, -d, 1));
        }
    };
    auto loop = [](const glm::vec3 c[4]) {
        glBegin(GL_LINE_LOOP);
        for (int i = 0; i < 4; ++i) glVertex3fv(glm::value_ptr(c[i]));
        glEnd();
    };
    glm::vec3 near_c[4], mid_c[4], far_c[4];
    section(cam.znear, near_c);
    const float mid = std::clamp(focus, cam.znear, cam.zfar);
    section(mid, mid_c);
    section(cam.zfar, far_c);
    // Bright up to the point looked at; the rest of the way to the far plane dimmed, so the
    // far plane (8 units away by default) does not swamp the picture.
    glColor3f(1.0f, 0.85f, 0.3f);
    loop(near_c);
    loop(mid_c);
    glBegin(GL_LINES);
    for (int i = 0; i < 4; ++i) line(eye, mid_c[i]);
    glEnd();
    glColor3f(0.45f, 0.4f, 0.2f);
    loop(far_c);
    glBegin(GL_LINES);
    for (int i = 0; i < 4; ++i) line(mid_c[i], far_c[i]);
    // The viewing direction.
    glColor3f(1.0f, 0.85f, 0.3f);
    line(eye, eye + glm::vec3(eye_to_world * glm::vec4(0, 0, -mid, 0)));
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glPointSize(9);
    glBegin(GL_POINTS);
    glVertex3fv(glm::value_ptr(eye));
    glEnd();
    glPointSize(1);
}

void draw_lights(const Scene& s) {
    // Where the screen view's command list puts each light (in eye space), taken back to the
    // world: the markers cannot disagree with the lighting, whatever the light space.
    const glm::mat4 eye_to_world = glm::inverse(view_matrix(s.camera));
    const auto eye = eye_lights(s);
    for (int i = 0; i < kMaxLights; ++i) {
        const Light& l = s.lights[i];
        if (!l.enabled) continue;
        const glm::vec4 p = eye_to_world * eye[static_cast<size_t>(i)].position;
        const glm::vec3 dir = glm::mat3(eye_to_world) * eye[static_cast<size_t>(i)].spot_direction;
        const glm::vec3 colour = light_marker_colour(l);
        glColor3fv(glm::value_ptr(colour));
        const glm::vec3 pos = marker_position(p);
        if (p.w == 0) {
            // A directional light: a line from far away toward the origin.
            glBegin(GL_LINES);
            line(pos, glm::vec3(0));
            glEnd();
            glPointSize(6);
            glBegin(GL_POINTS);
            glVertex3fv(glm::value_ptr(pos));
            glEnd();
            glPointSize(1);
            continue;
        }
        // A drop line to the floor (y = 0) helps place the light in depth; the marker on top.
        glBegin(GL_LINES);
        glColor3f(0.6f, 0.6f, 0.3f);
        line(pos, glm::vec3(pos.x, 0, pos.z));
        glEnd();
        // A dark rim under the marker so a pale light reads on the pale model.
        glColor3f(0.05f, 0.05f, 0.05f);
        glPointSize(13);
        glDepthMask(GL_FALSE);  // the marker itself, at the same depth, must still pass
        glBegin(GL_POINTS);
        glVertex3fv(glm::value_ptr(pos));
        glEnd();
        glDepthMask(GL_TRUE);
        glColor3fv(glm::value_ptr(colour));
        glPointSize(10);
        glBegin(GL_POINTS);
        glVertex3fv(glm::value_ptr(pos));
        glEnd();
        glPointSize(1);
        if (l.is_spot() && glm::length(dir) > 0) {
            // The spot cone: a ring at distance 1.5 along the direction, at the cutoff angle.
            const glm::vec3 d = glm::normalize(dir);
            glm::vec3 a = glm::normalize(glm::cross(d, std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0)
                                                                           : glm::vec3(1, 0, 0)));
            glm::vec3 b = glm::cross(d, a);
            const float len = 1.5f, r = len * std::tan(glm::radians(std::min(l.spot_cutoff, 89.0f)));
            glColor3f(1.0f, 0.9f, 0.4f);
            glBegin(GL_LINES);
            for (int k = 0; k < 8; ++k) {
                const float t = k * 0.785398f;
                line(pos, pos + d * len + (a * std::cos(t) + b * std::sin(t)) * r);
            }
            glEnd();
            glBegin(GL_LINE_LOOP);
            for (int k = 0; k < 32; ++k) {
                const float t = k * 0.19635f;
                const glm::vec3 q = pos + d * len + (a * std::cos(t) + b * std::sin(t)) * r;
                glVertex3fv(glm::value_ptr(q));
            }
            glEnd();
        }
    }
}

}  // namespace

void Renderer::draw_world_view(const Scene& s, const Viewport& vp, const WorldCamera& cam,
                               float screen_aspect, bool show_model) {
    Entry& e = entry(s.model);
    // Saved before the viewport's scissor is switched on, so that the pop leaves it off (as the
    // screen view does): a scissor left on would confine the caller's next full clear.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    begin_viewport(vp);
    const float aspect = static_cast<float>(vp.width) / static_cast<float>(std::max(vp.height, 1));
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(cam.projection(aspect)));
    // The scene's own lighting code, run under the world camera. The split view is a screen
    // view matter; the world view shows the fixed-function half.
    Scene ws = s;
    if (ws.shading == Shading::Split) ws.shading = Shading::FixedFunction;
    ExecuteOptions eo;
    eo.skip_projection = true;
    eo.modelview_base = cam.view() * glm::inverse(view_matrix(s.camera));
    const GLuint list = uses_obj_materials(s) ? e.list_with_materials : e.list_plain;
    if (show_model) eo.draw_model = [list] { glCallList(list); };
    if (ws.shading == Shading::Phong) eo.phong_program = phong_program();
    execute(screen_calls(ws, vp), eo);
    glUseProgram(0);

    // Overlays, unlit, in world coordinates.
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(cam.view()));
    glDisable(GL_LIGHTING);
    draw_axes();
    draw_eye_and_frustum(s, screen_aspect);
    draw_lights(s);
    end_viewport();
    glPopAttrib();
}

}  // namespace gt
