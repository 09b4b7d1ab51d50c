// student_program.cpp: a student's shader compiled and linked (student_program.h).
#include "core/shader/student_program.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>

namespace gt {

namespace {

std::string info_log(GLuint object, bool program) {
    GLint len = 0;
    if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
    else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<size_t>(len > 0 ? len : 1), '\0');
    if (program) glGetProgramInfoLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
    else glGetShaderInfoLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

// A compiled shader object (0 when it failed: its messages are in `out`).
GLuint compile(const std::string& source, ShaderStage stage, std::vector<GlslDiagnostic>& out,
               std::vector<int>* unbounded) {
    if (auto d = check_glsl(source, stage)) {
        out.push_back(*d);
        return 0;
    }
    const BoundedGlsl bounded = bound_loops(source, stage);
    if (unbounded) *unbounded = bounded.unbounded_lines;
    const GLuint shader = glCreateShader(stage == ShaderStage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    const char* text = bounded.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint status = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &status);
    for (GlslDiagnostic& d : parse_glsl_log(info_log(shader, false), stage)) out.push_back(std::move(d));
    if (status) return shader;
    glDeleteShader(shader);
    // A driver that fails without a message still says something at the student's stage.
    bool any_error = false;
    for (const GlslDiagnostic& d : out) any_error |= d.stage == stage && d.message.rfind("warning: ", 0) != 0;
    if (!any_error) out.push_back({stage, 0, "did not compile (the driver gave no message)"});
    return 0;
}

}  // namespace

std::vector<GlslDiagnostic> check_stage(const std::string& source, ShaderStage stage) {
    std::vector<GlslDiagnostic> out;
    if (const GLuint shader = compile(source, stage, out, nullptr)) glDeleteShader(shader);
    return out;
}

StudentBuild build_student_program(const StudentShader& shader) {
    StudentBuild b;
    const GLuint vs = compile(shader.vertex, ShaderStage::Vertex, b.diagnostics, &b.unbounded_vertex_lines);
    const GLuint fs = compile(shader.fragment, ShaderStage::Fragment, b.diagnostics, &b.unbounded_fragment_lines);
    if (vs && fs) {
        const GLuint program = glCreateProgram();
        glAttachShader(program, vs);
        glAttachShader(program, fs);
        glLinkProgram(program);
        GLint status = 0;
        glGetProgramiv(program, GL_LINK_STATUS, &status);
        if (status) {
            b.program = program;
        } else {
            // Link messages name no line of either stage (an unmatched varying, a missing main).
            std::string log = info_log(program, true);
            for (GlslDiagnostic& d : parse_glsl_log(log, ShaderStage::Fragment)) {
                d.line = 0;
                d.message = "link: " + d.message;
                b.diagnostics.push_back(std::move(d));
            }
            if (log.find_first_not_of(" \n\r\t") == std::string::npos)
                b.diagnostics.push_back({ShaderStage::Fragment, 0, "link: the program did not link"});
            glDeleteProgram(program);
        }
    }
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return b;
}

StudentPrograms::Held& StudentPrograms::find_or_build(const StudentShader& shader) {
    for (std::size_t i = 0; i < held_.size(); ++i)
        if (held_[i].source == shader) {
            std::rotate(held_.begin() + static_cast<std::ptrdiff_t>(i), held_.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                        held_.end());
            return held_.back();
        }
    if (held_.size() >= kHeld) {
        if (held_.front().build.program) glDeleteProgram(held_.front().build.program);
        held_.erase(held_.begin());
    }
    held_.push_back({shader, build_student_program(shader)});
    ++generation_;
    return held_.back();
}

StudentPrograms::Drawn StudentPrograms::get(const StudentShader& shader) {
    Held& h = find_or_build(shader);
    if (h.build.ok()) return Drawn{h.build.program, true, &h.build};
    const StudentBuild* build = &h.build;
    if (fallback_.active() && !(fallback_ == shader)) {
        // The held entries move as they are used: the failing one's build is found again after.
        const unsigned instead = find_or_build(fallback_).build.program;
        build = &find_or_build(shader).build;
        return Drawn{instead, false, build};
    }
    return Drawn{0, false, build};
}

void StudentPrograms::set_fallback(const StudentShader& instead) {
    if (instead == fallback_) return;
    fallback_ = instead;
    ++generation_;  // a picture drawn by the old fallback may differ
}

void StudentPrograms::clear() {
    for (Held& h : held_)
        if (h.build.program) glDeleteProgram(h.build.program);
    held_.clear();
    ++generation_;
}

std::string describe(const GlslDiagnostic& d) {
    std::string s = std::string(stage_name(d.stage)) + " shader";
    if (d.line > 0) s += ", line " + std::to_string(d.line);
    return s + ": " + d.message;
}

}  // namespace gt
