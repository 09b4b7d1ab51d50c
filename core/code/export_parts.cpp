// export_parts.cpp: the pieces both complete programs print (core/code/export_parts.h).
#include "core/code/export_parts.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/code/printer.h"
#include "core/shader/glsl_source.h"

namespace gt::export_parts {

void check_size(const ExportOptions& opt) {
    if (opt.width < 1 || opt.height < 1)
        throw std::invalid_argument("export: the view size must be at least 1x1");
}

std::string size_text(const ExportOptions& opt) {
    return std::to_string(opt.width) + "x" + std::to_string(opt.height);
}


// A mesh number as a C float literal that reads back to exactly the same float, sign of zero
// included (format_float prints -0 as 0, which is right for the panel's numbers).
std::string mesh_float(float v) {
    if (v == 0 && std::signbit(v)) return "-0.0f";
    return format_float(v, true);
}

// A C string literal for arbitrary text.
std::string c_string(const std::string& s) {
    std::string out = "\"";
    for (unsigned char ch : s) {
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += static_cast<char>(ch);
        } else if (ch == '\n') {
            out += "\\n";
        } else if (ch < 0x20 || ch >= 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\%03o", ch);  // octal: cannot swallow a next digit
            out += buf;
        } else {
            out += static_cast<char>(ch);
        }
    }
    return out + "\"";
}

// Text inside a C block comment must not end it.
std::string comment_safe(std::string s) {
    for (size_t p; (p = s.find("*/")) != std::string::npos;) s.replace(p, 2, "* /");
    for (char& ch : s)
        if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f) ch = '?';
    return s;
}

// ---- the model's data -------------------------------------------------------------------


std::string describe_model(const Scene& s, const Mesh& m) {
    std::string what = is_builtin_model(s.model.name)
                           ? "gltutor's " + s.model.name + ", tessellation " + std::to_string(s.model.tessellation)
                           : s.model.name;
    return comment_safe(what) + ": " + std::to_string(m.vertex_count()) + " vertices, " +
           std::to_string(m.triangle_count()) + " triangles";
}

void put_material_values(std::string& out, const Material& m) {
    auto vec = [&](const Vec4& v) {
        std::string t = "{ ";
        for (int k = 0; k < 4; ++k) t += (k ? ", " : "") + format_float(v[static_cast<size_t>(k)], true);
        return t + " }";
    };
    out += "    { " + vec(m.ambient) + ", " + vec(m.diffuse) + ", " + vec(m.specular) + ",\n      " +
           vec(m.emission) + ", " + format_float(m.shininess, true) + " },\n";
}


ModelData model_data(const Scene& s, const Mesh& m) {
    ModelData d;
    std::string& out = d.text;
    out += "\n/* ---- The model (" + describe_model(s, m) + ") ----\n"
           " * Positions and normals, x y z per vertex, and counter-clockwise triangles. */\n";
    const bool empty = d.empty = m.indices.empty() || m.positions.empty();
    if (!empty) {
        out += "static const GLfloat model_vertices[" + std::to_string(m.positions.size()) + "] = {\n";
        put_array(out, m.positions, 9, mesh_float);
        out += "};\n\nstatic const GLfloat model_normals[" + std::to_string(m.normals.size()) + "] = {\n";
        put_array(out, m.normals, 9, mesh_float);
        out += "};\n\nstatic const GLuint model_indices[" + std::to_string(m.indices.size()) + "] = {\n";
        put_array(out, m.indices, 15, [](uint32_t i) { return std::to_string(i); });
        out += "};\n";
    }

    // The OBJ's own materials, when the tutor draws the model in them.
    const bool materials = draws_obj_materials(s);
    std::vector<const Material*> mats;
    std::vector<int> group_mat;
    for (const MeshGroup& g : m.groups) {
        int id = -1;
        if (materials && g.material) {
            for (size_t k = 0; k < mats.size(); ++k)
                if (*mats[k] == *g.material) id = static_cast<int>(k);
            if (id < 0) {
                id = static_cast<int>(mats.size());
                mats.push_back(&*g.material);
            }
        }
        group_mat.push_back(id);
    }
    const bool simple = d.simple = m.groups.size() == 1 && mats.empty();
    if (!empty && !simple) {
        if (!mats.empty()) {
            out += "\n/* The materials of the model's groups (its MTL file). */\n"
                   "struct model_material {\n"
                   "    GLfloat ambient[4], diffuse[4], specular[4], emission[4];\n"
                   "    GLfloat shininess;\n"
                   "};\n\n"
                   "static const struct model_material model_materials[" +
                   std::to_string(mats.size()) + "] = {\n";
            for (const Material* mt : mats) put_material_values(out, *mt);
            out += "};\n";
        }
        out += "\n/* The groups: first index, index count, material (-1: the lighting code's). */\n"
               "struct model_group {\n"
               "    GLuint first, count;\n"
               "    int material;\n"
               "};\n\n"
               "static const struct model_group model_groups[" +
               std::to_string(m.groups.size()) + "] = {\n";
        for (size_t g = 0; g < m.groups.size(); ++g) {
            out += "    { " + std::to_string(m.groups[g].first_index) + ", " +
                   std::to_string(m.groups[g].index_count) + ", " + std::to_string(group_mat[g]) + " },";
            if (!m.groups[g].material_name.empty()) out += "  /* " + comment_safe(m.groups[g].material_name) + " */";
            out += "\n";
        }
        out += "};\n";
    }

    d.materials = !mats.empty();
    return d;
}

