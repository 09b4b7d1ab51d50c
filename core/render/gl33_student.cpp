// gl33_student.cpp: a student's shader drawn by the fixed-function emulator (gl33.h): the page's
// WebGL 2 and `render --pipeline gl33`'s 3.3 core context have no compatibility built-ins, so each
// stage goes through check_glsl (the student's own text), bound_loops and translate_glsl
// (core/shader/), and at each draw the built-ins' values go up as the gltutor_ uniforms the
// translation declares, from GlStateTracker's state: what fixed function would hold there.
// It touches only the programs it builds and the uniforms of the program in use.
#include "core/render/gl33.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/render/execute.h"
#include "core/render/glmath.h"
#include "core/shader/glsl_translate.h"

namespace gt {

namespace {

std::string info_log(GLuint object, bool program) {
    GLint len = 0;
    if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
    else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(len > 0 ? len : 1), '\0');
    if (program) glGetProgramInfoLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
    else glGetShaderInfoLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
    log.resize(std::min(log.size(), log.find('\0')));
    return log;
}

struct Stage {
    GLuint shader = 0;  // 0: it did not build (its messages are in the build's diagnostics)
    TranslatedGlsl translated;
};

// One stage checked, bounded, translated and compiled, with every message at the student's line.
Stage compile(const std::string& source, ShaderStage stage, GlslTarget target, StudentBuild& b) {
    Stage out;
    std::vector<GlslDiagnostic>& diagnostics = b.diagnostics;
    if (auto d = check_glsl(source, stage)) {
        diagnostics.push_back(*d);
        return out;
    }
    const BoundedGlsl bounded = bound_loops(source, stage);
    (stage == ShaderStage::Vertex ? b.unbounded_vertex_lines : b.unbounded_fragment_lines) = bounded.unbounded_lines;
    out.translated = translate_glsl(bounded.text, stage, target);
    if (!out.translated.unsupported.empty()) {
        diagnostics.insert(diagnostics.end(), out.translated.unsupported.begin(), out.translated.unsupported.end());
        return out;
    }
    const GLuint shader = glCreateShader(stage == ShaderStage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    const char* text = out.translated.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint status = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &status);
    for (const GlslDiagnostic& d : parse_glsl_log(info_log(shader, false), stage))
        diagnostics.push_back(student_diagnostic(d, out.translated));
    if (status) {
        out.shader = shader;
        return out;
    }
    glDeleteShader(shader);
    bool any_error = false;  // a driver that fails without a message still says something
    for (const GlslDiagnostic& d : diagnostics) any_error |= d.stage == stage && d.message.rfind("warning: ", 0) != 0;
    if (!any_error) diagnostics.push_back({stage, 0, "did not compile (the driver gave no message)"});
    return out;
}

StudentBuild build(const StudentShader& shader, GlslTarget target) {
    StudentBuild b;
    Stage vs = compile(shader.vertex, ShaderStage::Vertex, target, b);
    Stage fs = compile(shader.fragment, ShaderStage::Fragment, target, b);
    if (vs.shader && fs.shader) {
        const GLuint program = glCreateProgram();
        glAttachShader(program, vs.shader);
        glAttachShader(program, fs.shader);
        glLinkProgram(program);
        GLint status = 0;
        glGetProgramiv(program, GL_LINK_STATUS, &status);
        if (status) {
            b.program = program;
        } else {
            // Link messages name no line; their gltutor_ names are either stage's.
            TranslatedGlsl both = vs.translated;
            both.renamed.insert(both.renamed.end(), fs.translated.renamed.begin(), fs.translated.renamed.end());
            const std::string log = info_log(program, true);
            for (GlslDiagnostic d : parse_glsl_log(log, ShaderStage::Fragment)) {
                d = student_diagnostic(d, both);
                d.line = 0;
                d.message = "link: " + d.message;
                b.diagnostics.push_back(std::move(d));
            }
            if (log.find_first_not_of(" \n\r\t") == std::string::npos)
                b.diagnostics.push_back({ShaderStage::Fragment, 0, "link: the program did not link"});
            glDeleteProgram(program);
        }
    }
    if (vs.shader) glDeleteShader(vs.shader);
    if (fs.shader) glDeleteShader(fs.shader);
    return b;
}

constexpr const char* kMatrices[] = {
    "gltutor_ModelViewMatrix", "gltutor_ProjectionMatrix", "gltutor_ModelViewProjectionMatrix"};
constexpr const char* kMatrixForms[] = {"", "Inverse", "Transpose", "InverseTranspose"};

// The uniforms translate_glsl declares, looked up once per program (-1: not in it).
struct CompatLocations {
    struct Light {
        GLint ambient, diffuse, specular, position, half_vector, spot_direction, spot_exponent, spot_cutoff,
            spot_cos_cutoff, constant, linear, quadratic;
    };
    struct Side {
        GLint emission, ambient, diffuse, specular, shininess, scene_color;
        std::array<std::array<GLint, 3>, kMaxLights> products;  // ambient, diffuse, specular
    };
    std::array<Light, kMaxLights> lights{};
    std::array<Side, 2> sides{};  // front, back
    GLint light_model_ambient = -1, color = -1, normal_matrix = -1, shade_flat = -1;
    std::array<std::array<GLint, 4>, 3> matrices{};  // kMatrices x kMatrixForms
    std::unordered_map<std::string, GLint> switches;  // the command list's Uniform1i names
    std::unordered_map<GLint, std::array<float, 16>> last;  // the values set, by location

