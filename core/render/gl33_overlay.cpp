// gl33_overlay.cpp: see gl33_overlay.h.
#include "core/render/gl33_overlay.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/gtc/type_ptr.hpp>

#include "core/render/gl33.h"
#include "core/render/phong.h"

namespace gt {

std::string Gl33Overlay::build(const std::string& header) {
    release_program();
    const ShaderBuild o = build_program(header + gl33_overlay_vertex_main(), header + gl33_overlay_fragment_main());
    program_ = o.program;
    if (!o.program) return o.log;
    view_projection_ = glGetUniformLocation(o.program, "view_projection");
    point_size_ = glGetUniformLocation(o.program, "point_size");
    color_ = glGetUniformLocation(o.program, "color");
    return "";
}

void Gl33Overlay::release_program() {
    if (program_) glDeleteProgram(program_);
    program_ = 0;
}

void Gl33Overlay::release() {
    release_program();
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    vao_ = vbo_ = 0;
}

void Gl33Overlay::draw(const std::vector<OverlayBatch>& batches, const glm::mat4& view_projection) {
    if (!program_) return;
    if (!vao_) {
        glGenVertexArrays(1, &vao_);
        glGenBuffers(1, &vbo_);
        glBindVertexArray(vao_);
        glBindBuffer(GL_ARRAY_BUFFER, vbo_);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    std::vector<glm::vec3> all;
    for (const OverlayBatch& b : batches) all.insert(all.end(), b.vertices.begin(), b.vertices.end());
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(all.size() * sizeof(glm::vec3)), all.data(), GL_STREAM_DRAW);
    glUseProgram(program_);
    glUniformMatrix4fv(view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
#ifndef __EMSCRIPTEN__
    glEnable(GL_PROGRAM_POINT_SIZE);  // OpenGL ES always takes gl_PointSize
#endif
    GLint first = 0;
    for (const OverlayBatch& b : batches) {
        glUniform4f(color_, b.colour.r, b.colour.g, b.colour.b, 1.0f);
        glUniform1f(point_size_, b.point_size);
        if (!b.depth_write) glDepthMask(GL_FALSE);
        const GLenum mode = b.kind == OverlayBatch::Kind::Points     ? GL_POINTS
                            : b.kind == OverlayBatch::Kind::LineLoop ? GL_LINE_LOOP
                                                                     : GL_LINES;
        glDrawArrays(mode, first, static_cast<GLsizei>(b.vertices.size()));
        if (!b.depth_write) glDepthMask(GL_TRUE);
        first += static_cast<GLint>(b.vertices.size());
    }
#ifndef __EMSCRIPTEN__
    glDisable(GL_PROGRAM_POINT_SIZE);
#endif
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace gt
