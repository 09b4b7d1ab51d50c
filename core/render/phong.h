// phong.h: per-pixel Phong shading in GLSL 1.20 that reads the very same fixed-function state
// (gl_LightSource[], gl_FrontMaterial, gl_BackMaterial, gl_LightModel), so every control of the
// tutor keeps working when the equation moves from the vertices to the pixels.
#pragma once

#include <string>

namespace gt {

const char* phong_vertex_source();
const char* phong_fragment_source();

struct ShaderBuild {
    unsigned program = 0;  // 0 when compiling or linking failed
    std::string log;       // the compiler's and linker's messages
};

// Compiles and links in the current context (needs GL 2.0).
ShaderBuild build_program(const std::string& vertex_source, const std::string& fragment_source);

}  // namespace gt
