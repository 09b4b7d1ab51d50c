// printer.h: prints a GL command list as the C code it is. The command window shows this text,
// exports write it; nothing else produces code.
#pragma once

#include <string>
#include <vector>

#include "core/code/gl_calls.h"

namespace gt {

// Where one printed number sits in the text, and which parameter component it shows.
struct NumberSpan {
    size_t begin = 0, end = 0;  // byte offsets into CodeText::text
    std::string param_path;     // "lights[0].position"; empty when the number is not editable
    int component = 0;
    int call_index = -1;        // the GlCall that uses it
    bool is_bool = false;       // GL_TRUE / GL_FALSE, GL_SMOOTH / GL_FLAT, glEnable/glDisable
};

struct PrintOptions {
    bool round_trip = false;    // false: two decimals, as on screen; true: every float exact
    int decimals = 2;
    bool show_disabled_lights = false;  // glDisable(GL_LIGHTn) of lights never enabled
    bool show_setup = true;             // glClearColor, glEnable(GL_DEPTH_TEST)
    bool show_projection = true;
    std::string indent;                 // prefixed to every line
    // When set, printed in place of gluPerspective's aspect number: a C expression such as
    // "(GLfloat) width / (GLfloat) height" for an exported program's reshape function.
    std::string perspective_aspect;
    // The Shader version: each call printed as the OpenGL 3.3 core code that replaces it (the
    // uniforms of core/render/gl33.h, the matrices kept in C arrays), the fixed-function call above it
    // as a comment. The declarations and every number stay where they were, and editable.
    // The helpers it calls (mat4_rotate, eye_point, draw_model, ...) are the gl33 export's.
    bool gl33 = false;
};

struct CodeText {
    std::string text;
    std::vector<NumberSpan> spans;
    std::vector<int> line_call;  // for each line, the first call printed on it (or -1)
};

CodeText print_code(const std::vector<GlCall>& calls, const PrintOptions& opt = {});

// "2.00" (display) or the shortest C float literal that reads back to exactly v ("0.427451f").
std::string format_float(float v, bool round_trip, int decimals = 2);

}  // namespace gt
