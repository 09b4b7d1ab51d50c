// compare_quad.cpp: see compare_quad.h.
#include "ui/lessons/compare_quad.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#endif

#include <array>
#include <cstdio>

#include "core/render/phong.h"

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
// An immediate-mode quad: corners at -1..1 (no matrix), texture coordinates 0..1.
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

namespace {

// The GL state the quad changes, saved and put back as it was (queries, no flush: cheaper than
// glPushAttrib(GL_ALL_ATTRIB_BITS), which re-validates all of fixed function's state after).
class SavedState {
public:
    SavedState() {
        for (size_t i = 0; i < kCaps.size(); ++i) enabled_[i] = glIsEnabled(kCaps[i]);
        glGetIntegerv(GL_VIEWPORT, viewport_);
        glGetIntegerv(GL_SCISSOR_BOX, scissor_);
        glGetIntegerv(GL_BLEND_SRC_RGB, &blend_[0]);
        glGetIntegerv(GL_BLEND_DST_RGB, &blend_[1]);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend_[2]);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &blend_[3]);
        glGetBooleanv(GL_COLOR_WRITEMASK, mask_);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &active_);
        for (int u = 0; u < 2; ++u) {
            glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
            glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture_[u]);
        }
#ifdef __EMSCRIPTEN__
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
#else
        glGetIntegerv(GL_POLYGON_MODE, polygon_mode_);
#endif
        for (GLenum cap : kCaps) glDisable(cap);
    }
    ~SavedState() {
        for (size_t i = 0; i < kCaps.size(); ++i) (enabled_[i] ? glEnable : glDisable)(kCaps[i]);
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        glScissor(scissor_[0], scissor_[1], scissor_[2], scissor_[3]);
        glBlendFuncSeparate(static_cast<GLenum>(blend_[0]), static_cast<GLenum>(blend_[1]), static_cast<GLenum>(blend_[2]),
                            static_cast<GLenum>(blend_[3]));
        glColorMask(mask_[0], mask_[1], mask_[2], mask_[3]);
        glUseProgram(static_cast<GLuint>(program_));
        for (int u = 1; u >= 0; --u) {
            glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
            glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture_[u]));
        }
        glActiveTexture(static_cast<GLenum>(active_));
#ifdef __EMSCRIPTEN__
        glBindVertexArray(static_cast<GLuint>(vertex_array_));
#else
        glPolygonMode(GL_FRONT, static_cast<GLenum>(polygon_mode_[0]));
        glPolygonMode(GL_BACK, static_cast<GLenum>(polygon_mode_[1]));
#endif
    }
    SavedState(const SavedState&) = delete;
    SavedState& operator=(const SavedState&) = delete;

private:
    // What could stand between a texel and its pixel, all off meanwhile (blending and the
    // scissor set again by the caller).
#ifdef __EMSCRIPTEN__
    static constexpr std::array<GLenum, 7> kCaps = {GL_DEPTH_TEST, GL_CULL_FACE, GL_BLEND, GL_SCISSOR_TEST,
                                                    GL_STENCIL_TEST, GL_DITHER, GL_POLYGON_OFFSET_FILL};
#else
    static constexpr std::array<GLenum, 9> kCaps = {GL_DEPTH_TEST,   GL_CULL_FACE, GL_BLEND,
                                                    GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_DITHER,
                                                    GL_ALPHA_TEST,   GL_COLOR_LOGIC_OP, GL_POLYGON_OFFSET_FILL};
#endif
    std::array<GLboolean, kCaps.size()> enabled_{};
    GLint viewport_[4]{}, scissor_[4]{}, blend_[4]{}, program_ = 0, active_ = GL_TEXTURE0, texture_[2]{};
    GLboolean mask_[4]{};
#ifdef __EMSCRIPTEN__
    GLint vertex_array_ = 0;
#else
    GLint polygon_mode_[2]{GL_FILL, GL_FILL};
#endif
};

}  // namespace

bool CompareQuad::draw(unsigned picture, unsigned student, const Viewport& vp, const Viewport& clip, float alpha,
                       float gain) {
    if (clip.width <= 0 || clip.height <= 0) return true;
    if (!ready()) return false;
    const SavedState saved;
#ifdef __EMSCRIPTEN__
    glBindVertexArray(0);
#else
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
#endif
    if (alpha < 1) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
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
#ifdef __EMSCRIPTEN__
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
#else
    // The corners as the vertex shader takes them: gl_Vertex already in clip space.
    glBegin(GL_TRIANGLE_STRIP);
    glTexCoord2f(0, 0);
    glVertex2f(-1, -1);
    glTexCoord2f(1, 0);
    glVertex2f(1, -1);
    glTexCoord2f(0, 1);
    glVertex2f(-1, 1);
    glTexCoord2f(1, 1);
    glVertex2f(1, 1);
    glEnd();
#endif
    return true;
}

}  // namespace gt::ui
