// export_parts.h: the pieces the complete programs (GLUT, OpenGL 3.3) both print: the size
// checks, C literals for strings, floats and shader sources, and the model's data as C arrays.
// Internal to core/code/export*.cpp; nothing else should need it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/code/export.h"
#include "core/models/mesh.h"
#include "core/shader/glsl_source.h"
#include "core/state/scene.h"

namespace gt::export_parts {

void check_size(const ExportOptions& opt);  // throws std::invalid_argument below 1x1
std::string size_text(const ExportOptions& opt);  // "512x512"
// A mesh number as a C float literal that reads back to exactly the same float.
std::string mesh_float(float v);
std::string c_string(const std::string& s);  // a C string literal for arbitrary text
std::string comment_safe(std::string s);     // text that cannot end a C block comment
std::string describe_model(const Scene& s, const Mesh& m);
void put_material_values(std::string& out, const Material& m);

template <typename T, typename F>
void put_array(std::string& out, const std::vector<T>& v, size_t per_line, F&& format) {
    for (size_t i = 0; i < v.size(); ++i) {
        out += i % per_line == 0 ? "    " : " ";
        out += format(v[i]);
        out += ",";
        if (i % per_line == per_line - 1 || i + 1 == v.size()) out += "\n";
    }
}

// The model's arrays (vertices, normals, indices) and, when it needs them, its groups and their
// materials, as C data. `simple`: one group in the lighting code's material.
struct ModelData {
    std::string text;
    bool empty = false, simple = true, materials = false;
};
ModelData model_data(const Scene& s, const Mesh& m);

// The shader sources as C string literals, one line each.
std::string shader_literal(const char* name, const std::string& src);

// ---- a student's shader (the state's `shader`) --------------------------------------------

// Both stages as an exported program compiles them, which is how gltutor's renderer compiles
// them: the student's text checked (check_glsl) and its loops bounded (bound_loops), so that a
// loop in the export cannot hang the student's machine either.
struct ExportedShader {
    std::string vertex, fragment;  // bound_loops' text, line for line the student's
    GlslDialect dialect = GlslDialect::Lecture;  // Core330 when either stage is #version 330
};
// Throws std::runtime_error, one line naming the field and the line, when a stage fails
// check_glsl: "field shader.fragment: line 3: #extension is not allowed ...".
ExportedShader exported_shader(const StudentShader& s);

// The C code that declares the two sources (student_vertex_source, student_fragment_source)
// and defines make_student_program(): it compiles and links them, and on any error prints the
// compiler's log to stderr and exits with status 1. Needs <stdio.h>, <stdlib.h> and GL 2.0.
std::string student_program_code(const ExportedShader& sh);

// The student's own text (not bounded) inside a C block comment, each line indented by
// `indent`: nothing in it can end the comment or draw a warning from -Wall.
std::string shader_as_comment(const std::string& src, const std::string& indent);

}  // namespace gt::export_parts
