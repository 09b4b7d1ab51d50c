// student_program.cpp: a student's shader compiled and linked (student_program.h).
#include "core/shader/student_program.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdlib>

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
// checked: check_glsl has passed the text already (what gltutor itself made of a student's
// checked text holds its reserved names, which the check refuses in a student's).
GLuint compile(const std::string& source, ShaderStage stage, std::vector<GlslDiagnostic>& out,
               std::vector<int>* unbounded, bool checked = false) {
    if (auto d = checked ? std::nullopt : check_glsl(source, stage)) {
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

namespace {

StudentBuild build_checked(const StudentShader& shader, bool checked) {
    StudentBuild b;
    const GLuint vs = compile(shader.vertex, ShaderStage::Vertex, b.diagnostics, &b.unbounded_vertex_lines, checked);
    const GLuint fs =
        compile(shader.fragment, ShaderStage::Fragment, b.diagnostics, &b.unbounded_fragment_lines, checked);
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

}  // namespace

StudentBuild build_student_program(const StudentShader& shader) { return build_checked(shader, false); }

StudentPrograms::Held& StudentPrograms::find_or_build(const StudentShader& shader, bool checked) {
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
    held_.push_back({shader, build_checked(shader, checked)});
    ++generation_;
    return held_.back();
}

void StudentPrograms::set_live_literal(std::optional<LiveLiteral> live) {
    live_ = std::move(live);
    live_variant_ = {};
    if (!live_) return;
    live_variant_ = live_->base;
    std::string& text = live_->stage == ShaderStage::Vertex ? live_variant_.vertex : live_variant_.fragment;
    const std::string& base = live_->stage == ShaderStage::Vertex ? live_->base.vertex : live_->base.fragment;
    // The student's text is checked here, before gltutor's own name goes into it.
    if (live_->begin > live_->end || live_->end > base.size() || check_glsl(live_->base.vertex, ShaderStage::Vertex) ||
        check_glsl(live_->base.fragment, ShaderStage::Fragment)) {
        live_.reset();
        return;
    }
    // The uniform declared at the start of the first line (a declaration before any use; on a
    // line of its own it would shift every line after it). After the #version line, which
    // must come first.
    std::string body = base.substr(0, live_->begin) + "gltutor_live_literal" + base.substr(live_->end);
    size_t at = 0;
    const size_t first = body.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && body.compare(first, 8, "#version") == 0) at = body.find('\n', first) + 1;
    if (at == 0 && first != std::string::npos && body[first] == '#') {
        live_.reset();  // a preprocessor line first: no safe place on the first line
        return;
    }
    text = body.insert(at, "uniform float gltutor_live_literal; ");
}

std::optional<StudentPrograms::Drawn> StudentPrograms::live_drawn(const StudentShader& shader) {
    if (!live_) return std::nullopt;
    const bool vertex = live_->stage == ShaderStage::Vertex;
    const std::string& base = vertex ? live_->base.vertex : live_->base.fragment;
    const std::string& now = vertex ? shader.vertex : shader.fragment;
    if ((vertex ? shader.fragment != live_->base.fragment : shader.vertex != live_->base.vertex)) return std::nullopt;
    const size_t tail = base.size() - live_->end;
    if (now.size() < live_->begin + tail || now.compare(0, live_->begin, base, 0, live_->begin) != 0 ||
        now.compare(now.size() - tail, tail, base, live_->end, tail) != 0)
        return std::nullopt;
    const std::string number = now.substr(live_->begin, now.size() - tail - live_->begin);
    if (number.empty() || number.size() > 32 || number.find_first_not_of("0123456789.-+eE") != std::string::npos)
        return std::nullopt;
    char* end = nullptr;
    const float value = std::strtof(number.c_str(), &end);
    if (end != number.c_str() + number.size()) return std::nullopt;
    Held& h = find_or_build(live_variant_, true);
    if (!h.build.ok()) return std::nullopt;
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    glUseProgram(h.build.program);
    glUniform1f(glGetUniformLocation(h.build.program, "gltutor_live_literal"), value);
    glUseProgram(static_cast<GLuint>(previous));
    return Drawn{h.build.program, true, &h.build};
}

StudentPrograms::Drawn StudentPrograms::get(const StudentShader& shader) {
    if (auto live = live_drawn(shader)) return *live;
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
