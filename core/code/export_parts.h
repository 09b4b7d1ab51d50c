// export_parts.h: the pieces the complete programs (GLUT, OpenGL 3.3) both print: the size
// checks, C literals for strings, floats and shader sources, and the model's data as C arrays.
// Internal to core/code/export*.cpp; nothing else should need it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/code/export.h"
#include "core/models/mesh.h"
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

}  // namespace gt::export_parts
