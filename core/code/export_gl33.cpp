// export_gl33.cpp: the OpenGL 3.3 core program (format gl33): the same picture without fixed
// function. The lighting code becomes uniforms of the GLSL 3.30 emulator (core/render/gl33.h),
// each fixed-function call in a comment above its replacement; the matrices are computed in C
// as fixed function computes them.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "core/code/export.h"
#include "core/code/export_parts.h"
#include "core/code/printer.h"
#include "core/render/gl33.h"
#include "core/render/render.h"
#include "core/shader/glsl_source.h"

#ifndef GLTUTOR_VERSION
#define GLTUTOR_VERSION "dev"
#endif

namespace gt {

using namespace export_parts;

namespace {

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

// ---- a student's #version 330 shader ----------------------------------------------------

// The student's shader for the OpenGL 3.3 program: checked and bounded, and of the 3.30 dialect
// in both stages, which reads the emulator's uniforms by their names; the lecture's built-ins
// (gl_LightSource, ftransform(), ...) exist only in a compatibility context.
ExportedShader gl33_student_shader(const Scene& s) {
    ExportedShader sh = exported_shader(s.shader);  // check_glsl first: its error wins
    if (glsl_dialect(s.shader.vertex) != GlslDialect::Core330 || glsl_dialect(s.shader.fragment) != GlslDialect::Core330)
        throw std::runtime_error("field shader: the lecture's dialect needs the compatibility profile: export --format glut");
    return sh;
}

// use_program(): the emulator's program and the student's each keep uniforms of their own, where
// fixed function kept one state for every draw. display() sets them in the program in use, so a
// switch hands every uniform the two share by name over to the next program.
std::string gl33_use_program_code() {
    return "\n/* ---- Two programs, one lighting state ----\n"
           " * Fixed function keeps one lighting state for every draw; each GLSL program keeps uniforms of\n"
           " * its own. display() sets them in the program in use: your program draws the model, the\n"
           " * emulator's draws what fixed function draws beside it (the Gouraud half of a split view, a\n"
           " * wireframe on top). So a switch hands every uniform the two programs share, by name, over\n"
           " * to the next one, and finds the next one's locations. */\n"
           "static GLuint emulator_program, student_program, program_in_use;\n\n"
           "static void use_program(GLuint next)\n"
           "{\n"
           "    GLint count = 0, i, k, size = 0, from, to;\n"
           "    GLenum type;\n"
           "    GLchar name[128], element[160];\n"
           "    GLfloat f[16];  /* room for a mat4, the largest kind either program has */\n"
           "    GLint n[16];\n\n"
           "    if (next == program_in_use)\n"
           "        return;\n"
           "    glUseProgram(next);\n"
           "    glGetProgramiv(next, GL_ACTIVE_UNIFORMS, &count);\n"
           "    for (i = 0; i < count; ++i) {\n"
           "        char *bracket;\n\n"
           "        glGetActiveUniform(next, (GLuint) i, sizeof name, NULL, &size, &type, name);\n"
           "        bracket = strchr(name, '[');  /* an array is listed as name[0] */\n"
           "        if (bracket)\n"
           "            *bracket = '\\0';\n"
           "        for (k = 0; k < size; ++k) {\n"
           "            if (bracket)\n"
           "                snprintf(element, sizeof element, \"%s[%d]\", name, (int) k);\n"
           "            else\n"
           "                snprintf(element, sizeof element, \"%s\", name);\n"
           "            from = glGetUniformLocation(program_in_use, element);\n"
           "            to = glGetUniformLocation(next, element);\n"
           "            if (from < 0 || to < 0)\n"
           "                continue;\n"
           "            glGetUniformfv(program_in_use, from, f);\n"
           "            glGetUniformiv(program_in_use, from, n);\n"
           "            switch (type) {\n"
           "            case GL_FLOAT: glUniform1fv(to, 1, f); break;\n"
           "            case GL_FLOAT_VEC2: glUniform2fv(to, 1, f); break;\n"
           "            case GL_FLOAT_VEC3: glUniform3fv(to, 1, f); break;\n"
           "            case GL_FLOAT_VEC4: glUniform4fv(to, 1, f); break;\n"
           "            case GL_FLOAT_MAT3: glUniformMatrix3fv(to, 1, GL_FALSE, f); break;\n"
           "            case GL_FLOAT_MAT4: glUniformMatrix4fv(to, 1, GL_FALSE, f); break;\n"
           "            case GL_INT: case GL_BOOL: glUniform1iv(to, 1, n); break;\n"
           "            case GL_INT_VEC2: case GL_BOOL_VEC2: glUniform2iv(to, 1, n); break;\n"
           "            case GL_INT_VEC3: case GL_BOOL_VEC3: glUniform3iv(to, 1, n); break;\n"
           "            case GL_INT_VEC4: case GL_BOOL_VEC4: glUniform4iv(to, 1, n); break;\n"
           "            default: break;  /* a kind the emulator has none of */\n"
           "            }\n"
           "        }\n"
           "    }\n"
           "    program_in_use = next;\n"
           "    find_uniforms(next);\n"
           "}\n";
}

// The printer's OpenGL 3.3 form of glUseProgram is the emulator's per_pixel switch; with a
// student's shader (where no list holds gltutor's Phong program) each one is a switch of
// programs instead. Every UseProgram call must be found, or the picture would not be the tutor's.
std::string switch_programs(std::string body, const std::vector<GlCall>& calls) {
    struct Swap {
        float which;
        const char *printed, *instead;
    };
    const Swap swaps[] = {
        {2, "    /* glUseProgram(phong_program); */\n    glUniform1i(u_per_pixel, GL_TRUE);\n",
         "    /* glUseProgram(student_program); */\n    use_program(student_program);  /* your shader draws the model */\n"},
        {0, "    /* glUseProgram(0); */\n    glUniform1i(u_per_pixel, GL_FALSE);\n",
         "    /* glUseProgram(0); */\n    use_program(emulator_program);  /* fixed function again: the emulator */\n"},
    };
    for (const Swap& sw : swaps) {
        int expected = 0, found = 0;
        for (const GlCall& c : calls) expected += c.fn == GlFn::UseProgram && c.v[0] == sw.which;
        const std::string from = sw.printed, to = sw.instead;
        for (size_t p = 0; (p = body.find(from, p)) != std::string::npos; p += to.size(), ++found)
            body.replace(p, from.size(), to);
        if (found != expected) throw std::logic_error("gl33 export: the printer's glUseProgram is not where expected");
    }
    return body;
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
    const bool student = std::any_of(calls.begin(), calls.end(),
                                     [](const GlCall& c) { return c.fn == GlFn::UseProgram && c.v[0] == 2; });
    // Checked before anything is written: a shader that fails its checks is an error, no program.
    const std::optional<ExportedShader> student_shader =
        student ? std::optional<ExportedShader>(gl33_student_shader(s)) : std::nullopt;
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
           " * bottom. It draws the picture of `gltutor render` of the same state.\n" +
           std::string(student ? " * Your shader (the state's, #version 330) draws the model where gltutor's shaders would,\n"
                                 " * as `gltutor render --pipeline gl33` draws it: the same uniforms, per_pixel GL_FALSE.\n"
                               : "") +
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
    if (student) out += gl33_use_program_code();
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
    if (student) body = switch_programs(std::move(body), calls);
    out += "\n/* The tutor's code, call by call: the fixed-function call, then what replaces it. */\n"
           "static void display(void)\n"
           "{\n"
           "    GLfloat projection[16], modelview[16];\n";
    if (calls_have(calls, GlFn::PushMatrix)) out += "    GLfloat saved_modelview[16];\n";
    out += "\n" + body + "}\n";
    out += gl33_program_code();
    if (student_shader) out += student_program_code(*student_shader);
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
           "    find_uniforms(program);\n" +
           std::string(student ? "    emulator_program = program_in_use = program;\n"
                                 "    student_program = make_student_program();  /* exits if it does not build */\n"
                               : "") +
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

}  // namespace gt
