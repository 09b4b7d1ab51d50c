// printer.cpp: the GL command list as C source, with the position of every number recorded so
// the command window can make it draggable.
#include "core/code/printer.h"

#include <GL/gl.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gt {

std::string format_float(float v, bool round_trip, int decimals) {
    if (v == 0) v = 0;  // no "-0.00"
    char buf[64];
    if (!round_trip) {
        std::snprintf(buf, sizeof buf, "%.*f", decimals, static_cast<double>(v));
        std::string s = buf;
        if (s.rfind("-0.", 0) == 0 && std::strtod(s.c_str(), nullptr) == 0) s.erase(0, 1);
        return s;
    }
    // The shortest text that reads back to exactly v, written as a float literal: plain
    // decimals where they read naturally ("60.0f", not the shortest %g's "6e+01f"), else %g.
    const double a = std::fabs(static_cast<double>(v));
    bool done = false;
    if (a >= 1e-4 && a < 1e7) {
        for (int d = 0; d <= 16 && !done; ++d) {
            std::snprintf(buf, sizeof buf, "%.*f", d, static_cast<double>(v));
            done = std::strtof(buf, nullptr) == v;
        }
    }
    for (int p = 1; p <= 9 && !done; ++p) {
        std::snprintf(buf, sizeof buf, "%.*g", p, static_cast<double>(v));
        done = std::strtof(buf, nullptr) == v;
    }
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s + "f";
}

namespace {

// The C name of the program a UseProgram call's v[0] (or a Uniform1i's v[1]) names.
const char* program_name(float which) {
    return which == 2 ? "student_program" : which != 0 ? "phong_program" : "0";
}

struct Out {
    const PrintOptions& opt;
    CodeText code;
    bool at_line_start = true;
    int current_call = -1;
    std::string matrix = "modelview";  // gl33: the matrix glMatrixMode chose

