// glsl_translate.h: a student's shader, in the lecture's dialect (GLSL 1.10/1.20 with the
// compatibility built-ins), made into GLSL ES 3.00 (WebGL 2: the page) or GLSL 3.30 core (an
// OpenGL 3.3 core context: `render --pipeline gl33`), for the fixed-function emulator
// (core/render/gl33.h), which uploads the built-ins' values as uniforms. Text only: no GL.
// It touches nothing but the text it is given.
//
// What it does to one stage, token by token (core/shader/glsl_tokens.h: never inside a comment):
//   - the student's #version line is emptied (the line stays, so every line keeps its number);
//   - two lines go first: the target's #version, then ONE line of everything gltutor declares:
//     the precision statements (ES), the built-ins the text uses as gltutor_-prefixed uniforms
//     (structs for a light source, a material, the products; arrays of 8 lights), attributes
//     (gltutor_Vertex at location 0, gltutor_Normal at 1) and the fragment output;
//   - each compatibility built-in becomes its gltutor_ name (gl_LightSource -> gltutor_LightSource,
//     gl_FragColor -> gltutor_FragColor, the built-in struct types too), ftransform() becomes
//     (gltutor_ModelViewProjectionMatrix * gltutor_Vertex); varying becomes out (vertex) or in
//     (fragment), attribute in; gl_FrontFacing, gl_Position, gl_FragCoord stay;
//   - a word the target reserves that the student's dialect does not (a variable called
//     `sample` or `flat`, a function called `round` in GLSL 1.10) becomes gltutor_id_WORD, so
//     that the target compiles what the lecture's dialect compiles;
//   - GL_ES in a preprocessor line becomes gltutor_GL_ES, undefined, as it is on the desktop;
//   - a vertex stage that writes gl_FrontColor or gl_BackColor writes a variable instead, its
//     main becomes gltutor_vertex_main, and a main() appended after the last line (behind a line
//     break of its own) calls it and sends the colours out clamped to [0, 1], as a
//     compatibility context clamps them before they are interpolated.
// Renames apply in preprocessor lines as well (#define LIGHT gl_LightSource[0]).
// A driver's line L of the result is the student's line L - lines_added: student_diagnostic()
// maps each diagnostic back, and its message's gltutor_ names back to the student's words. No
// #line directive: drivers do not agree on what the line after it is numbered.
//
// Run it on bound_loops' output (core/shader/glsl_source.h) after check_glsl passed on the
// student's own text: the names bound_loops adds (gltutor_loop, ...) are left alone, and so is
// the main() it appends to a fragment stage, but for its gl_FragColor / gl_FragData.
// A #version 330 text (the Core330 dialect) gets the two lines too (its #version emptied), and
// no rename: it is written for the emulator's own uniforms already.
#pragma once

#include <string>
#include <vector>

#include "core/shader/glsl_source.h"

namespace gt {

enum class GlslTarget { Es300, Core330 };

struct TranslatedGlsl {
    std::string text;     // what the driver compiles
    int lines_added = 0;  // lines before the student's first one
    // Each gltutor_ name put in the text, with the student's spelling of it: for messages.
    std::vector<std::pair<std::string, std::string>> renamed;
    // A gl_ name of the lecture's dialect that the emulator does not provide (gl_TexCoord, ...),
    // once each, at the student's line: the driver would only say "undeclared", and the
    // desktop's compatibility context has it.
    std::vector<GlslDiagnostic> unsupported;
};

TranslatedGlsl translate_glsl(const std::string& bounded_text, ShaderStage stage, GlslTarget target);

// A driver's diagnostic of the translated text at the student's line (0 when it points into
// what gltutor added), with gltutor_ names in its message spelled as the student wrote them.
GlslDiagnostic student_diagnostic(const GlslDiagnostic& driver, const TranslatedGlsl& t);

}  // namespace gt
