// export.h: the code a student takes home. Both forms are printed from the same command list
// the tutor executes, so the exported code is exactly what makes the picture.
//
//   snippet  the command window's code with every float exact: C99 declarations and
//            statements that go inside a function body (a GLUT display function, say); they
//            call draw_model(), which the student supplies.
//   glut     a complete GLUT program that opens a window of the view's size and draws the
//            same picture: the same projection, camera, clear colour, lighting code and the
//            same triangles (the model's data at the bottom of the file). It builds with
//            `cc -std=c99 -Wall -Wextra -Werror prog.c -lglut -lGLU -lGL -lm`.
//   gl33     a complete OpenGL 3.3 core program (GLFW) drawing the same picture without fixed
//            function: the lighting code as uniforms of the GLSL 3.30 emulator (core/render/gl33.h),
//            each fixed-function call in a comment above its replacement, the matrices in C.
//            It builds with `cc -std=c99 -Wall -Wextra -Werror prog.c -lglfw -lGL -lm`.
//
// Nothing here needs GL: exporting runs in either executable and in the window's menu.
#pragma once

#include <string>
#include <vector>

#include "core/code/gl_calls.h"
#include "core/models/mesh.h"
#include "core/state/scene.h"

namespace gt {

enum class ExportFormat { Snippet, Glut, Gl33 };

// "snippet" / "glut" / "gl33"; false for anything else.
bool parse_export_format(const std::string& s, ExportFormat& out);
const char* export_format_name(ExportFormat f);

struct ExportOptions {
    ExportFormat format = ExportFormat::Snippet;
    // The screen view's size: gluPerspective's aspect ratio (snippet) and the window (glut).
    int width = 512, height = 512;
    // glut: the window's title; empty means "gltutor: <tutor> tutor".
    std::string window_title;
};

// The command list the export prints: the screen view's, for a width x height viewport.
std::vector<GlCall> export_calls(const Scene& s, int width, int height);

// The snippet: a one-line comment saying what produced it, then the code as the command
// window shows it, with enough digits to round-trip every float. Ends with a newline.
std::string export_snippet(const Scene& s, const ExportOptions& opt = {});

// The complete GLUT program drawing `mesh` (the scene's model, as load_model gives it).
std::string export_glut_program(const Scene& s, const Mesh& mesh, const ExportOptions& opt);
std::string export_glut_program(const Scene& s, const Mesh& mesh, int width, int height);

// The OpenGL 3.3 core program drawing `mesh`.
std::string export_gl33_program(const Scene& s, const Mesh& mesh, const ExportOptions& opt);

// Whichever opt.format asks for; glut loads the scene's model (throws ModelError).
std::string export_code(const Scene& s, const ExportOptions& opt);

// Writes exported code atomically (gt::write_file_atomic): on any failure the old file, if
// any, is left as it was and no partial file appears. Throws std::runtime_error (one line).
void write_export_file(const std::string& path, const std::string& code);

// A file name to offer in a save dialog: "lightmaterial.c", "lightposition-snippet.c".
std::string suggested_export_filename(const Scene& s, ExportFormat f);

// Whether the screen view draws the model in its OBJ groups' own materials (lightposition)
// rather than the panel's material for the whole model (lightmaterial).
bool draws_obj_materials(const Scene& s);

}  // namespace gt
