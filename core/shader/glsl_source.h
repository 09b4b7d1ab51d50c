// glsl_source.h: what gltutor does to a student's GLSL before any driver sees it, and how it
// reads back what the driver said. Text only: no GL, no windowing, so the window, the headless
// renderer, the page and the fuzzer all run the very same code.
//
// Three jobs, one per function:
//   check_glsl    refuses hostile text with one clear diagnostic (size, NUL, #extension,
//                 #include, a #version that is neither dialect, loops hidden in macros, nesting
//                 too deep for the compiler);
//   bound_loops   rewrites every for/while/do-while condition so that no invocation runs more
//                 than kGlslLoopBudget iterations in all; what it adds never shifts a line, so the
//                 driver's line numbers are the student's own on every driver (no #line needed);
//   parse_glsl_log turns a driver's info log (Mesa, NVIDIA, AMD, ANGLE/WebGL) into diagnostics
//                 at the student's lines.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gt {

enum class ShaderStage { Vertex, Fragment };
const char* stage_name(ShaderStage s);  // "vertex", "fragment"

// The two dialects a student may write (docs/shaders.md):
//   Lecture: GLSL 1.10 (no #version line, as the lecture prints its shaders) or #version 110 /
//            #version 120, with the compatibility built-ins (gl_LightSource, gl_FrontMaterial,
//            gl_FrontLightProduct, gl_ModelViewMatrix, gl_Vertex, ftransform(), ...);
//   Core330: #version 330 [core], the Shader version page's uniforms and attributes.
enum class GlslDialect { Lecture, Core330 };

// Far above any real shader (the lecture's two are under 1 KB each).
constexpr std::size_t kMaxGlslBytes = 64u << 10;
// Brackets ((, [, {) open inside one another; deeper text is refused before a compiler sees it.
constexpr int kMaxGlslNesting = 64;
// Loop iterations one shader invocation may run, all loops together (8 lights twice over is 16).
constexpr int kGlslLoopBudget = 1024;

struct GlslDiagnostic {
    ShaderStage stage = ShaderStage::Fragment;
    int line = 0;          // 1-based, in the student's own numbering; 0: not tied to a line
    std::string message;   // one line, without "ERROR:" or the driver's prefix
    bool operator==(const GlslDiagnostic&) const = default;
};

// The dialect the source's #version line names (none, 110 or 120: Lecture; 330: Core330).
// Call after check_glsl passed.
GlslDialect glsl_dialect(const std::string& source);

// The first reason the text must not reach a driver, or nothing. First the size (more than
// kMaxGlslBytes) and a NUL byte; then, in one pass, whichever of these comes first in the text:
//   - a #version other than 110, 120, 330 or 330 core, or not first (only comments may precede
//     it); #extension; #include;
//   - a #define whose body holds for, while or do, any ##, or brackets that do not match, or
//     that names a word of the text bound_loops adds (int, bool, true, false, if, return, void,
//     main, vec4, gl_FragColor, gl_FragData);
//   - brackets nested deeper than kMaxGlslNesting; an identifier that starts with gltutor_
//     (reserved for what bound_loops adds);
//   - where drivers could read the text differently from bound_loops (so a loop could hide from
//     it): a for or while not followed by its (, a for header without exactly two top-level ;,
//     a while condition with a ;, a preprocessor line inside a loop's header, code brackets
//     that do not match or never close, a backslash-newline outside a #define or inside a
//     comment, a /* comment that never ends or, in a preprocessor line, goes past its line, a #
//     that is not first on its line, a lone carriage return, a \ as the last byte.
// A text with no code (empty, only blanks, comments or preprocessor lines) is refused too ("the
// shader holds no code"), and so is one with no main at file scope (which the driver would
// name as bound_loops renamed it); both at line 0.
std::optional<GlslDiagnostic> check_glsl(const std::string& source, ShaderStage stage);

// One piece of text bound_loops added: removing every piece from BoundedGlsl::text gives the
// source back, byte for byte.
struct GlslInsertion {
    std::size_t at = 0;    // offset in BoundedGlsl::text
    std::size_t size = 0;
    bool operator==(const GlslInsertion&) const = default;
};

struct BoundedGlsl {
    std::string text;               // what the driver compiles: same line count, same lines
    int loops = 0;                  // for and while keywords rewritten
    std::vector<int> unbounded_lines;  // loops with no condition or a constant true one
                                       // (for(;;), while(true)): they always meet the budget
    std::vector<GlslInsertion> insertions;  // in order; only the appended main() holds a '\n'
};

// The source with each loop's condition C replaced by (C) && gltutor_loop() (an empty C by
// gltutor_loop()), and gltutor_loop()'s definition (a counter that stops at kGlslLoopBudget)
// inserted before the first token that is neither a comment nor a preprocessor line, on that
// token's own line; a token inside #if ... #endif is passed over for the first one after the
// block (so "#ifdef GL_ES / precision mediump float; / #endif" cannot hide it) unless a loop
// comes first. In the fragment stage of the Lecture dialect each main at file scope becomes
// gltutor_student_main, and after the last line, behind a line break of its own, a main() is
// appended that calls it and paints a pixel whose loops were cut magenta (1, 0, 1) (through
// gl_FragData[0] when the student writes that). Only insertions, none holding a line break
// but that last one: so every diagnostic the driver gives is at the student's line. Call after
// check_glsl passed (on other text it still returns, but bounds only what it can read).
BoundedGlsl bound_loops(const std::string& source, ShaderStage stage);

// The diagnostics in a driver's info log, at the student's lines (bound_loops keeps lines, so
// this only parses). Understands "0:12(5): error: ..." (Mesa), "0(12) : error C0000: ..."
// (NVIDIA), "ERROR: 0:12: ..." (AMD, ANGLE, Apple); a line of the log it cannot place becomes a
// diagnostic at line 0. Warnings are kept, marked "warning: ".
std::vector<GlslDiagnostic> parse_glsl_log(const std::string& log, ShaderStage stage);

}  // namespace gt