    explicit CompatLocations(GLuint p) : program(p) {
        auto at = [p](const std::string& n) { return glGetUniformLocation(p, n.c_str()); };
        for (int i = 0; i < kMaxLights; ++i) {
            const std::string l = "gltutor_LightSource[" + std::to_string(i) + "].";
            lights[static_cast<size_t>(i)] = {at(l + "ambient"), at(l + "diffuse"), at(l + "specular"),
                                              at(l + "position"), at(l + "halfVector"), at(l + "spotDirection"),
                                              at(l + "spotExponent"), at(l + "spotCutoff"), at(l + "spotCosCutoff"),
                                              at(l + "constantAttenuation"), at(l + "linearAttenuation"),
                                              at(l + "quadraticAttenuation")};
        }
        for (int f = 0; f < 2; ++f) {
            const std::string side = f == 0 ? "Front" : "Back";
            const std::string m = "gltutor_" + side + "Material.";
            Side& s = sides[static_cast<size_t>(f)];
            s.emission = at(m + "emission");
            s.ambient = at(m + "ambient");
            s.diffuse = at(m + "diffuse");
            s.specular = at(m + "specular");
            s.shininess = at(m + "shininess");
            s.scene_color = at("gltutor_" + side + "LightModelProduct.sceneColor");
            for (int i = 0; i < kMaxLights; ++i) {
                const std::string l = "gltutor_" + side + "LightProduct[" + std::to_string(i) + "].";
                s.products[static_cast<size_t>(i)] = {at(l + "ambient"), at(l + "diffuse"), at(l + "specular")};
            }
        }
        light_model_ambient = at("gltutor_LightModel.ambient");
        color = at("gltutor_Color");
        normal_matrix = at("gltutor_NormalMatrix");
        shade_flat = at("gltutor_ShadeFlat");
        for (size_t m = 0; m < 3; ++m)
            for (size_t f = 0; f < 4; ++f) matrices[m][f] = at(std::string(kMatrices[m]) + kMatrixForms[f]);
    }
    GLint switch_at(const std::string& name) {
        auto it = switches.find(name);
        if (it == switches.end()) it = switches.emplace(name, glGetUniformLocation(program, name.c_str())).first;
        return it->second;
    }