    // Starts a line if one is due: the indent, and which call the line belongs to.
    void begin_line() {
        if (!at_line_start) return;
        code.text += opt.indent;
        code.line_call.push_back(current_call);
        at_line_start = false;
    }
    void put(const std::string& s) {
        for (char ch : s) {
            begin_line();
            code.text += ch;
            if (ch == '\n') at_line_start = true;
        }
    }
    void number(float v, const std::string& path, int component) {
        begin_line();
        NumberSpan sp;
        sp.begin = code.text.size();
        code.text += format_float(v, opt.round_trip, opt.decimals);
        sp.end = code.text.size();
        sp.param_path = path;
        sp.component = component;
        sp.call_index = current_call;
        code.spans.push_back(std::move(sp));
    }
    void word(const std::string& w, const std::string& path, int component) {
        begin_line();
        NumberSpan sp;
        sp.begin = code.text.size();
        code.text += w;
        sp.end = code.text.size();
        sp.param_path = path;
        sp.component = component;
        sp.call_index = current_call;
        sp.is_bool = true;
        code.spans.push_back(std::move(sp));
    }
};

bool is_vector_call(const GlCall& c) {
    return c.fn == GlFn::Lightfv || c.fn == GlFn::Materialfv || c.fn == GlFn::LightModelfv;
}
bool is_scalar_call(const GlCall& c) {
    return (c.fn == GlFn::Lightf || c.fn == GlFn::Materialf) && !c.array_name.empty();
}
bool declares(const GlCall& c) { return is_vector_call(c) || is_scalar_call(c); }

// Calls that share a declaration block: same function family and target.
bool same_block(const GlCall& a, const GlCall& b) {
    auto family = [](GlFn f) {
        switch (f) {
        case GlFn::Lightfv:
        case GlFn::Lightf: return 1;
        case GlFn::Materialfv:
        case GlFn::Materialf: return 2;
        case GlFn::LightModelfv:
        case GlFn::LightModeli: return 3;
        default: return 0;
        }
    };
    return family(a.fn) != 0 && family(a.fn) == family(b.fn) && a.target == b.target &&
           a.section == b.section;
}

const char* fn_name(GlFn f) {
    switch (f) {
    case GlFn::Lightfv: return "glLightfv";
    case GlFn::Lightf: return "glLightf";
    case GlFn::Materialfv: return "glMaterialfv";
    case GlFn::Materialf: return "glMaterialf";
    case GlFn::LightModelfv: return "glLightModelfv";
    case GlFn::LightModeli: return "glLightModeli";
    default: return "";
    }
}

// gluPerspective's arguments and the closing ");\n".
void perspective_arguments(Out& o, const GlCall& c) {
    o.number(c.v[0], "camera.fovy", 0);
    o.put(", ");
    if (o.opt.perspective_aspect.empty())
        o.number(c.v[1], "", 0);  // the viewport's aspect ratio, not a parameter
    else
        o.put(o.opt.perspective_aspect);
    o.put(", ");
    o.number(c.v[2], "camera.near", 0);
    o.put(", ");
    o.number(c.v[3], "camera.far", 0);
    o.put(");\n");
}

// gluLookAt's nine numbers, a row each for eye, center and up, after `head`.
void look_at_rows(Out& o, const GlCall& c, const std::string& head) {
    static const char* parts[3] = {"camera.eye", "camera.center", "camera.up"};
    static const char* notes[3] = {"  /* eye */", "  /* center */", "  /* up */"};
    for (int r = 0; r < 3; ++r) {
        o.put(r == 0 ? head : std::string(head.size(), ' '));
        for (int k = 0; k < 3; ++k) {
            if (k) o.put(", ");
            o.number(c.v[r * 3 + k], parts[r], k);
        }
        o.put(r < 2 ? "," : ");");
        o.put(std::string(notes[r]) + "\n");
    }
}

void print_call(Out& o, const std::vector<GlCall>& calls, size_t i) {
    const GlCall& c = calls[i];
    o.current_call = static_cast<int>(i);
    const std::string& path = c.param_path;
    switch (c.fn) {
    case GlFn::ClearColor:
        o.put("glClearColor(");
        for (int k = 0; k < 4; ++k) {
            if (k) o.put(", ");
            o.number(c.v[k], path, k);
        }
        o.put(");\n");
        break;
    case GlFn::MatrixMode: o.put(std::string("glMatrixMode(") + gl_enum_name(c.target) + ");\n"); break;
    case GlFn::LoadIdentity: o.put("glLoadIdentity();\n"); break;
    case GlFn::Perspective:
        o.put("gluPerspective(");
        perspective_arguments(o, c);
        break;
    case GlFn::LookAt: look_at_rows(o, c, "gluLookAt("); break;
    case GlFn::PushMatrix: o.put("glPushMatrix();\n"); break;
    case GlFn::PopMatrix: o.put("glPopMatrix();\n"); break;
    case GlFn::Rotatef: {
        const int axis = c.v[1] != 0 ? 0 : (c.v[2] != 0 ? 1 : 2);
        o.put("glRotatef(");
        o.number(c.v[0], path, axis);
        o.put(", ");
        for (int k = 1; k < 4; ++k) {
            if (k > 1) o.put(", ");
            o.put(format_float(c.v[k], o.opt.round_trip, 1));
        }
        o.put(");\n");
        break;
    }
    case GlFn::Translatef:
    case GlFn::Scalef:
        o.put(c.fn == GlFn::Translatef ? "glTranslatef(" : "glScalef(");
        for (int k = 0; k < 3; ++k) {
            if (k) o.put(", ");
            o.number(c.v[k], path, k);
        }
        o.put(");\n");
        break;
    case GlFn::Lightfv:
    case GlFn::Materialfv:
        o.put(std::string(fn_name(c.fn)) + "(" + gl_enum_name(c.target) + ", " +
              gl_enum_name(c.pname) + ", " + c.array_name + ");\n");
        break;
    case GlFn::Lightf:
    case GlFn::Materialf:
        o.put(std::string(fn_name(c.fn)) + "(" + gl_enum_name(c.target) + ", " +
              gl_enum_name(c.pname) + ", ");
        if (c.array_name.empty())
            o.number(c.v[0], path, 0);
        else
            o.put(c.array_name);
        o.put(");\n");
        break;
    case GlFn::LightModelfv:
        o.put(std::string("glLightModelfv(") + gl_enum_name(c.pname) + ", " + c.array_name + ");\n");
        break;
    case GlFn::LightModeli:
        o.put(std::string("glLightModeli(") + gl_enum_name(c.pname) + ", ");
        o.word(c.v[0] != 0 ? "GL_TRUE" : "GL_FALSE", path, 0);
        o.put(");\n");
        break;
    case GlFn::Enable:
    case GlFn::Disable:
        if ((c.target >= GL_LIGHT0 && c.target < GL_LIGHT0 + kMaxLights) || c.target == GL_NORMALIZE) {
            o.word(c.fn == GlFn::Enable ? "glEnable" : "glDisable", path, 0);
            o.put(std::string("(") + gl_enum_name(c.target) + ");\n");
        } else {
            o.put(std::string(c.fn == GlFn::Enable ? "glEnable(" : "glDisable(") +
                  gl_enum_name(c.target) + ");\n");
        }
        break;
    case GlFn::ShadeModel:
        o.put("glShadeModel(");
        o.word(gl_enum_name(c.target), path, 0);
        o.put(");\n");
        break;
    case GlFn::Clear: o.put("glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n"); break;
    case GlFn::PolygonMode:
        o.put(std::string("glPolygonMode(GL_FRONT_AND_BACK, ") + gl_enum_name(c.target) + ");\n");
        break;
    case GlFn::PolygonOffset:
        o.put("glPolygonOffset(" + format_float(c.v[0], o.opt.round_trip, 1) + ", " +
              format_float(c.v[1], o.opt.round_trip, 1) + ");\n");
        break;
    case GlFn::Color3f:
        o.put("glColor3f(");
        for (int k = 0; k < 3; ++k) {
            if (k) o.put(", ");
            o.put(format_float(c.v[k], o.opt.round_trip, o.opt.decimals));
        }
        o.put(");\n");
        break;
    case GlFn::DrawModel: o.put("draw_model();\n"); break;
    case GlFn::UseProgram: o.put(std::string("glUseProgram(") + program_name(c.v[0]) + ");\n"); break;
    case GlFn::Uniform1i:
        o.put(std::string("glUniform1i(glGetUniformLocation(") + program_name(c.v[1]) + ", \"" + c.array_name + "\"), ");
        if (c.param_path.empty())
            o.put(std::to_string(static_cast<int>(c.v[0])));
        else
            o.word(c.v[0] != 0 ? "GL_TRUE" : "GL_FALSE", c.param_path, 0);
        o.put(");\n");
        break;
    case GlFn::Scissor:
        o.put("glScissor(" + std::to_string(static_cast<int>(c.v[0])) + ", " +
              std::to_string(static_cast<int>(c.v[1])) + ", " + std::to_string(static_cast<int>(c.v[2])) +
              ", " + std::to_string(static_cast<int>(c.v[3])) + ");\n");
        break;
    }
}


// ---- the Shader version (PrintOptions::gl33) ------------------------------------------------

// The uniform a light or material parameter becomes (core/render/gl33.h's names).
std::string light_uniform(uint32_t pname) {
    switch (pname) {
    case GL_POSITION: return "light_pos";
    case GL_AMBIENT: return "light_Ka";
    case GL_DIFFUSE: return "light_Kd";
    case GL_SPECULAR: return "light_Ks";
    case GL_SPOT_DIRECTION: return "light_spot_direction";
    case GL_SPOT_EXPONENT: return "light_spot_exponent";
    case GL_SPOT_CUTOFF: return "light_spot_cutoff";
    case GL_CONSTANT_ATTENUATION: return "light_Kc";
    case GL_LINEAR_ATTENUATION: return "light_Kl";
    case GL_QUADRATIC_ATTENUATION: return "light_Kq";
    default: return "light_unknown";
    }
}
std::string material_uniform(uint32_t pname) {
    switch (pname) {
    case GL_AMBIENT: return "material_Ka";
    case GL_DIFFUSE: return "material_Kd";
    case GL_SPECULAR: return "material_Ks";
    case GL_EMISSION: return "material_Ke";
    case GL_SHININESS: return "material_Se";
    default: return "material_unknown";
    }
}

void print_call_gl33(Out& o, const std::vector<GlCall>& calls, size_t i) {
    const GlCall& c = calls[i];
    o.current_call = static_cast<int>(i);
    const std::string& path = c.param_path;
    const std::string& m = o.matrix;
    auto was = [&](const std::string& ff) { o.put("/* " + ff + " */\n"); };
    auto numbers = [&](int from, int to, const std::string& p, int first_component) {
        for (int k = from; k < to; ++k) {
            o.put(", ");
            o.number(c.v[k], p, first_component + k - from);
        }
    };
    switch (c.fn) {
    case GlFn::ClearColor:
    case GlFn::Clear:
    case GlFn::PolygonMode:
    case GlFn::PolygonOffset:
    case GlFn::Scissor:
        print_call(o, calls, i);  // the same call in OpenGL 3.3
        break;
    case GlFn::MatrixMode:
        o.matrix = c.target == GL_PROJECTION ? "projection" : "modelview";
        was(std::string("glMatrixMode(") + gl_enum_name(c.target) + "): the calls below change " + o.matrix);
        break;
    case GlFn::LoadIdentity:
        was("glLoadIdentity();");
        o.put("mat4_identity(" + m + ");\n");
        break;
    case GlFn::Perspective:
        was("gluPerspective(fovy, aspect, near, far);");
        o.put("mat4_perspective(" + m + ", ");
        perspective_arguments(o, c);
        break;
    case GlFn::LookAt:
        was("gluLookAt(eye, center, up);");
        look_at_rows(o, c, "mat4_look_at(" + m + ", ");
        break;
    case GlFn::PushMatrix:
        was("glPushMatrix();");
        o.put("mat4_copy(saved_" + m + ", " + m + ");\n");
        break;
    case GlFn::PopMatrix:
        was("glPopMatrix();");
        o.put("mat4_copy(" + m + ", saved_" + m + ");\n");
        break;
    case GlFn::Rotatef: {
        const int axis = c.v[1] != 0 ? 0 : (c.v[2] != 0 ? 1 : 2);
        was("glRotatef(angle, x, y, z);");
        o.put("mat4_rotate(" + m + ", ");
        o.number(c.v[0], path, axis);
        for (int k = 1; k < 4; ++k) o.put(", " + format_float(c.v[k], o.opt.round_trip, 1));
        o.put(");\n");
        break;
    }
    case GlFn::Translatef:
    case GlFn::Scalef:
        was(c.fn == GlFn::Translatef ? "glTranslatef(x, y, z);" : "glScalef(x, y, z);");
        o.put((c.fn == GlFn::Translatef ? "mat4_translate(" : "mat4_scale(") + m);
        numbers(0, 3, path, 0);
        o.put(");\n");
        break;
    case GlFn::Lightfv:
    case GlFn::Lightf: {
        const int light = static_cast<int>(c.target - GL_LIGHT0);
        const std::string u = "u_" + light_uniform(c.pname) + "[" + std::to_string(light) + "]";
        std::string ff = std::string(fn_name(c.fn)) + "(" + gl_enum_name(c.target) + ", " + gl_enum_name(c.pname) + ", ";
        if (c.pname == GL_POSITION) {
            was(ff + c.array_name + "): GL keeps the point in eye space, " + m + " * " + c.array_name);
            o.put("glUniform4fv(" + u + ", 1, eye_point(" + m + ", " + c.array_name + "));\n");
        } else if (c.pname == GL_SPOT_DIRECTION) {
            was(ff + c.array_name + "): GL keeps the direction in eye space, " + m + "'s 3x3 * " + c.array_name);
            o.put("glUniform3fv(" + u + ", 1, eye_direction(" + m + ", " + c.array_name + "));\n");
        } else if (c.fn == GlFn::Lightfv) {
            was(ff + c.array_name + ");");
            o.put("glUniform4fv(" + u + ", 1, " + c.array_name + ");\n");
        } else if (c.array_name.empty()) {
            was(ff + "value);");
            o.put("glUniform1f(" + u + ", ");
            o.number(c.v[0], path, 0);
            o.put(");\n");
        } else {
            was(ff + c.array_name + ");");
            o.put("glUniform1f(" + u + ", " + c.array_name + ");\n");
        }
        break;
    }
    case GlFn::Materialfv:
    case GlFn::Materialf: {
        const std::string value = c.array_name.empty() ? format_float(c.v[0], o.opt.round_trip, o.opt.decimals)
                                                        : c.array_name;
        was(std::string(fn_name(c.fn)) + "(" + gl_enum_name(c.target) + ", " + gl_enum_name(c.pname) + ", " +
            value + ");");
        for (int face = 0; face < 2; ++face) {
            if (c.target != GL_FRONT_AND_BACK && c.target != (face == 0 ? GL_FRONT : GL_BACK)) continue;
            const std::string u = "u_" + material_uniform(c.pname) + "[" + std::to_string(face) + "]";
            if (c.fn == GlFn::Materialfv)
                o.put("glUniform4fv(" + u + ", 1, " + c.array_name + ");\n");
            else
                o.put("glUniform1f(" + u + ", " + value + ");\n");
        }
        break;
    }
    case GlFn::LightModelfv:
        was(std::string("glLightModelfv(") + gl_enum_name(c.pname) + ", " + c.array_name + ");");
        o.put("glUniform4fv(u_lmodel_Ka, 1, " + c.array_name + ");\n");
        break;
    case GlFn::LightModeli:
        was(std::string("glLightModeli(") + gl_enum_name(c.pname) + ", " + (c.v[0] != 0 ? "GL_TRUE" : "GL_FALSE") + ");");
        o.put(std::string("glUniform1i(") + (c.pname == GL_LIGHT_MODEL_TWO_SIDE ? "u_two_side" : "u_local_viewer") + ", ");
        o.word(c.v[0] != 0 ? "GL_TRUE" : "GL_FALSE", path, 0);
        o.put(");\n");
        break;
    case GlFn::Enable:
    case GlFn::Disable: {
        const bool on = c.fn == GlFn::Enable;
        std::string u;
        if (c.target >= GL_LIGHT0 && c.target < GL_LIGHT0 + kMaxLights)
            u = "u_light_enabled[" + std::to_string(c.target - GL_LIGHT0) + "]";
        else if (c.target == GL_LIGHTING)
            u = "u_lighting";
        else if (c.target == GL_NORMALIZE)
            u = "u_normalize_normals";
        if (u.empty()) {
            print_call(o, calls, i);  // raster state: the same call in OpenGL 3.3
            break;
        }
        was(std::string(on ? "glEnable(" : "glDisable(") + gl_enum_name(c.target) + ");");
        o.put("glUniform1i(" + u + ", ");
        if (path.empty())
            o.put(on ? "GL_TRUE" : "GL_FALSE");
        else
            o.word(on ? "GL_TRUE" : "GL_FALSE", path, 0);
        o.put(");\n");
        break;
    }
    case GlFn::ShadeModel:
        was(std::string("glShadeModel(") + gl_enum_name(c.target) + ");");
        o.put("glUniform1i(u_flat_shading, ");
        o.word(c.target == GL_FLAT ? "GL_TRUE" : "GL_FALSE", path, 0);
        o.put(");\n");
        break;
    case GlFn::Color3f:
        was("glColor3f(r, g, b);");
        o.put("glUniform4f(u_color");
        for (int k = 0; k < 3; ++k) o.put(", " + format_float(c.v[k], o.opt.round_trip, o.opt.decimals));
        o.put(", " + format_float(1.0f, o.opt.round_trip, o.opt.decimals) + ");\n");
        break;
    case GlFn::DrawModel:
        was("draw_model();");
        o.put("draw_model(projection, modelview);\n");
        break;
    case GlFn::UseProgram:
        was(c.v[0] != 0 ? "glUseProgram(phong_program);" : "glUseProgram(0);");
        o.put(std::string("glUniform1i(u_per_pixel, ") + (c.v[0] != 0 ? "GL_TRUE" : "GL_FALSE") + ");\n");
        break;
    case GlFn::Uniform1i: break;  // the GLSL 1.20 program's switches: uniforms here already
    }
}

void print_declaration(Out& o, const GlCall& c, size_t pad, int index) {
    o.current_call = index;
    std::string name = c.array_name + (is_vector_call(c) ? "[]" : "");
    if (name.size() < pad) name.append(pad - name.size(), ' ');
    o.put("GLfloat " + name + " = ");
    if (is_vector_call(c)) {
        o.put("{ ");
        for (int k = 0; k < c.n; ++k) {
            if (k) o.put(" , ");
            o.number(c.v[k], c.param_path, k);
        }
        o.put(" };\n");
    } else {
        o.number(c.v[0], c.param_path, 0);
        o.put(";\n");
    }
}

bool visible(const GlCall& c, const PrintOptions& opt) {
    if (!opt.show_setup && c.section == GlSection::Setup) return false;
    if (!opt.show_projection && c.section == GlSection::Projection) return false;
    if (!opt.show_disabled_lights && c.fn == GlFn::Disable && c.target >= GL_LIGHT0 &&
        c.target < GL_LIGHT0 + kMaxLights)
        return false;
    return true;
}

}  // namespace

