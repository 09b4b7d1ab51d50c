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
#include "core/code/export_parts.h"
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


using namespace export_parts;

namespace {

// Whether the list draws with gltutor's per-pixel Phong program (1) or the student's (2): the
// UseProgram calls' v[0], as core/code/gl_calls.cpp emits them.
bool uses_program(const std::vector<GlCall>& calls, float which) {
    for (const GlCall& c : calls)
        if (c.fn == GlFn::UseProgram && c.v[0] == which) return true;
    return false;
}
bool uses_phong(const std::vector<GlCall>& calls) { return uses_program(calls, 1); }
bool uses_student_program(const std::vector<GlCall>& calls) { return uses_program(calls, 2); }

// The student's shader for the GLUT program: checked and bounded, and of the lecture's dialect,
// whose built-ins (gl_LightSource, ...) a compatibility context fills from the lighting code.
ExportedShader glut_student_shader(const Scene& s) {
    ExportedShader sh = exported_shader(s.shader);
    if (sh.dialect == GlslDialect::Core330)
        throw std::runtime_error(
            "field shader: #version 330 needs the Shader version's uniforms, which only an OpenGL 3.3 "
            "program sets: export --format gl33");
    return sh;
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
    if (uses_student_program(calls)) {
        // The code says glUseProgram(student_program): say what that is, and show the sources
        // it is built from (as a comment: a snippet declares nothing its reader must use).
        // Never throws (the window's Ctrl+C copies it whatever the shader's state): the sources
        // are only text in a comment here; what compiles them is the glut export's.
        out += "/* student_program is the GL program built from this state's shader (shader.vertex and\n"
               " * shader.fragment, below), with gltutor's bound on its loops; `gltutor export --format glut`\n"
               " * (or gl33, for #version 330) writes a whole program that builds it (make_student_program)\n"
               " * and prints the compiler's log if it does not compile.\n"
               " *\n"
               " * Vertex shader:\n" +
               shader_as_comment(s.shader.vertex, "    ") +
               " *\n"
               " * Fragment shader:\n" +
               shader_as_comment(s.shader.fragment, "    ") + " */\n";
    }
    out += print_code(calls, po).text;
    return out;
}

std::string export_glut_program(const Scene& s, const Mesh& mesh, const ExportOptions& opt) {
    check_size(opt);
    const auto calls = export_calls(s, opt.width, opt.height);
    const bool phong = uses_phong(calls);
    const bool student = uses_student_program(calls);
    // Checked before anything is written: a shader that fails its checks is an error, no program.
    const std::optional<ExportedShader> student_shader =
        student ? std::optional<ExportedShader>(glut_student_shader(s)) : std::nullopt;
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
    if (phong || student) out += "#define GL_GLEXT_PROTOTYPES 1  /* glCreateShader and friends (OpenGL 2.0) */\n";
    if (student) out += "#include <stdio.h>\n";
    out += "#include <stdlib.h>\n\n"
           "#include <GL/glut.h>\n\n"
           "/* The model: make_model() and its data are at the bottom of this file. */\n"
           "static void make_model(void);\n";
    if (need_draw_model) out += "static void draw_model(void);\n";
    if (phong) out += "static GLuint make_phong_program(void);\nstatic GLuint phong_program;\n";
    if (student)
        out += "/* Your shader (the sources are below the main function): the program draws the model. */\n"
               "static GLuint make_student_program(void);\nstatic GLuint student_program;\n";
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
    if (student) out += "    student_program = make_student_program();  /* exits if it does not build */\n";
    out += "    glutDisplayFunc(display);\n"
           "    glutReshapeFunc(reshape);\n"
           "    glutKeyboardFunc(keyboard);\n"
           "    glutMainLoop();\n"
           "    return 0;\n"
           "}\n";
    if (phong) out += phong_code();
    if (student_shader) out += student_program_code(*student_shader);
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