    // Each uniform set only when its value changes (a program keeps its uniforms): on WebGL
    // every call is a command the GPU process decodes and checks.
    bool fresh(GLint at, const float* v, size_t n) {
        if (at < 0) return false;
        std::array<float, 16> now{};
        std::memcpy(now.data(), v, n * sizeof(float));
        const auto [it, added] = last.try_emplace(at, now);
        if (!added && std::memcmp(it->second.data(), now.data(), sizeof now) == 0) return false;
        it->second = now;
        return true;
    }
    void i1(GLint at, int v) {
        if (fresh(at, reinterpret_cast<const float*>(&v), 1)) glUniform1i(at, v);
    }
    void f1(GLint at, float v) {
        if (fresh(at, &v, 1)) glUniform1f(at, v);
    }
    void f3(GLint at, const glm::vec3& v) {
        if (fresh(at, glm::value_ptr(v), 3)) glUniform3fv(at, 1, glm::value_ptr(v));
    }
    void f4(GLint at, const glm::vec4& v) {
        if (fresh(at, glm::value_ptr(v), 4)) glUniform4fv(at, 1, glm::value_ptr(v));
    }
    void mat3(GLint at, const glm::mat3& v) {
        if (fresh(at, glm::value_ptr(v), 9)) glUniformMatrix3fv(at, 1, GL_FALSE, glm::value_ptr(v));
    }
    void mat4(GLint at, const glm::mat4& v) {
        if (fresh(at, glm::value_ptr(v), 16)) glUniformMatrix4fv(at, 1, GL_FALSE, glm::value_ptr(v));
    }

private:
    GLuint program;
};

glm::vec4 v4(const Vec4& v) { return {v[0], v[1], v[2], v[3]}; }

// What depends on the material: the materials, and the products GL forms of them (GLSL 1.20,
// section 7.5), as Mesa forms them: every component multiplied, and a scene colour whose alpha
// is the material's diffuse alpha.
void upload_materials(CompatLocations& u, const TracedGlState& st) {
    const Material* materials[2] = {&st.front, &st.back};
    for (size_t f = 0; f < 2; ++f) {
        const Material& m = *materials[f];
        CompatLocations::Side& s = u.sides[f];
        u.f4(s.emission, v4(m.emission));
        u.f4(s.ambient, v4(m.ambient));
        u.f4(s.diffuse, v4(m.diffuse));
        u.f4(s.specular, v4(m.specular));
        u.f1(s.shininess, m.shininess);
        const glm::vec3 scene =
            glm::vec3(v4(m.emission)) + glm::vec3(v4(m.ambient)) * glm::vec3(v4(st.light_model.ambient));
        u.f4(s.scene_color, glm::vec4(scene, m.diffuse[3]));
        for (size_t i = 0; i < static_cast<size_t>(kMaxLights); ++i) {
            const Light& l = st.lights[i].params;
            u.f4(s.products[i][0], v4(l.ambient) * v4(m.ambient));
            u.f4(s.products[i][1], v4(l.diffuse) * v4(m.diffuse));
            u.f4(s.products[i][2], v4(l.specular) * v4(m.specular));
        }
    }
}

glm::vec3 normalized_or_zero(const glm::vec3& v) {
    const float len = glm::length(v);
    return len > 0 ? v / len : v;
}

void upload(CompatLocations& u, const TracedGlState& st, const std::vector<const GlCall*>& switches) {
    for (size_t i = 0; i < static_cast<size_t>(kMaxLights); ++i) {
        const EyeLight& l = st.lights[i];
        const CompatLocations::Light& at = u.lights[i];
        u.f4(at.ambient, v4(l.params.ambient));
        u.f4(at.diffuse, v4(l.params.diffuse));
        u.f4(at.specular, v4(l.params.specular));
        u.f4(at.position, l.position);  // in eye space: the modelview at its glLightfv
        // Mesa's: the half vector of a light at infinity, whatever the light's w.
        u.f4(at.half_vector,
             glm::vec4(normalized_or_zero(normalized_or_zero(glm::vec3(l.position)) + glm::vec3(0, 0, 1)), 1.0f));
        u.f3(at.spot_direction, l.spot_direction);
        u.f1(at.spot_exponent, l.params.spot_exponent);
        u.f1(at.spot_cutoff, l.params.spot_cutoff);
        // cos(cutoff) in double, as Mesa computes it, and as Mesa never below 0 (the 180 of a
        // light that is no spotlight reads 0, where the GL specification would say -1).
        u.f1(at.spot_cos_cutoff,
             static_cast<float>(std::max(0.0, std::cos(static_cast<double>(l.params.spot_cutoff) * M_PI / 180.0))));
        u.f1(at.constant, l.params.constant_attenuation);
        u.f1(at.linear, l.params.linear_attenuation);
        u.f1(at.quadratic, l.params.quadratic_attenuation);
    }
    u.f4(u.light_model_ambient, v4(st.light_model.ambient));
    u.f4(u.color, st.color);
    u.i1(u.shade_flat, st.shade_model == ShadeModel::Flat);  // GL_FLAT: gl_Color is the last vertex's
    upload_materials(u, st);
    // The products as fixed function forms them: projection * modelview in one matrix.
    const glm::mat4 m[3] = {st.modelview, st.projection, st.projection * st.modelview};
    for (size_t k = 0; k < 3; ++k) {
        if (u.matrices[k][0] >= 0) u.mat4(u.matrices[k][0], m[k]);
        if (u.matrices[k][2] >= 0) u.mat4(u.matrices[k][2], glm::transpose(m[k]));
        if (u.matrices[k][1] < 0 && u.matrices[k][3] < 0) continue;
        const glm::mat4 inv = glm::inverse(m[k]);
        u.mat4(u.matrices[k][1], inv);
        u.mat4(u.matrices[k][3], glm::transpose(inv));
    }
    u.mat3(u.normal_matrix, gl_normal_matrix(st.modelview));
    // GLSL 1.20 has no built-in for these (local_viewer, two_side, lights_enabled): the command
    // list sets them on the student's program by name, as the desktop's glUniform1i does.
    for (const GlCall* c : switches) u.i1(u.switch_at(c->array_name), static_cast<int>(c->v[0]));
}

}  // namespace