// The shader sources as C string literals, one line each.
std::string shader_literal(const char* name, const std::string& src) {
    std::string out = "static const char *" + std::string(name) + " =\n";
    size_t pos = 0;
    while (pos < src.size()) {
        size_t end = src.find('\n', pos);
        const bool nl = end != std::string::npos;
        if (!nl) end = src.size();
        out += "    " + c_string(src.substr(pos, end - pos) + (nl ? "\n" : "")) + "\n";
        pos = end + (nl ? 1 : 0);
    }
    if (src.empty()) out += "    \"\"\n";
    out.back() = ';';
    return out + "\n";
}

// ---- a student's shader ------------------------------------------------------------------

ExportedShader exported_shader(const StudentShader& s) {
    ExportedShader out;
    for (const ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment}) {
        const std::string& src = stage == ShaderStage::Vertex ? s.vertex : s.fragment;
        // The very checks the renderer makes: text that fails them reaches no compiler, here
        // no more than there.
        if (auto d = check_glsl(src, stage)) {
            std::string what = d->message;
            for (char& ch : what)
                if (ch == '\n' || ch == '\r') ch = ' ';
            throw std::runtime_error(std::string("field shader.") + stage_name(stage) + ": " +
                                     (d->line > 0 ? "line " + std::to_string(d->line) + ": " : std::string()) + what);
        }
        if (glsl_dialect(src) == GlslDialect::Core330) out.dialect = GlslDialect::Core330;
        (stage == ShaderStage::Vertex ? out.vertex : out.fragment) = bound_loops(src, stage).text;
    }
    return out;
}

std::string student_program_code(const ExportedShader& sh) {
    std::string out =
        "\n/* ---- Your shader: the state's shader.vertex and shader.fragment ----\n"
        " * As gltutor compiles them: your text, with the loops bounded so that a loop which never\n"
        " * ends cannot hang your machine. Each loop's condition C reads (C) && gltutor_loop(), a\n"
        " * counter (defined on the line of your first declaration) that stops every loop of one\n"
        " * vertex or pixel after " + std::to_string(kGlslLoopBudget) +
        " iterations in all; in the fragment stage of the lecture's dialect\n"
        " * your main is renamed gltutor_student_main and called from a main at the end, which paints\n"
        " * a pixel whose loops were cut magenta. Nothing else changes, and no line moves: the\n"
        " * compiler's line numbers are those of your source. */\n";
    out += shader_literal("student_vertex_source", sh.vertex);
    out += shader_literal("student_fragment_source", sh.fragment);
    out += "/* One stage of your shader, compiled; if it does not compile, the compiler's log and exit. */\n"
           "static GLuint compile_student_stage(GLenum stage, const char *source, const char *name)\n"
           "{\n"
           "    GLuint shader = glCreateShader(stage);\n"
           "    GLint ok = 0;\n"
           "    static char log[16384];\n\n"
           "    glShaderSource(shader, 1, &source, NULL);\n"
           "    glCompileShader(shader);\n"
           "    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);\n"
           "    if (!ok) {\n"
           "        glGetShaderInfoLog(shader, sizeof log, NULL, log);\n"
           "        fprintf(stderr, \"your %s does not compile:\\n%s\\n\", name, log);\n"
           "        exit(1);\n"
           "    }\n"
           "    return shader;\n"
           "}\n\n"
           "/* Your program: both stages compiled and linked; if it does not link, the log and exit. */\n"
           "static GLuint make_student_program(void)\n"
           "{\n"
           "    GLuint vs = compile_student_stage(GL_VERTEX_SHADER, student_vertex_source, \"vertex shader\");\n"
           "    GLuint fs = compile_student_stage(GL_FRAGMENT_SHADER, student_fragment_source, \"fragment shader\");\n"
           "    GLuint program = glCreateProgram();\n"
           "    GLint ok = 0;\n"
           "    static char log[16384];\n\n"
           "    glAttachShader(program, vs);\n"
           "    glAttachShader(program, fs);\n"
           "    glLinkProgram(program);\n"
           "    glDeleteShader(vs);\n"
           "    glDeleteShader(fs);\n"
           "    glGetProgramiv(program, GL_LINK_STATUS, &ok);\n"
           "    if (!ok) {\n"
           "        glGetProgramInfoLog(program, sizeof log, NULL, log);\n"
           "        fprintf(stderr, \"your shader does not link:\\n%s\\n\", log);\n"
           "        exit(1);\n"
           "    }\n"
           "    return program;\n"
           "}\n";
    return out;
}

std::string shader_as_comment(const std::string& src, const std::string& indent) {
    std::string out;
    size_t pos = 0;
    while (pos < src.size()) {
        size_t end = src.find('\n', pos);
        if (end == std::string::npos) end = src.size();
        std::string line;
        for (size_t i = pos; i < end; ++i) {
            const unsigned char ch = static_cast<unsigned char>(src[i]);
            if (ch == '\r') continue;
            // Tabs as blanks; other control characters and non-ASCII bytes as '?'.
            line += ch == '\t' ? ' ' : (ch < 0x20 || ch >= 0x7f) ? '?' : static_cast<char>(ch);
            // "*/" would end the comment, "/*" inside one is a -Wcomment warning, and a trigraph
            // ("??/" at a line's end) a -Wtrigraphs one: each pair is split by a blank.
            const size_t n = line.size();
            if (n >= 2 && ((line[n - 2] == '*' && line[n - 1] == '/') || (line[n - 2] == '/' && line[n - 1] == '*') ||
                           (line[n - 2] == '?' && line[n - 1] == '?')))
                line.insert(n - 1, " ");
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line.empty() ? " *\n" : " * " + indent + line + "\n";
        pos = end + 1;
    }
    return out;
}

}  // namespace gt::export_parts
