// export.cpp: the snippet and the GLUT program, both printed from the screen view's command
// list by the same printer the command window uses, with round-trip floats.
//
// The GLUT program's display() runs the list's sections in the order the tutor executes them
// (setup, projection, lighting, viewing, model), each section printed as one function, so a
// student reads the lighting code first and the program still makes the very same GL calls.
// The model goes into a display list of vertex arrays exactly as the render core builds it.
#include "core/code/export.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "core/image/image.h"
#include "core/render/gl33.h"
#include "core/render/phong.h"
#include "core/code/printer.h"
#include "core/render/render.h"

#ifndef GLTUTOR_VERSION
#define GLTUTOR_VERSION "dev"
#endif

namespace gt {

bool parse_export_format(const std::string& s, ExportFormat& out) {
    if (s == "snippet") {
        out = ExportFormat::Snippet;
        return true;
    }
    if (s == "glut") {
        out = ExportFormat::Glut;
        return true;
    }
    if (s == "gl33") {
        out = ExportFormat::Gl33;
        return true;
    }
    return false;
}

const char* export_format_name(ExportFormat f) {
    switch (f) {
    case ExportFormat::Glut: return "glut";
    case ExportFormat::Gl33: return "gl33";
    case ExportFormat::Snippet: break;
    }
    return "snippet";
}

bool draws_obj_materials(const Scene& s) { return s.tutor == Tutor::LightPosition; }

std::vector<GlCall> export_calls(const Scene& s, int width, int height) {
    return screen_calls(s, Viewport{0, 0, width, height});
}

namespace {

void check_size(const ExportOptions& opt) {
    if (opt.width < 1 || opt.height < 1)
        throw std::invalid_argument("export: the view size must be at least 1x1");
}

std::string size_text(const ExportOptions& opt) {
    return std::to_string(opt.width) + "x" + std::to_string(opt.height);
}

bool uses_phong(const std::vector<GlCall>& calls) {
    for (const GlCall& c : calls)
        if (c.fn == GlFn::UseProgram && c.v[0] != 0) return true;
    return false;
}

bool draws_model(const std::vector<GlCall>& calls) {
    for (const GlCall& c : calls)
        if (c.fn == GlFn::DrawModel) return true;
    return false;
}

bool has_perspective(const std::vector<GlCall>& calls) {
    for (const GlCall& c : calls)
        if (c.fn == GlFn::Perspective) return true;
    return false;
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

// One function per section of the command list, in the order the list runs them.
struct SectionInfo {
    const char* function;
    const char* comment;
};

SectionInfo section_info(GlSection s) {
    switch (s) {
    case GlSection::Setup:
        return {"setup", "Clear the window and hide hidden surfaces with the depth buffer."};
    case GlSection::Projection:
        return {"projection", "The projection: gluPerspective with the window's aspect ratio."};
    case GlSection::Lighting:
        return {"lighting",
                "The lighting: lights, material and light model, as gltutor's command window\n"
                " * shows them (every float exact)."};
    case GlSection::View:
        return {"viewing",
                "The viewing transformation. GL_POSITION and GL_SPOT_DIRECTION are transformed by\n"
                " * the modelview matrix in effect when they are given, so where they come relative\n"
                " * to gluLookAt decides whether a light stays put in the world or moves with the eye."};
    case GlSection::Model:
        return {"draw_object", "The model's own transformation, then the model itself."};
    }
    return {"section", ""};
}

struct Section {
    GlSection section;
    std::string function;
    std::vector<GlCall> calls;
};

std::vector<Section> split_sections(const std::vector<GlCall>& calls) {
    std::vector<Section> out;
    for (const GlCall& c : calls) {
        if (out.empty() || out.back().section != c.section) {
            Section s;
            s.section = c.section;
            s.function = section_info(c.section).function;
            int same = 0;
            for (const Section& o : out) same += o.section == c.section;
            if (same) s.function += "_" + std::to_string(same + 1);  // a section met again
            out.push_back(std::move(s));
        }
        out.back().calls.push_back(c);
    }
    return out;
}

// ---- the model's data -------------------------------------------------------------------

template <typename T, typename F>
void put_array(std::string& out, const std::vector<T>& v, size_t per_line, F&& format) {
    for (size_t i = 0; i < v.size(); ++i) {
        out += i % per_line == 0 ? "    " : " ";
        out += format(v[i]);
        out += ",";
        if (i % per_line == per_line - 1 || i + 1 == v.size()) out += "\n";
    }
}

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

// gltutor's torus is freeglut's glutSolidTorus(0.25, 0.75, n, n) vertex for vertex, and drawn
// as GLUT draws it the pixels are the same too (the export tests hold it to that), so the
// program can say so in one readable line instead of a page of numbers.
std::optional<int> glut_torus(const Scene& s, const Mesh& m) {
    if (s.model.name != "torus" || m.groups.size() != 1 || m.groups[0].material) return std::nullopt;
    const int n = std::clamp(s.model.tessellation, 3, 64);
    const Mesh t = make_builtin_model("torus", n);
    if (t.positions != m.positions || t.normals != m.normals || t.indices != m.indices) return std::nullopt;
    return n;
}

std::string draw_model_code() {
    return "\nstatic void draw_model(void)\n"
           "{\n"
           "    glCallList(model_list);\n"
           "}\n";
}

// The model's arrays (vertices, normals, indices) and, when it needs them, its groups and their
// materials, as C data. `simple`: one group in the lighting code's material.
struct ModelData {
    std::string text;
    bool empty = false, simple = true, materials = false;
};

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

// The arrays, make_model() (the display list, built as the render core builds its own) and
// draw_model(). Goes at the bottom of the file.
std::string model_code(const Scene& s, const Mesh& m, bool need_draw_model) {
    std::string out;
    if (const auto n = glut_torus(s, m)) {
        const std::string tn = std::to_string(*n);
        out += "\n/* ---- The model: GLUT's torus, which is gltutor's " + tn + "x" + tn +
               " torus vertex for vertex ---- */\n"
               "static GLuint model_list;\n\n"
               "static void make_model(void)\n"
               "{\n"
               "    model_list = glGenLists(1);\n"
               "    glNewList(model_list, GL_COMPILE);\n"
               "    glutSolidTorus(0.25, 0.75, " + tn + ", " + tn + ");  /* inner and outer radius, sides, rings */\n"
               "    glEndList();\n"
               "}\n";
        if (need_draw_model) out += draw_model_code();
        return out;
    }
    const ModelData d = model_data(s, m);
    out += d.text;
    const bool empty = d.empty, simple = d.simple;
    const bool has_materials = d.materials;
    out += "\nstatic GLuint model_list;\n\n"
           "/* Compiles the model into a display list: vertex arrays, one glDrawElements per group. */\n"
           "static void make_model(void)\n"
           "{\n";
    if (!simple && !empty) out += "    size_t i;\n\n";
    out += "    model_list = glGenLists(1);\n"
           "    glNewList(model_list, GL_COMPILE);\n";
    if (!empty) {
        out += "    glEnableClientState(GL_VERTEX_ARRAY);\n"
               "    glEnableClientState(GL_NORMAL_ARRAY);\n"
               "    glVertexPointer(3, GL_FLOAT, 0, model_vertices);\n"
               "    glNormalPointer(GL_FLOAT, 0, model_normals);\n";
        if (simple) {
            out += "    glDrawElements(GL_TRIANGLES, " + std::to_string(m.groups[0].index_count) +
                   ", GL_UNSIGNED_INT, model_indices + " + std::to_string(m.groups[0].first_index) + ");\n";
        } else {
            out += "    for (i = 0; i < sizeof model_groups / sizeof model_groups[0]; ++i) {\n";
            if (has_materials)
                out += "        if (model_groups[i].material >= 0) {\n"
                       "            const struct model_material *m = &model_materials[model_groups[i].material];\n"
                       "            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m->ambient);\n"
                       "            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m->diffuse);\n"
                       "            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m->specular);\n"
                       "            glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m->emission);\n"
                       "            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m->shininess);\n"
                       "        }\n";
            out += "        glDrawElements(GL_TRIANGLES, (GLsizei) model_groups[i].count, GL_UNSIGNED_INT,\n"
                   "                       model_indices + model_groups[i].first);\n"
                   "    }\n";
        }
        out += "    glDisableClientState(GL_NORMAL_ARRAY);\n"
               "    glDisableClientState(GL_VERTEX_ARRAY);\n";
    }
    out += "    glEndList();\n"
           "}\n";
    if (need_draw_model) out += draw_model_code();
    return out;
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

std::string phong_code() {
    std::string out;
    out += "\n/* The per-pixel Phong program gltutor uses (GLSL 1.20, reading the same gl_LightSource[]\n"
           " * state as the fixed-function pipeline). 0 if it does not build: then the picture is\n"
           " * fixed function. */\n";
    out += shader_literal("phong_vertex_source", phong_vertex_source());
    out += shader_literal("phong_fragment_source", phong_fragment_source());
    out += "static GLuint make_phong_program(void)\n"
           "{\n"
           "    GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);\n"
           "    GLuint program = glCreateProgram();\n"
           "    GLint ok = 0;\n\n"
           "    glShaderSource(vs, 1, &phong_vertex_source, NULL);\n"
           "    glCompileShader(vs);\n"
           "    glShaderSource(fs, 1, &phong_fragment_source, NULL);\n"
           "    glCompileShader(fs);\n"
           "    glAttachShader(program, vs);\n"
           "    glAttachShader(program, fs);\n"
           "    glLinkProgram(program);\n"
           "    glDeleteShader(vs);\n"
           "    glDeleteShader(fs);\n"
           "    glGetProgramiv(program, GL_LINK_STATUS, &ok);\n"
           "    if (!ok) {\n"
           "        glDeleteProgram(program);\n"
           "        return 0;\n"
           "    }\n"
           "    return program;\n"
           "}\n";
    return out;
}

// The body of a function: the printer's text, indented, with every float exact.
std::string print_body(const std::vector<GlCall>& calls, const std::string& aspect_expression) {
    PrintOptions po;
    po.round_trip = true;
    po.indent = "    ";
    po.perspective_aspect = aspect_expression;
    std::string text = print_code(calls, po).text;
    // The printer indents blank lines too; a clean file has none of that trailing space.
    for (size_t p; (p = text.find("    \n")) != std::string::npos;) text.erase(p, 4);
    return text;
}


// ---- the OpenGL 3.3 core program (format gl33) ------------------------------------------

bool calls_have(const std::vector<GlCall>& calls, GlFn fn, uint32_t pname = 0) {
    for (const GlCall& c : calls)
        if (c.fn == fn && (pname == 0 || c.pname == pname)) return true;
    return false;
}

// The matrix functions the display code calls, each as fixed function computes it, so the
// uniforms are the very numbers GL would have used. Only those the program calls are written.
std::string gl33_matrix_code(const std::vector<GlCall>& calls) {
    const bool look_at = calls_have(calls, GlFn::LookAt);
    std::string out =
        "\n/* ---- Matrices: what fixed-function OpenGL kept for you ----\n"
        " * 4x4 float matrices in column-major order, as glLoadMatrixf takes them. Each function\n"
        " * multiplies its matrix on the right, as glRotatef and the others multiply the current\n"
        " * matrix, and computes what they compute, in the same order. */\n"
        "#define PI 3.14159265358979323846\n\n"
        "static void mat4_identity(GLfloat m[16])\n"
        "{\n"
        "    int i;\n"
        "    for (i = 0; i < 16; ++i)\n"
        "        m[i] = i % 5 == 0 ? 1.0f : 0.0f;\n"
        "}\n\n"
        "static void mat4_copy(GLfloat dst[16], const GLfloat src[16])\n"
        "{\n"
        "    memcpy(dst, src, 16 * sizeof(GLfloat));\n"
        "}\n\n"
        "/* m = m * b, as glMultMatrixf */\n"
        "static void mat4_multiply(GLfloat m[16], const GLfloat b[16])\n"
        "{\n"
        "    GLfloat p[16];\n"
        "    int row, col;\n"
        "    for (col = 0; col < 4; ++col)\n"
        "        for (row = 0; row < 4; ++row)\n"
        "            p[col * 4 + row] = m[row] * b[col * 4] + m[4 + row] * b[col * 4 + 1] +\n"
        "                               m[8 + row] * b[col * 4 + 2] + m[12 + row] * b[col * 4 + 3];\n"
        "    mat4_copy(m, p);\n"
        "}\n";
    if (calls_have(calls, GlFn::Perspective))
        out += "\n/* gluPerspective: libGLU's matrix, computed in double and loaded as float */\n"
               "static void mat4_perspective(GLfloat m[16], double fovy, double aspect, double znear, double zfar)\n"
               "{\n"
               "    double radians = fovy / 2 * PI / 180, delta_z = zfar - znear, sine = sin(radians), cotangent;\n"
               "    GLfloat p[16];\n\n"
               "    if (delta_z == 0 || sine == 0 || aspect == 0)\n"
               "        return;\n"
               "    cotangent = cos(radians) / sine;\n"
               "    mat4_identity(p);\n"
               "    p[0] = (GLfloat) (cotangent / aspect);\n"
               "    p[5] = (GLfloat) cotangent;\n"
               "    p[10] = (GLfloat) (-(zfar + znear) / delta_z);\n"
               "    p[11] = -1.0f;\n"
               "    p[14] = (GLfloat) (-2 * znear * zfar / delta_z);\n"
               "    p[15] = 0.0f;\n"
               "    mat4_multiply(m, p);\n"
               "}\n";
    if (look_at || calls_have(calls, GlFn::Translatef))
        out += "\n/* glTranslatef */\n"
               "static void mat4_translate(GLfloat m[16], GLfloat x, GLfloat y, GLfloat z)\n"
               "{\n"
               "    int row;\n"
               "    for (row = 0; row < 4; ++row)\n"
               "        m[12 + row] = m[row] * x + m[4 + row] * y + m[8 + row] * z + m[12 + row];\n"
               "}\n";
    if (calls_have(calls, GlFn::Scalef))
        out += "\n/* glScalef */\n"
               "static void mat4_scale(GLfloat m[16], GLfloat x, GLfloat y, GLfloat z)\n"
               "{\n"
               "    int row;\n"
               "    for (row = 0; row < 4; ++row) {\n"
               "        m[row] *= x;\n"
               "        m[4 + row] *= y;\n"
               "        m[8 + row] *= z;\n"
               "    }\n"
               "}\n";
    if (calls_have(calls, GlFn::Rotatef))
        out += "\n/* glRotatef: R = u u^T + cos(a) (I - u u^T) + sin(a) S, u the unit axis, S its cross-product matrix */\n"
               "static void mat4_rotate(GLfloat m[16], GLfloat angle, GLfloat x, GLfloat y, GLfloat z)\n"
               "{\n"
               "    GLfloat len = sqrtf(x * x + y * y + z * z), u[3], r[16], s, c;\n"
               "    GLfloat skew[3][3];\n"
               "    int row, col;\n\n"
               "    if (len == 0.0f)\n"
               "        return;\n"
               "    if (len != 1.0f) {\n"
               "        x /= len;\n"
               "        y /= len;\n"
               "        z /= len;\n"
               "    }\n"
               "    u[0] = x;\n"
               "    u[1] = y;\n"
               "    u[2] = z;\n"
               "    skew[0][0] = 0.0f; skew[0][1] = -z;   skew[0][2] = y;\n"
               "    skew[1][0] = z;    skew[1][1] = 0.0f; skew[1][2] = -x;\n"
               "    skew[2][0] = -y;   skew[2][1] = x;    skew[2][2] = 0.0f;\n"
               "    s = sinf((GLfloat) (angle * PI / 180.0));\n"
               "    c = cosf((GLfloat) (angle * PI / 180.0));\n"
               "    mat4_identity(r);\n"
               "    for (row = 0; row < 3; ++row)\n"
               "        for (col = 0; col < 3; ++col) {\n"
               "            GLfloat uu = u[row] * u[col];\n"
               "            r[col * 4 + row] = uu + c * ((row == col ? 1.0f : 0.0f) - uu) + s * skew[row][col];\n"
               "        }\n"
               "    mat4_multiply(m, r);\n"
               "}\n";
    if (look_at)
        out += "\n/* gluLookAt, as libGLU computes it: in float, then glTranslated(-eye) */\n"
               "static void glu_normalize(GLfloat v[3])\n"
               "{\n"
               "    GLfloat r = (GLfloat) sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);\n"
               "    if (r == 0.0f)\n"
               "        return;\n"
               "    v[0] /= r;\n"
               "    v[1] /= r;\n"
               "    v[2] /= r;\n"
               "}\n\n"
               "static void glu_cross(const GLfloat a[3], const GLfloat b[3], GLfloat out[3])\n"
               "{\n"
               "    out[0] = a[1] * b[2] - a[2] * b[1];\n"
               "    out[1] = a[2] * b[0] - a[0] * b[2];\n"
               "    out[2] = a[0] * b[1] - a[1] * b[0];\n"
               "}\n\n"
               "static void mat4_look_at(GLfloat m[16], double ex, double ey, double ez, double cx, double cy,\n"
               "                         double cz, double ux, double uy, double uz)\n"
               "{\n"
               "    GLfloat forward[3], up[3], side[3], r[16];\n"
               "    int i;\n\n"
               "    forward[0] = (GLfloat) (cx - ex);\n"
               "    forward[1] = (GLfloat) (cy - ey);\n"
               "    forward[2] = (GLfloat) (cz - ez);\n"
               "    up[0] = (GLfloat) ux;\n"
               "    up[1] = (GLfloat) uy;\n"
               "    up[2] = (GLfloat) uz;\n"
               "    glu_normalize(forward);\n"
               "    glu_cross(forward, up, side);\n"
               "    glu_normalize(side);\n"
               "    glu_cross(side, forward, up);\n"
               "    mat4_identity(r);\n"
               "    for (i = 0; i < 3; ++i) {\n"
               "        r[i * 4] = side[i];\n"
               "        r[i * 4 + 1] = up[i];\n"
               "        r[i * 4 + 2] = -forward[i];\n"
               "    }\n"
               "    mat4_multiply(m, r);\n"
               "    mat4_translate(m, (GLfloat) -ex, (GLfloat) -ey, (GLfloat) -ez);\n"
               "}\n";
    if (calls_have(calls, GlFn::Lightfv, GL_POSITION))
        out += "\n/* What glLightfv(GL_POSITION) keeps: the point times the modelview matrix (eye space). */\n"
               "static const GLfloat *eye_point(const GLfloat m[16], const GLfloat p[4])\n"
               "{\n"
               "    static GLfloat out[4];\n"
               "    int row;\n"
               "    for (row = 0; row < 4; ++row)\n"
               "        out[row] = m[row] * p[0] + m[4 + row] * p[1] + m[8 + row] * p[2] + m[12 + row] * p[3];\n"
               "    return out;\n"
               "}\n";
    if (calls_have(calls, GlFn::Lightfv, GL_SPOT_DIRECTION))
        out += "\n/* What glLightfv(GL_SPOT_DIRECTION) keeps: the direction times the modelview's upper 3x3. */\n"
               "static const GLfloat *eye_direction(const GLfloat m[16], const GLfloat d[3])\n"
               "{\n"
               "    static GLfloat out[3];\n"
               "    int row;\n"
               "    for (row = 0; row < 3; ++row)\n"
               "        out[row] = m[row] * d[0] + m[4 + row] * d[1] + m[8 + row] * d[2];\n"
               "    return out;\n"
               "}\n";
    out += "\n/* The normal matrix: the inverse transpose of the modelview's upper 3x3 (cofactors / det). */\n"
           "static void normal_matrix(GLfloat n[9], const GLfloat m[16])\n"
           "{\n"
           "    GLfloat cof[3][3], det;\n"
           "    int r, c;\n"
           "#define A(r, c) m[((c) % 3) * 4 + (r) % 3]\n"
           "    for (r = 0; r < 3; ++r)\n"
           "        for (c = 0; c < 3; ++c)\n"
           "            cof[r][c] = A(r + 1, c + 1) * A(r + 2, c + 2) - A(r + 1, c + 2) * A(r + 2, c + 1);\n"
           "    det = A(0, 0) * cof[0][0] + A(0, 1) * cof[0][1] + A(0, 2) * cof[0][2];\n"
           "#undef A\n"
           "    for (r = 0; r < 3; ++r)\n"
           "        for (c = 0; c < 3; ++c)\n"
           "            n[c * 3 + r] = det != 0.0f ? cof[r][c] / det : (r == c ? 1.0f : 0.0f);\n"
           "}\n";
    return out;
}

std::string gl33_uniform_code() {
    return "\n/* ---- The uniforms' locations, named after the arrays that set them (see the shaders) ---- */\n"
           "static GLint u_lighting, u_color, u_normalize_normals, u_per_pixel, u_flat_shading;\n"
           "static GLint u_local_viewer, u_two_side, u_lmodel_Ka;\n"
           "static GLint u_modelview, u_modelview_projection, u_normal_matrix;\n"
           "static GLint u_light_enabled[8], u_light_pos[8], u_light_Ka[8], u_light_Kd[8], u_light_Ks[8];\n"
           "static GLint u_light_spot_direction[8], u_light_spot_exponent[8], u_light_spot_cutoff[8];\n"
           "static GLint u_light_Kc[8], u_light_Kl[8], u_light_Kq[8];\n"
           "static GLint u_material_Ka[2], u_material_Kd[2], u_material_Ks[2], u_material_Ke[2], u_material_Se[2];\n\n"
           "/* The location of name[index]; -1 (ignored by glUniform) for one the compiler left out. */\n"
           "static GLint element(GLuint program, const char *name, int index)\n"
           "{\n"
           "    char buf[64];\n"
           "    snprintf(buf, sizeof buf, \"%s[%d]\", name, index);\n"
           "    return glGetUniformLocation(program, buf);\n"
           "}\n\n"
           "static void find_uniforms(GLuint program)\n"
           "{\n"
           "    int i;\n\n"
           "    u_lighting = glGetUniformLocation(program, \"lighting\");\n"
           "    u_color = glGetUniformLocation(program, \"color\");\n"
           "    u_normalize_normals = glGetUniformLocation(program, \"normalize_normals\");\n"
           "    u_per_pixel = glGetUniformLocation(program, \"per_pixel\");\n"
           "    u_flat_shading = glGetUniformLocation(program, \"flat_shading\");\n"
           "    u_local_viewer = glGetUniformLocation(program, \"local_viewer\");\n"
           "    u_two_side = glGetUniformLocation(program, \"two_side\");\n"
           "    u_lmodel_Ka = glGetUniformLocation(program, \"lmodel_Ka\");\n"
           "    u_modelview = glGetUniformLocation(program, \"modelview\");\n"
           "    u_modelview_projection = glGetUniformLocation(program, \"modelview_projection\");\n"
           "    u_normal_matrix = glGetUniformLocation(program, \"normal_matrix\");\n"
           "    for (i = 0; i < 8; ++i) {\n"
           "        u_light_enabled[i] = element(program, \"light_enabled\", i);\n"
           "        u_light_pos[i] = element(program, \"light_pos\", i);\n"
           "        u_light_Ka[i] = element(program, \"light_Ka\", i);\n"
           "        u_light_Kd[i] = element(program, \"light_Kd\", i);\n"
           "        u_light_Ks[i] = element(program, \"light_Ks\", i);\n"
           "        u_light_spot_direction[i] = element(program, \"light_spot_direction\", i);\n"
           "        u_light_spot_exponent[i] = element(program, \"light_spot_exponent\", i);\n"
           "        u_light_spot_cutoff[i] = element(program, \"light_spot_cutoff\", i);\n"
           "        u_light_Kc[i] = element(program, \"light_Kc\", i);\n"
           "        u_light_Kl[i] = element(program, \"light_Kl\", i);\n"
           "        u_light_Kq[i] = element(program, \"light_Kq\", i);\n"
           "    }\n"
           "    for (i = 0; i < 2; ++i) {\n"
           "        u_material_Ka[i] = element(program, \"material_Ka\", i);\n"
           "        u_material_Kd[i] = element(program, \"material_Kd\", i);\n"
           "        u_material_Ks[i] = element(program, \"material_Ks\", i);\n"
           "        u_material_Ke[i] = element(program, \"material_Ke\", i);\n"
           "        u_material_Se[i] = element(program, \"material_Se\", i);\n"
           "    }\n"
           "}\n";
}

std::string gl33_program_code() {
    std::string out = "\n/* ---- The shaders: fixed function's lighting equation in GLSL 3.30 (gltutor's emulator) ---- */\n";
    out += shader_literal("vertex_shader", gl33_vertex_source());
    out += shader_literal("fragment_shader", gl33_fragment_source());
    out += "static GLuint compile(GLenum stage, const char *source, const char *name)\n"
           "{\n"
           "    GLuint shader = glCreateShader(stage);\n"
           "    GLint ok = 0;\n"
           "    char log[4096];\n\n"
           "    glShaderSource(shader, 1, &source, NULL);\n"
           "    glCompileShader(shader);\n"
           "    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);\n"
           "    if (!ok) {\n"
           "        glGetShaderInfoLog(shader, sizeof log, NULL, log);\n"
           "        fprintf(stderr, \"the %s does not compile:\\n%s\\n\", name, log);\n"
           "    }\n"
           "    return shader;\n"
           "}\n\n"
           "/* The program, or 0 (with the compiler's messages on stderr). */\n"
           "static GLuint make_program(void)\n"
           "{\n"
           "    GLuint vs = compile(GL_VERTEX_SHADER, vertex_shader, \"vertex shader\");\n"
           "    GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_shader, \"fragment shader\");\n"
           "    GLuint program = glCreateProgram();\n"
           "    GLint ok = 0;\n"
           "    char log[4096];\n\n"
           "    glAttachShader(program, vs);\n"
           "    glAttachShader(program, fs);\n"
           "    glLinkProgram(program);\n"
           "    glDeleteShader(vs);\n"
           "    glDeleteShader(fs);\n"
           "    glGetProgramiv(program, GL_LINK_STATUS, &ok);\n"
           "    if (!ok) {\n"
           "        glGetProgramInfoLog(program, sizeof log, NULL, log);\n"
           "        fprintf(stderr, \"the program does not link:\\n%s\\n\", log);\n"
           "        glDeleteProgram(program);\n"
           "        return 0;\n"
           "    }\n"
           "    return program;\n"
           "}\n";
    return out;
}

// The model in buffers of a vertex array, and draw_model(), which sends the matrices.
std::string gl33_model_code(const Scene& s, const Mesh& m) {
    const ModelData d = model_data(s, m);
    std::string out = d.text;
    out += "\nstatic GLuint model_vao;\n\n"
           "/* The model's vertex array: positions at attribute 0, normals at 1, and the indices. */\n"
           "static void make_model(void)\n"
           "{\n"
           "    GLuint buffers[3];\n\n"
           "    glGenVertexArrays(1, &model_vao);\n"
           "    glBindVertexArray(model_vao);\n";
    if (!d.empty)
        out += "    glGenBuffers(3, buffers);\n"
               "    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);\n"
               "    glBufferData(GL_ARRAY_BUFFER, sizeof model_vertices, model_vertices, GL_STATIC_DRAW);\n"
               "    glEnableVertexAttribArray(0);\n"
               "    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, NULL);\n"
               "    glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);\n"
               "    glBufferData(GL_ARRAY_BUFFER, sizeof model_normals, model_normals, GL_STATIC_DRAW);\n"
               "    glEnableVertexAttribArray(1);\n"
               "    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, NULL);\n"
               "    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);\n"
               "    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof model_indices, model_indices, GL_STATIC_DRAW);\n";
    else
        out += "    (void) buffers;\n";
    out += "}\n\n"
           "/* draw_model(): fixed function read its matrices itself; here they go up as uniforms. */\n"
           "static void draw_model(const GLfloat projection[16], const GLfloat modelview[16])\n"
           "{\n"
           "    GLfloat mvp[16], normals[9];\n";
    if (!d.simple && !d.empty) out += "    size_t i;\n";
    out += "\n"
           "    mat4_copy(mvp, projection);\n"
           "    mat4_multiply(mvp, modelview);\n"
           "    normal_matrix(normals, modelview);\n"
           "    glUniformMatrix4fv(u_modelview, 1, GL_FALSE, modelview);\n"
           "    glUniformMatrix4fv(u_modelview_projection, 1, GL_FALSE, mvp);\n"
           "    glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, normals);\n"
           "    glBindVertexArray(model_vao);\n";
    if (d.empty) {
    } else if (d.simple) {
        out += "    glDrawElements(GL_TRIANGLES, " + std::to_string(m.groups[0].index_count) +
               ", GL_UNSIGNED_INT, (const void *) (" + std::to_string(m.groups[0].first_index) +
               " * sizeof(GLuint)));\n";
    } else {
        out += "    for (i = 0; i < sizeof model_groups / sizeof model_groups[0]; ++i) {\n";
        if (d.materials)
            out += "        if (model_groups[i].material >= 0) {\n"
                   "            /* glMaterialfv(GL_FRONT_AND_BACK, ...): both sides' uniforms */\n"
                   "            const struct model_material *m = &model_materials[model_groups[i].material];\n"
                   "            int side;\n"
                   "            for (side = 0; side < 2; ++side) {\n"
                   "                glUniform4fv(u_material_Ka[side], 1, m->ambient);\n"
                   "                glUniform4fv(u_material_Kd[side], 1, m->diffuse);\n"
                   "                glUniform4fv(u_material_Ks[side], 1, m->specular);\n"
                   "                glUniform4fv(u_material_Ke[side], 1, m->emission);\n"
                   "                glUniform1f(u_material_Se[side], m->shininess);\n"
                   "            }\n"
                   "        }\n";
        out += "        glDrawElements(GL_TRIANGLES, (GLsizei) model_groups[i].count, GL_UNSIGNED_INT,\n"
               "                       (const void *) (model_groups[i].first * sizeof(GLuint)));\n"
               "    }\n";
    }
    out += "}\n";
    return out;
}

}  // namespace

std::string export_gl33_program(const Scene& s, const Mesh& mesh, const ExportOptions& opt) {
    check_size(opt);
    const auto calls = export_calls(s, opt.width, opt.height);
    const std::string title =
        opt.window_title.empty() ? "gltutor: " + std::string(tutor_name(s.tutor)) + " tutor, OpenGL 3.3" : opt.window_title;
    const std::string tutor = tutor_name(s.tutor);
    std::string out;
    out += "/* The " + tutor + " tutor's picture as an OpenGL 3.3 core program, " + size_text(opt) + ".\n"
           " *\n"
           " * Exported by gltutor " GLTUTOR_VERSION " (gltutor export --format gl33). A core profile has no\n"
           " * glLightfv, glMaterialfv or matrix stack: the same numbers go to a GLSL program as uniforms\n"
           " * instead. display() is the tutor's code with each fixed-function call in a comment above\n"
           " * the code that replaces it; the shaders follow it, and the model's triangles are at the\n"
           " * bottom. It draws the picture of `gltutor render` of the same state.\n"
           " *\n"
           " * Build and run (Debian: apt install libglfw3-dev):\n"
           " *     cc -std=c99 -Wall -Wextra -Werror prog.c -lglfw -lGL -lm\n"
           " *     ./a.out             (Esc or q quits)\n"
           " */\n"
           "#define GL_GLEXT_PROTOTYPES 1  /* Mesa's libGL has OpenGL 3.3 itself: no loader library */\n"
           "#define GLFW_INCLUDE_GLEXT\n"
           "#include <math.h>\n"
           "#include <stdio.h>\n"
           "#include <stdlib.h>\n"
           "#include <string.h>\n\n"
           "#include <GLFW/glfw3.h>\n\n"
           "static int window_width = " + std::to_string(opt.width) + ", window_height = " +
           std::to_string(opt.height) + ";  /* the framebuffer's size, kept by reshape() */\n";
    out += gl33_matrix_code(calls);
    out += gl33_uniform_code();
    out += "\n/* The model: make_model(), draw_model() and the data are at the bottom of this file. */\n"
           "static void make_model(void);\n"
           "static void draw_model(const GLfloat projection[16], const GLfloat modelview[16]);\n";

    PrintOptions po;
    po.round_trip = true;
    po.indent = "    ";
    po.gl33 = true;
    po.perspective_aspect = "(GLfloat) window_width / (GLfloat) window_height";
    std::string body = print_code(calls, po).text;
    for (size_t p; (p = body.find("    \n")) != std::string::npos;) body.erase(p, 4);
    out += "\n/* The tutor's code, call by call: the fixed-function call, then what replaces it. */\n"
           "static void display(void)\n"
           "{\n"
           "    GLfloat projection[16], modelview[16];\n";
    if (calls_have(calls, GlFn::PushMatrix)) out += "    GLfloat saved_modelview[16];\n";
    out += "\n" + body + "}\n";
    out += gl33_program_code();
    out += "\nstatic void reshape(GLFWwindow *window, int width, int height)\n"
           "{\n"
           "    (void) window;\n"
           "    window_width = width;\n"
           "    window_height = height > 0 ? height : 1;\n"
           "    glViewport(0, 0, width, height);\n"
           "}\n\n"
           "static void key(GLFWwindow *window, int k, int scancode, int action, int mods)\n"
           "{\n"
           "    (void) scancode;\n"
           "    (void) mods;\n"
           "    if (action == GLFW_PRESS && (k == GLFW_KEY_ESCAPE || k == GLFW_KEY_Q))\n"
           "        glfwSetWindowShouldClose(window, GLFW_TRUE);\n"
           "}\n\n"
           "int main(void)\n"
           "{\n"
           "    GLFWwindow *window;\n"
           "    GLuint program;\n\n"
           "    if (!glfwInit()) {\n"
           "        fprintf(stderr, \"cannot initialise GLFW (is there a display?)\\n\");\n"
           "        return 1;\n"
           "    }\n"
           "    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);\n"
           "    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);\n"
           "    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);\n"
           "#ifdef __APPLE__\n"
           "    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);\n"
           "#endif\n"
           "    window = glfwCreateWindow(" + std::to_string(opt.width) + ", " + std::to_string(opt.height) + ", " +
           c_string(title) + ", NULL, NULL);\n"
           "    if (!window) {\n"
           "        fprintf(stderr, \"cannot open a window with an OpenGL 3.3 core context\\n\");\n"
           "        glfwTerminate();\n"
           "        return 1;\n"
           "    }\n"
           "    glfwMakeContextCurrent(window);\n"
           "    glfwSwapInterval(1);\n"
           "    glfwSetKeyCallback(window, key);\n"
           "    glfwSetFramebufferSizeCallback(window, reshape);\n"
           "    glfwGetFramebufferSize(window, &window_width, &window_height);\n"
           "    reshape(window, window_width, window_height);\n"
           "    program = make_program();\n"
           "    if (!program) {\n"
           "        glfwTerminate();\n"
           "        return 1;\n"
           "    }\n"
           "    glUseProgram(program);\n"
           "    find_uniforms(program);\n"
           "    make_model();\n"
           "    while (!glfwWindowShouldClose(window)) {\n"
           "        display();\n"
           "        glfwSwapBuffers(window);\n"
           "        glfwWaitEvents();\n"
           "    }\n"
           "    glfwTerminate();\n"
           "    return 0;\n"
           "}\n";
    out += gl33_model_code(s, mesh);
    return out;
}

namespace {
}  // namespace

std::string export_snippet(const Scene& s, const ExportOptions& opt) {
    check_size(opt);
    const auto calls = export_calls(s, opt.width, opt.height);
    PrintOptions po;
    po.round_trip = true;
    std::string out = "/* gltutor " GLTUTOR_VERSION ", " + std::string(tutor_name(s.tutor)) + " tutor, " +
                      size_text(opt) +
                      " view: C99 for inside a function body (e.g. display()); draw_model() draws "
                      "your model. */\n";
    out += print_code(calls, po).text;
    return out;
}

std::string export_glut_program(const Scene& s, const Mesh& mesh, const ExportOptions& opt) {
    check_size(opt);
    const auto calls = export_calls(s, opt.width, opt.height);
    const bool phong = uses_phong(calls);
    const bool need_draw_model = draws_model(calls);
    const bool perspective = has_perspective(calls);
    const std::string title =
        opt.window_title.empty() ? "gltutor: " + std::string(tutor_name(s.tutor)) + " tutor" : opt.window_title;
    const std::string tutor = tutor_name(s.tutor);

    std::string out;
    out += "/* The " + tutor + " tutor's picture as a complete GLUT program, " + size_text(opt) + ".\n"
           " *\n"
           " * Exported by gltutor " GLTUTOR_VERSION " (gltutor export --format glut). display() runs the code\n"
           " * the tutor's command window shows, in the order the tutor runs it, with every float\n"
           " * exact, so this program draws the very picture of the tutor's screen-space view.\n"
           " * The model's triangles are at the bottom of the file.\n"
           " *\n"
           " * Build and run (Debian: apt install freeglut3-dev):\n"
           " *     cc -std=c99 -Wall -Wextra -Werror prog.c -lglut -lGLU -lGL -lm\n"
           " *     ./a.out             (Esc or q quits)\n"
           " */\n";
    if (phong) out += "#define GL_GLEXT_PROTOTYPES 1  /* glCreateShader and friends (OpenGL 2.0) */\n";
    out += "#include <stdlib.h>\n\n"
           "#include <GL/glut.h>\n\n"
           "/* The model: make_model() and its data are at the bottom of this file. */\n"
           "static void make_model(void);\n";
    if (need_draw_model) out += "static void draw_model(void);\n";
    if (phong) out += "static GLuint make_phong_program(void);\nstatic GLuint phong_program;\n";
    if (perspective) out += "\nstatic int window_width = " + std::to_string(opt.width) +
                            ", window_height = " + std::to_string(opt.height) +
                            ";  /* kept up to date by reshape() */\n";

    // The sections, the lighting first for the reader; display() calls them in list order.
    const std::vector<Section> sections = split_sections(calls);
    auto put_section = [&](const Section& sec) {
        out += "\n/* " + std::string(section_info(sec.section).comment) + " */\n"
               "static void " + sec.function + "(void)\n{\n" +
               print_body(sec.calls, "(GLfloat) window_width / (GLfloat) window_height") + "}\n";
    };
    for (const Section& sec : sections)
        if (sec.section == GlSection::Lighting) put_section(sec);
    for (const Section& sec : sections)
        if (sec.section != GlSection::Lighting) put_section(sec);

    out += "\nstatic void display(void)\n{\n";
    for (const Section& sec : sections) out += "    " + sec.function + "();\n";
    out += "    glutSwapBuffers();\n"
           "}\n\n"
           "static void reshape(int width, int height)\n"
           "{\n";
    if (perspective)
        out += "    window_width = width;\n"
               "    window_height = height > 0 ? height : 1;\n";
    out += "    glViewport(0, 0, width, height);\n"
           "}\n\n"
           "static void keyboard(unsigned char key, int x, int y)\n"
           "{\n"
           "    (void) x;\n"
           "    (void) y;\n"
           "    if (key == 27 || key == 'q')  /* Esc or q */\n"
           "        exit(0);\n"
           "}\n\n"
           "int main(int argc, char **argv)\n"
           "{\n"
           "    glutInit(&argc, argv);\n"
           "    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_DOUBLE);\n"
           "    glutInitWindowSize(" + std::to_string(opt.width) + ", " + std::to_string(opt.height) + ");\n"
           "    glutInitWindowPosition(50, 50);\n"
           "    glutCreateWindow(" + c_string(title) + ");\n"
           "    make_model();\n";
    if (phong) out += "    phong_program = make_phong_program();\n";
    out += "    glutDisplayFunc(display);\n"
           "    glutReshapeFunc(reshape);\n"
           "    glutKeyboardFunc(keyboard);\n"
           "    glutMainLoop();\n"
           "    return 0;\n"
           "}\n";
    if (phong) out += phong_code();
    out += model_code(s, mesh, need_draw_model);
    return out;
}

std::string export_glut_program(const Scene& s, const Mesh& mesh, int width, int height) {
    ExportOptions opt;
    opt.format = ExportFormat::Glut;
    opt.width = width;
    opt.height = height;
    return export_glut_program(s, mesh, opt);
}

std::string export_code(const Scene& s, const ExportOptions& opt) {
    if (opt.format == ExportFormat::Snippet) return export_snippet(s, opt);
    if (opt.format == ExportFormat::Gl33) return export_gl33_program(s, load_model(s.model), opt);
    return export_glut_program(s, load_model(s.model), opt);
}

void write_export_file(const std::string& path, const std::string& code) { write_file_atomic(path, code); }

std::string suggested_export_filename(const Scene& s, ExportFormat f) {
    const char* suffix = f == ExportFormat::Snippet ? "-snippet.c" : f == ExportFormat::Gl33 ? "-gl33.c" : ".c";
    return std::string(tutor_name(s.tutor)) + suffix;
}

}  // namespace gt