struct Gl33Renderer::Students {
    struct Held {
        StudentShader source;
        StudentBuild build;
        bool emulator_uniforms = false;  // a #version 330 vertex stage: the Shader version's names
        std::unique_ptr<CompatLocations> u;
    };
    GlslTarget target = GlslTarget::Core330;
    std::vector<Held> held;  // most recently used last
    StudentShader fallback;
    unsigned generation = 0;

    Held& find_or_build(const StudentShader& shader) {
        for (size_t i = 0; i < held.size(); ++i)
            if (held[i].source == shader) {
                const auto at = held.begin() + static_cast<std::ptrdiff_t>(i);
                std::rotate(at, at + 1, held.end());
                return held.back();
            }
        if (held.size() >= StudentPrograms::kHeld) {
            if (held.front().build.program) glDeleteProgram(held.front().build.program);
            held.erase(held.begin());
        }
        Held h;
        h.source = shader;
        h.build = build(shader, target);
        h.emulator_uniforms = glsl_dialect(shader.vertex) == GlslDialect::Core330;
        held.push_back(std::move(h));
        ++generation;
        return held.back();
    }
    Held* of_program(GLuint p) {
        for (Held& h : held)
            if (h.build.program == p) return &h;
        return nullptr;
    }
    void clear() {
        for (Held& h : held)
            if (h.build.program) glDeleteProgram(h.build.program);
        held.clear();
        ++generation;
    }
};

void Gl33Renderer::StudentsDeleter::operator()(Students* s) const { delete s; }  // GL objects die with their context

void Gl33Renderer::make_students() {
    students_.reset(new Students);
    students_->target = polygon_mode_ ? GlslTarget::Core330 : GlslTarget::Es300;
}

void Gl33Renderer::clear_students() { students_->clear(); }

unsigned Gl33Renderer::generation() const { return generation_ + students_->generation; }

StudentPrograms::Drawn Gl33Renderer::student_program(const StudentShader& shader) {
    Students& st = *students_;
    Students::Held& h = st.find_or_build(shader);
    if (h.build.ok()) return {h.build.program, true, &h.build};
    if (st.fallback.active() && !(st.fallback == shader)) {
        // The held entries move as they are used: the failing one's build is found again after.
        const unsigned instead = st.find_or_build(st.fallback).build.program;
        return {instead, false, &st.find_or_build(shader).build};
    }
    return {0, false, &h.build};
}

void Gl33Renderer::set_student_fallback(const StudentShader& instead) {
    if (instead == students_->fallback) return;
    students_->fallback = instead;
    ++students_->generation;  // a picture drawn by the old fallback may differ
}

bool Gl33Renderer::student_takes_emulator_uniforms(unsigned program) const {
    const Students::Held* h = students_->of_program(program);
    return h && h->emulator_uniforms;
}

void Gl33Renderer::upload_student(unsigned program, const TracedGlState& st, const std::vector<const GlCall*>& switches,
                                  bool materials_only) {
    Students::Held* h = students_->of_program(program);
    if (!h || h->emulator_uniforms) return;
    if (!h->u) h->u = std::make_unique<CompatLocations>(program);
    if (materials_only)
        upload_materials(*h->u, st);
    else
        upload(*h->u, st, switches);
}

}  // namespace gt
