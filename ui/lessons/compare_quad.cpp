// compare_quad.cpp: see compare_quad.h.
#include "ui/lessons/compare_quad.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#endif

#include <cstdio>

#include "core/render/phong.h"
#include "ui/frame/view_cache.h"

namespace gt::ui {

namespace {

// What the two GLSL dialects call the same things.
#ifdef __EMSCRIPTEN__
constexpr const char* kVertex = R"(#version 300 es
// A strip of four vertices made from their index: the viewport's corners.
out vec2 uv;
void main() {
    vec2 corner = vec2(float(gl_VertexID % 2), float(gl_VertexID / 2));
    uv = corner;
    gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
)";
constexpr const char* kFragmentHeader = R"(#version 300 es
precision highp float;
#define VARYING in
#define TEXTURE texture
out vec4 frag_colour;
#define FRAG_COLOUR frag_colour
)";
#else
constexpr const char* kVertex = R"(#version 120
// The immediate-mode quad of draw_texture_quad(): corners at -1..1, texture coordinates 0..1.
varying vec2 uv;
void main() {
    uv = gl_MultiTexCoord0.xy;
    gl_Position = gl_Vertex;
}
)";
constexpr const char* kFragmentHeader = R"(#version 120
#define VARYING varying
#define TEXTURE texture2D
#define FRAG_COLOUR gl_FragColor
)";
#endif

constexpr const char* kFragmentBody = R"(
VARYING vec2 uv;
uniform sampler2D picture;  // the target's picture (or any texture drawn over the view)
uniform sampler2D student;  // the difference: the student's picture, copied from the framebuffer
uniform bool difference;
uniform float alpha;        // the texture's opacity
uniform float gain;         // the difference's amplification
void main() {
    vec4 t = TEXTURE(picture, uv);
    if (!difference) {
        FRAG_COLOUR = vec4(t.rgb, t.a * alpha);
        return;
    }
    // In whole 8-bit levels, as a program reading both pictures' bytes computes it.
    vec3 levels = floor(abs(TEXTURE(student, uv).rgb - t.rgb) * 255.0 + 0.5);
    FRAG_COLOUR = vec4(floor(min(levels * gain, vec3(255.0))) / 255.0, 1.0);
}
)";

}  // namespace

std::string CompareQuad::vertex_source() { return kVertex; }
std::string CompareQuad::fragment_source() { return std::string(kFragmentHeader) + kFragmentBody; }

CompareQuad::~CompareQuad() { release(); }

void CompareQuad::release() {
    if (program_) glDeleteProgram(program_);
    program_ = 0;
    tried_ = false;
}

bool CompareQuad::ready() {
    if (tried_) return program_ != 0;
    tried_ = true;
    const ShaderBuild b = build_program(vertex_source(), fragment_source());
    program_ = b.program;
    log_ = b.log;
    if (!program_) {
        std::fprintf(stderr, "gltutor: the compare view's program did not build: %s\n", log_.c_str());
        return false;
    }
    u_picture_ = glGetUniformLocation(program_, "picture");
    u_student_ = glGetUniformLocation(program_, "student");
    u_difference_ = glGetUniformLocation(program_, "difference");
    u_alpha_ = glGetUniformLocation(program_, "alpha");
    u_gain_ = glGetUniformLocation(program_, "gain");
    return true;
}

bool CompareQuad::draw_texture(unsigned texture, const Viewport& vp, const Viewport& clip, float alpha) {
    return draw(texture, 0, vp, clip, alpha, 0);
}

bool CompareQuad::draw_difference(unsigned student, unsigned target, const Viewport& vp, const Viewport& clip,
                                  float gain) {
    return draw(target, student, vp, clip, 1, gain);
}

bool CompareQuad::draw(unsigned picture, unsigned student, const Viewport& vp, const Viewport& clip, float alpha,
                       float gain) {
    if (clip.width <= 0 || clip.height <= 0) return true;
    if (!ready()) return false;
#ifndef __EMSCRIPTEN__
    begin_texel_for_pixel();  // glPopAttrib() below undoes all but glUseProgram
#else
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DITHER);
    GLint vertex_array = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array);
    glBindVertexArray(0);
#endif
    if (alpha < 1) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(clip.x, clip.y, clip.width, clip.height);
    glUseProgram(program_);
    glUniform1i(u_picture_, 0);
    glUniform1i(u_student_, 1);
    glUniform1i(u_difference_, student != 0);
    glUniform1f(u_alpha_, alpha);
    glUniform1f(u_gain_, gain);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, student);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, picture);
#ifndef __EMSCRIPTEN__
    draw_texture_quad();
    glUseProgram(0);
    glPopAttrib();
#else
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glUseProgram(0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindVertexArray(static_cast<GLuint>(vertex_array));
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
#endif
    return true;
}

}  // namespace gt::ui