CodeText print_code(const std::vector<GlCall>& calls, const PrintOptions& opt) {
    Out o{opt, {}, true, -1};
    GlSection last_section = GlSection::Setup;
    bool first = true;
    for (size_t i = 0; i < calls.size();) {
        const GlCall& c = calls[i];
        if (!visible(c, opt)) {
            ++i;
            continue;
        }
        if (!first && c.section != last_section) o.put("\n");
        // A block of light, material or light model calls: declarations first, then calls,
        // as the classic tutors lay them out.
        size_t j = i + 1;
        if (declares(c) || same_block(c, c)) {
            while (j < calls.size() && same_block(c, calls[j])) ++j;
        }
        size_t pad = 0;
        for (size_t k = i; k < j; ++k)
            if (declares(calls[k]))
                pad = std::max(pad, calls[k].array_name.size() + (is_vector_call(calls[k]) ? 2 : 0));
        bool any_decl = false;
        for (size_t k = i; k < j; ++k)
            if (declares(calls[k])) {
                print_declaration(o, calls[k], pad, static_cast<int>(k));
                any_decl = true;
            }
        for (size_t k = i; k < j; ++k) {
            if (opt.gl33)
                print_call_gl33(o, calls, k);
            else
                print_call(o, calls, k);
        }
        if (any_decl && j < calls.size() && calls[j].section == c.section) o.put("\n");
        last_section = c.section;
        first = false;
        i = j;
    }
    return o.code;
}

}  // namespace gt
