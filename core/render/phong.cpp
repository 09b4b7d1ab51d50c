// phong.cpp: building a GLSL program in the current context (phong.h; the sources: phong_source.cpp).
#include "core/render/phong.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <vector>

namespace gt {

namespace {

std::string shader_log(GLuint shader) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> buf(static_cast<size_t>(len > 0 ? len : 1));
    glGetShaderInfoLog(shader, static_cast<GLsizei>(buf.size()), nullptr, buf.data());
    return buf.data();
}

}  // namespace

ShaderBuild build_program(const std::string& vertex_source, const std::string& fragment_source) {
    ShaderBuild out;
    GLuint shaders[2] = {glCreateShader(GL_VERTEX_SHADER), glCreateShader(GL_FRAGMENT_SHADER)};
    const std::string* sources[2] = {&vertex_source, &fragment_source};
    static const char* names[2] = {"vertex shader", "fragment shader"};
    bool ok = true;
    for (int i = 0; i < 2; ++i) {
        const char* src = sources[i]->c_str();
        glShaderSource(shaders[i], 1, &src, nullptr);
        glCompileShader(shaders[i]);
        GLint status = 0;
        glGetShaderiv(shaders[i], GL_COMPILE_STATUS, &status);
        if (!status) {
            ok = false;
            out.log += std::string(names[i]) + ": " + shader_log(shaders[i]);
        }
    }
    if (ok) {
        GLuint prog = glCreateProgram();
        glAttachShader(prog, shaders[0]);
        glAttachShader(prog, shaders[1]);
        glLinkProgram(prog);
        GLint status = 0;
        glGetProgramiv(prog, GL_LINK_STATUS, &status);
        if (status) {
            out.program = prog;
        } else {
            GLint len = 0;
            glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
            std::vector<char> buf(static_cast<size_t>(len > 0 ? len : 1));
            glGetProgramInfoLog(prog, static_cast<GLsizei>(buf.size()), nullptr, buf.data());
            out.log += std::string("link: ") + buf.data();
            glDeleteProgram(prog);
        }
    }
    glDeleteShader(shaders[0]);
    glDeleteShader(shaders[1]);
    return out;
}

}  // namespace gt
