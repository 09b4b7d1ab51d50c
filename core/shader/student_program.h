// student_program.h: a student's shader made into a GL program in the current context, through
// the checks and the loop bound of glsl_source.h, with every message at the student's own line.
// The one path by which a student's GLSL reaches a driver (the window, OSMesa, `shader check`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/shader/glsl_source.h"
#include "core/state/scene.h"

namespace gt {

struct StudentBuild {
    unsigned program = 0;                   // 0: it did not compile or link
    std::vector<GlslDiagnostic> diagnostics; // errors (and warnings) of both stages and the link
    std::vector<int> unbounded_vertex_lines, unbounded_fragment_lines;  // loops that never end
    bool ok() const { return program != 0; }
};

// Checks, bounds and compiles one stage on its own (a shader object, deleted again): what
// `gltutor shader check` does for a file.
std::vector<GlslDiagnostic> check_stage(const std::string& source, ShaderStage stage);

// Checks, bounds, compiles and links both stages (needs GL 2.0). A stage that fails its checks
// is not compiled at all; diagnostics list everything found, the vertex stage's first.
StudentBuild build_student_program(const StudentShader& shader);

// The students' programs of one GL context, as the renderer draws them: each source built once
// and kept while it is among the last few used (the window's own shader, an exercise's target,
// the grading of another answer), so that going back and forth builds nothing.
// A source that does not build draws nothing (0) unless a fallback names the program to draw
// instead: the window names the last source of the student's that built, so the screen never
// goes black for a typo (Shdr's rule), and `current` then says it is not this source's picture.
// Headless commands set none: there a source that does not build is an error.
class StudentPrograms {
public:
    StudentPrograms() = default;
    StudentPrograms(const StudentPrograms&) = delete;
    StudentPrograms& operator=(const StudentPrograms&) = delete;

    struct Drawn {
        unsigned program = 0;       // what draws: this source's program, or the fallback's, or 0
        bool current = false;       // program is this source's
        const StudentBuild* build = nullptr;  // this source's build: its diagnostics
    };
    // Builds `shader` unless it is held already (needs the owning context current).
    Drawn get(const StudentShader& shader);
    // What draws in place of any source that does not build (when it builds itself); an
    // inactive shader: nothing.
    void set_fallback(const StudentShader& instead);
    // A literal being dragged (the Shader page): while set, a source that is `base` with the
    // bytes [begin, end) of `stage` replaced by another number is drawn by one program built
    // once, with the literal made a uniform set to that number, instead of a program compiled
    // for each value (a compile is tens of milliseconds on software GL; a drag moves each
    // frame). Where the literal cannot be a uniform (a constant expression, an array size), the
    // variant does not build and each value is compiled as before.
    struct LiveLiteral {
        StudentShader base;
        ShaderStage stage = ShaderStage::Fragment;
        std::size_t begin = 0, end = 0;
    };
    void set_live_literal(std::optional<LiveLiteral> live);

    // Changes whenever a program is built or dropped.
    unsigned generation() const { return generation_; }
    // Deletes the programs (with the owning context current).
    void clear();

    static constexpr std::size_t kHeld = 8;

private:
    struct Held {
        StudentShader source;
        StudentBuild build;
    };
    Held& find_or_build(const StudentShader& shader, bool checked = false);
    // The live literal's program and the value `shader` gives it, when `shader` is its base
    // with another number in its place.
    std::optional<Drawn> live_drawn(const StudentShader& shader);
    std::optional<LiveLiteral> live_;
    StudentShader live_variant_;  // base with the literal a uniform (gltutor_ names: no student's)
    std::vector<Held> held_;  // most recently used last
    StudentShader fallback_;
    unsigned generation_ = 0;
};

// "fragment shader, line 7: 'foo' undeclared": one diagnostic as a line for a status bar or a
// log; the command line puts the file's name in front instead (FILE:LINE: message).
std::string describe(const GlslDiagnostic& d);

}  // namespace gt
