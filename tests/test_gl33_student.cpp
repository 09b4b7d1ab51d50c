// test_gl33_student.cpp: a student's shader of the lecture's dialect drawn by the fixed-function
// emulator (core/render/gl33.h, gl33_student.cpp), through the translation of
// core/shader/glsl_translate.h: the text it makes (no GL), then under OSMesa the pictures of
// Gl33Renderer in a 3.3 core context beside Renderer's in a compatibility context, whose
// built-ins are Mesa's own, pixel for pixel; the same broken shader's errors at the same lines
// through both; a loop that never ends cut and painted magenta; `render --pipeline gl33`.
// The page (WebGL 2) is held to the same in test_web.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/lessons/lesson.h"
#include "core/render/gl33.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/shader/glsl_translate.h"
#include "core/shader/shader_starts.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

int lines_of(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::string line_at(const std::string& s, int line) {  // 1-based; "" past the end
    size_t at = 0;
    for (int i = 1; i < line; ++i) {
        at = s.find('\n', at);
        if (at == std::string::npos) return "";
        ++at;
    }
    return s.substr(at, s.find('\n', at) - at);
}

TranslatedGlsl translated(const std::string& source, ShaderStage stage, GlslTarget target = GlslTarget::Es300) {
    return translate_glsl(bound_loops(source, stage).text, stage, target);
}

}  // namespace

// ---- the text ----------------------------------------------------------------------------------

TEST(GlslTranslate, TwoLinesGoFirstAndEveryStudentLineKeepsItsPlace) {
    const StudentShader lecture = shader_start(ShaderStart::LecturePhong);
    for (const ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment}) {
        const std::string& src = stage == ShaderStage::Vertex ? lecture.vertex : lecture.fragment;
        const BoundedGlsl bounded = bound_loops(src, stage);
        for (const GlslTarget target : {GlslTarget::Es300, GlslTarget::Core330}) {
            const TranslatedGlsl t = translate_glsl(bounded.text, stage, target);
            EXPECT_EQ(t.lines_added, 2);
            EXPECT_EQ(lines_of(t.text), lines_of(bounded.text) + 2);
            EXPECT_EQ(line_at(t.text, 1), target == GlslTarget::Es300 ? "#version 300 es" : "#version 330 core");
            EXPECT_TRUE(t.unsupported.empty());
            // The student's comments are theirs, word for word, on their lines.
            for (int l = 1; l <= lines_of(src); ++l) {
                const std::string mine = line_at(src, l);
                if (mine.rfind("//", 0) == 0) {
                    EXPECT_EQ(line_at(t.text, l + 2), mine);
                }
            }
            // No compatibility name is left in code.
            const std::string code = t.text.substr(t.text.find('\n'));
            for (const std::string gone : {"gl_Vertex", "gl_Normal", "gl_ModelViewMatrix", "gl_NormalMatrix",
                                           "ftransform", "gl_LightSource", "gl_FrontLightProduct", "gl_FrontMaterial",
                                           "gl_FragColor", "varying"})
                for (size_t at = code.find(gone); at != std::string::npos; at = code.find(gone, at + 1))
                    EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(code[at - 1])) || code[at - 1] == '_')
                        << gone << " in\n" << t.text;
        }
    }
    const TranslatedGlsl vs = translated(lecture.vertex, ShaderStage::Vertex);
    EXPECT_NE(line_at(vs.text, 2).find("precision highp float;"), std::string::npos);
    EXPECT_NE(line_at(vs.text, 2).find("layout(location = 0) in vec4 gltutor_Vertex;"), std::string::npos);
    EXPECT_NE(line_at(vs.text, 2).find("layout(location = 1) in vec3 gltutor_Normal;"), std::string::npos);
    EXPECT_NE(vs.text.find("out vec3 eye_point;"), std::string::npos);
    EXPECT_NE(vs.text.find("gl_Position = gltutor_ftransform();"), std::string::npos);
    const TranslatedGlsl fs = translated(lecture.fragment, ShaderStage::Fragment);
    EXPECT_NE(fs.text.find("in vec3 eye_point;"), std::string::npos);
    EXPECT_NE(line_at(fs.text, 2).find("out vec4 gltutor_FragColor;"), std::string::npos);
    EXPECT_NE(line_at(fs.text, 2).find("uniform gltutor_LightProducts gltutor_FrontLightProduct[8];"), std::string::npos);
    EXPECT_EQ(line_at(fs.text, 2).find("gltutor_BackMaterial"), std::string::npos) << "only what the text uses";
    // bound_loops' own main(), after the student's last line, writes the output gltutor declares.
    EXPECT_NE(fs.text.find("if (gltutor_loop_cut) gltutor_FragColor = vec4(1.0, 0.0, 1.0, 1.0); }"), std::string::npos);
}

TEST(GlslTranslate, RenamesOnlyCodeAndMapsTheDriversWordsBack) {
    const std::string src = "#version 120\n"
                            "// gl_FragColor here stays: a comment\n"
                            "#ifdef GL_ES\n"
                            "precision mediump float;\n"
                            "#endif\n"
                            "#define LIGHT gl_LightSource[0]\n"
                            "uniform float sample; /* gl_LightModel */\n"
                            "void main() { gl_FragColor = vec4(LIGHT.diffuse.rgb * sample, 1.0); }\n";
    const TranslatedGlsl t = translated(src, ShaderStage::Fragment);
    EXPECT_EQ(line_at(t.text, 3), "") << "the student's #version is emptied, its line kept";
    EXPECT_EQ(line_at(t.text, 4), "// gl_FragColor here stays: a comment");
    EXPECT_EQ(line_at(t.text, 5), "#ifdef gltutor_GL_ES") << "undefined, as on the desktop";
    EXPECT_EQ(line_at(t.text, 8), "#define LIGHT gltutor_LightSource[0]");
    const std::string nine = line_at(t.text, 9);  // bound_loops' prelude first, on the same line
    EXPECT_EQ(nine.substr(nine.find("uniform")), "uniform float gltutor_id_sample; /* gl_LightModel */");
    EXPECT_EQ(lines_of(t.text), lines_of(bound_loops(src, ShaderStage::Fragment).text) + 2);
    // A driver's words about line 11 of the text: the student's line 9, in the student's names.
    const GlslDiagnostic d = student_diagnostic(
        {ShaderStage::Fragment, 11, "'gltutor_id_sample' : cannot convert from 'gltutor_LightSourceParameters'"}, t);
    EXPECT_EQ(d.line, 9);
    EXPECT_EQ(d.message, "'sample' : cannot convert from 'gl_LightSourceParameters'");
    EXPECT_EQ(student_diagnostic({ShaderStage::Fragment, 2, "x"}, t).line, 0) << "gltutor's own line";
    // The dialect's built-ins of another stage, and those the emulator has not, are said plainly.
    const TranslatedGlsl odd = translated("void main() { gl_Position = gl_TexCoord[0] + vec4(gl_FragColor); }",
                                          ShaderStage::Vertex);
    ASSERT_EQ(odd.unsupported.size(), 2u);
    EXPECT_EQ(odd.unsupported[0].line, 1);
    EXPECT_NE(odd.unsupported[0].message.find("gl_TexCoord"), std::string::npos);
    EXPECT_NE(odd.unsupported[1].message.find("fragment shader's built-in"), std::string::npos);
    // A 3.30 text is written for the emulator's names: only its version line changes.
    const StudentShader core = shader_start(ShaderStart::ShaderVersion);
    const TranslatedGlsl c = translated(core.vertex, ShaderStage::Vertex);
    EXPECT_EQ(c.text.substr(c.text.find('\n', c.text.find('\n') + 1) + 1),
              bound_loops(core.vertex, ShaderStage::Vertex).text.substr(std::string(kGlsl330Header).size()));
}

// ---- pictures under OSMesa ---------------------------------------------------------------------

namespace {

constexpr int kW = 160, kH = 140;

struct Comparison {
    int worst = 0;
    long differ = 0;
};

Comparison compare_rgb(const Image& a, const Image& b) {
    Comparison c;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.at(x, y)[k]) - int(b.at(x, y)[k])));
            c.worst = std::max(c.worst, d);
            c.differ += d > 0;
        }
    return c;
}

long pixels_like(const Image& im, int r, int g, int b) {
    long n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            n += std::abs(im.at(x, y)[0] - r) <= 1 && std::abs(im.at(x, y)[1] - g) <= 1 && std::abs(im.at(x, y)[2] - b) <= 1;
    return n;
}

long lit_pixels(const Image& im, const Scene& s) {
    const int bg = static_cast<int>(std::lround(s.clear_color[0] * 255));
    long n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) n += std::abs(im.at(x, y)[0] - bg) > 2 || std::abs(im.at(x, y)[2] - bg) > 2;
    return n;
}

// The same scene by Renderer (compatibility context: Mesa's own built-ins) and Gl33Renderer
// (3.3 core: the translation and gltutor's uniforms).
class BothWays {
public:
    BothWays() : fixed_(kW, kH), core_(kW, kH, GlProfile::Core33) {}
    ~BothWays() {
        fixed_.make_current();
        ff_.clear_cache();
        core_.make_current();
        emu_.clear_cache();
    }
    Image desktop(const Scene& s) {
        fixed_.make_current();
        ff_.draw_screen_view(s, {0, 0, kW, kH});
        return fixed_.read_pixels();
    }
    Image emulated(const Scene& s) {
        core_.make_current();
        emu_.draw_screen_view(s, {0, 0, kW, kH});
        return core_.read_pixels();
    }
    StudentPrograms::Drawn desktop_build(const StudentShader& sh) {
        fixed_.make_current();
        return ff_.student_program(sh);
    }
    StudentPrograms::Drawn emulated_build(const StudentShader& sh) {
        core_.make_current();
        return emu_.student_program(sh);
    }
    Gl33Renderer& emulator() {
        core_.make_current();
        return emu_;
    }

private:
    OffscreenContext fixed_, core_;
    Renderer ff_;
    Gl33Renderer emu_;
};

std::string first_error(const StudentPrograms::Drawn& d) {
    return d.build && !d.build->diagnostics.empty() ? describe(d.build->diagnostics[0]) : "";
}

Scene teapot(const StudentShader& sh) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.model = ModelChoice{"teapot", 12};
    s.rotation = {15, -25, 0};
    s.lights[0].position = {1, 1.5f, 3, 1};
    s.front.specular = {1, 1, 1, 1};
    s.front.shininess = 20;
    s.shader = sh;
    return s;
}

// Draws both ways, checks the emulator built the student's program and drew the model, and
// returns how far the pictures are apart.
Comparison compare(BothWays& both, const Scene& s, const char* what) {
    const StudentPrograms::Drawn d = both.emulated_build(s.shader);
    EXPECT_TRUE(d.current) << what << ": " << first_error(d);
    EXPECT_TRUE(both.desktop_build(s.shader).current) << what;
    const Image a = both.desktop(s), b = both.emulated(s);
    EXPECT_GT(lit_pixels(b, s), kW * kH / 20) << what;
    const Comparison c = compare_rgb(a, b);
    std::cout << "[gl33 student] " << what << ": " << c.differ << " of " << kW * kH << " pixels differ, worst " << c.worst
              << "/255\n";
    if (c.worst > 1 && std::getenv("GLTUTOR_GL33_DUMP")) {
        const std::string base = std::string(std::getenv("GLTUTOR_GL33_DUMP")) + "/" + what;  // a folder
        write_png(base + "-desktop.png", a);
        write_png(base + "-gl33.png", b);
    }
    return c;
}

const LessonStep& lecture11_step(int number) {
    static const Lesson lesson = load_lesson("lecture11");
    return lesson.steps.at(static_cast<size_t>(number - 1));
}

}  // namespace

TEST(Gl33Student, TheLecturesPhongMatchesTheDesktopOnEveryPixel) {
    BothWays both;
    Scene s = teapot(shader_start(ShaderStart::LecturePhong));
    EXPECT_LE(compare(both, s, "lecture-phong").worst, 1);
    // The built-ins follow the command list: another light, another material, the eye's light.
    s.lights[0].position = {-2, 0.5f, 1, 1};
    s.front = *find_preset("Gold");
    s.light_space = LightSpace::Eye;
    EXPECT_LE(compare(both, s, "lecture-phong-moved").worst, 1);
    // The split view (GL's Gouraud on the left, the student's on the right) and the wireframe over it.
    s.shading = Shading::Split;
    EXPECT_LE(compare(both, s, "lecture-phong-split").worst, 1);
    s.polygon_mode = PolygonMode::FillAndLine;
    EXPECT_LE(compare(both, s, "lecture-phong-split-wireframe").worst, 1);
}

TEST(Gl33Student, Lecture11sTwoLightsTargetMatchesTheDesktopOnEveryPixel) {
    const LessonStep& step = lecture11_step(23);
    ASSERT_EQ(step.title, "Two lights, per pixel");
    ASSERT_TRUE(step.target.has_value());
    ASSERT_NE(step.target->shader.fragment.find("for (int i = 0; i < 2; ++i)"), std::string::npos);
    BothWays both;
    EXPECT_LE(compare(both, *step.target, "lecture11-step23-target").worst, 1);
    EXPECT_LE(compare(both, step.state, "lecture11-step23-start").worst, 1);
}

TEST(Gl33Student, GlsEquationPerPixelWithItsSwitchesMatchesTheDesktop) {
    // gltutor's own GLSL 1.20 Phong: the built-in struct types, every light, and the uniforms the
    // command list sets by name (local_viewer, two_side, lights_enabled).
    BothWays both;
    Scene s = teapot(shader_start(ShaderStart::GlEquation));
    s.lights[1].enabled = true;
    s.lights[1].position = {-1, -0.5f, 2, 1};
    s.lights[1].diffuse = {0.2f, 0.3f, 0.9f, 1};
    s.lights[1].specular = {0, 0.5f, 1, 1};
    s.lights[1].spot_cutoff = 30;
    s.lights[1].spot_direction = {0.5f, 0.2f, -1};
    s.lights[1].spot_exponent = 4;
    s.lights[0].linear_attenuation = 0.2f;
    s.light_model.local_viewer = true;
    s.light_model.two_side = true;
    s.back = *find_preset("Ruby");
    EXPECT_LE(compare(both, s, "gl-equation").worst, 1);
    s.light_model = LightModel{};
    s.lights[2].enabled = true;
    s.lights[2].position = {0, 2, 0.5f, 0};
    s.lights[2].diffuse = {0.6f, 0.2f, 0.1f, 1};
    EXPECT_LE(compare(both, s, "gl-equation-three-lights").worst, 1);
}

namespace {

// The lecture's Gouraud shading: one light in the vertex stage into gl_FrontColor, the fragment
// stage passing gl_Color on through gl_FragData[0].
StudentShader gouraud_shader() {
    return {"void main()\n{\n"
            "    vec3 p = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
            "    vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
            "    vec3 l = normalize(gl_LightSource[0].position.xyz - p);\n"
            "    vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));\n"
            "    float d = max(dot(n, l), 0.0);\n"
            "    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0;\n"
            "    gl_FrontColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient\n"
            "                  + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;\n"
            "    gl_Position = ftransform();\n}\n",
            "void main()\n{\n    gl_FragData[0] = gl_Color;\n}\n"};
}

}  // namespace

TEST(Gl33Student, GouraudThroughGlFrontColorAndGlFragDataMatchesTheDesktop) {
    // The white highlight sums past 1 at vertices: the colour is clamped there, before it is
    // interpolated, as a compatibility context clamps it; and glShadeModel(GL_FLAT) flattens it.
    BothWays both;
    Scene s = teapot(gouraud_shader());
    EXPECT_LE(compare(both, s, "gouraud-frag-data").worst, 1);
    s.shade_model = ShadeModel::Flat;
    EXPECT_LE(compare(both, s, "gouraud-flat").worst, 1);
    const TranslatedGlsl vs = translated(s.shader.vertex, ShaderStage::Vertex);
    EXPECT_EQ(lines_of(vs.text), lines_of(s.shader.vertex) + 3) << "one line appended, after the student's";
    EXPECT_NE(vs.text.find("void gltutor_vertex_main()"), std::string::npos);
}

TEST(Gl33Student, EveryBuiltInReadsWhatMesaHolds) {
    // Each built-in the translation declares, shown as a colour, beside Mesa's own value: a
    // spotlight and a light that is none, both materials, the products, the matrices' forms.
    const std::string vertex = "varying vec4 probe;\n"
                               "void main() {\n"
                               "    gl_Position = ftransform();\n"
                               "    mat4 m = gl_ModelViewMatrixInverse * gl_ModelViewMatrix;\n"
                               "    mat4 p = gl_ProjectionMatrixInverseTranspose * gl_ProjectionMatrixTranspose;\n"
                               "    probe = vec4(m[0][0] * 0.5, m[1][1] * 0.25, p[2][2] * 0.75,\n"
                               "                 0.5 + 0.1 * (gl_ModelViewProjectionMatrixInverse * gl_Position).x);\n"
                               "}\n";
    const char* probes[] = {
        "vec4(vec3(gl_LightSource[0].spotCosCutoff, gl_LightSource[1].spotCosCutoff, gl_LightSource[1].spotExponent / 8.0)"
        " * 0.5 + 0.5, 1.0)",
        "vec4(gl_LightSource[0].spotCutoff / 360.0, gl_LightSource[1].spotCutoff / 360.0, gl_LightSource[1].halfVector.w * 0.5, 1.0)",
        "vec4(gl_LightSource[1].halfVector.xyz * 0.5 + 0.5, 1.0)",
        "vec4(gl_LightSource[0].halfVector.xyz * 0.5 + 0.5, 1.0)",
        "vec4(gl_LightSource[1].spotDirection * 0.25 + 0.5, 1.0)",
        "vec4(gl_LightSource[1].position.xyz * 0.1 + 0.5, gl_LightSource[1].position.w)",
        "vec4(gl_LightSource[1].constantAttenuation, gl_LightSource[1].linearAttenuation, "
        "gl_LightSource[1].quadraticAttenuation, 1.0)",
        "gl_FrontLightModelProduct.sceneColor + vec4(0.0, 0.0, 0.0, 1.0)",
        "gl_BackLightModelProduct.sceneColor",
        "gl_FrontLightProduct[1].ambient + gl_FrontLightProduct[1].diffuse * 0.5",
        "gl_BackLightProduct[1].specular + vec4(gl_BackMaterial.shininess / 128.0)",
        "vec4(gl_FrontMaterial.emission.rgb + gl_LightModel.ambient.rgb * 0.5, gl_FrontMaterial.diffuse.a)",
        "vec4(gl_NormalMatrix[0] * 0.5 + 0.5, 1.0)",
        "probe",
    };
    BothWays both;
    Scene s = teapot({});
    s.lights[1].enabled = true;
    s.lights[1].position = {-1, -0.5f, 2, 1};
    s.lights[1].ambient = {0.1f, 0.2f, 0.3f, 1};
    s.lights[1].diffuse = {0.2f, 0.3f, 0.9f, 1};
    s.lights[1].specular = {0.7f, 0.5f, 1, 1};
    s.lights[1].spot_cutoff = 30;
    s.lights[1].spot_direction = {0.5f, 0.2f, -1};
    s.lights[1].spot_exponent = 4;
    s.lights[1].constant_attenuation = 0.5f;
    s.lights[1].linear_attenuation = 0.2f;
    s.lights[1].quadratic_attenuation = 0.1f;
    s.light_model.two_side = true;
    s.front = *find_preset("Brass");
    s.front.emission = {0.1f, 0.05f, 0, 1};
    s.back = *find_preset("Ruby");
    s.rotation = {20, 30, 0};
    for (size_t i = 0; i < std::size(probes); ++i) {
        s.shader = {vertex, "varying vec4 probe;\nvoid main() {\n    gl_FragColor = " + std::string(probes[i]) + ";\n}\n"};
        EXPECT_LE(compare(both, s, ("probe-" + std::to_string(i)).c_str()).worst, 1) << probes[i];
    }
}

namespace {

struct Broken {
    const char* what;
    ShaderStage stage;
    std::string source;
    int line;  // where the error is
};

std::vector<Broken> broken_shaders() {
    const StudentShader lecture = shader_start(ShaderStart::LecturePhong);
    std::vector<Broken> out;
    out.push_back({"undeclared", ShaderStage::Fragment,
                   "varying vec3 eye_point;\nvarying vec3 eye_normal;\nvoid main()\n{\n"
                   "    gl_FragColor = vec4(undeclared_colour, 1.0);\n}\n", 5});
    out.push_back({"type mismatch after #version 120", ShaderStage::Fragment,
                   "// a comment first\n#version 120\nvarying vec3 eye_normal;\nvoid main() {\n"
                   "    vec4 c = gl_FrontLightProduct[0].diffuse;\n    vec3 wrong = c;\n"
                   "    gl_FragColor = c;\n}\n", 6});
    out.push_back({"no such member of a built-in", ShaderStage::Fragment,
                   "varying vec3 eye_normal;\nvoid main() {\n    float s = gl_FrontMaterial.shininess;\n"
                   "    gl_FragColor = gl_FrontLightProduct[0].shininess * s;\n}\n", 4});
    out.push_back({"inside a bounded loop", ShaderStage::Fragment,
                   "varying vec3 eye_normal;\nvoid main() {\n    vec4 c = vec4(0.0);\n"
                   "    for (int i = 0; i < 2; ++i) {\n        c += gl_LightSource[i].diffuse;\n"
                   "        c += not_a_function(i);\n    }\n    gl_FragColor = c;\n}\n", 6});
    out.push_back({"undeclared in the vertex stage", ShaderStage::Vertex,
                   "varying vec3 eye_point;\nvarying vec3 eye_normal;\n\nvoid main()\n{\n"
                   "    eye_point = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
                   "    eye_normal = normalize(gl_NormalMatrix * normal_typo);\n"
                   "    gl_Position = ftransform();\n}\n", 7});
    out.push_back({"a call with the wrong arguments", ShaderStage::Vertex,
                   "varying vec3 eye_point;\nvarying vec3 eye_normal;\nvoid main()\n{\n"
                   "    eye_point = vec3(gl_ModelViewMatrix * gl_Vertex);\n    eye_normal = gl_Normal;\n"
                   "    gl_Position = ftransform(1.0);\n}\n", 7});
    (void)lecture;
    return out;
}

StudentShader with_stage(ShaderStage stage, const std::string& source) {
    StudentShader sh = shader_start(ShaderStart::LecturePhong);
    (stage == ShaderStage::Vertex ? sh.vertex : sh.fragment) = source;
    return sh;
}

// The lines of a build's errors (warnings aside), of one stage.
std::set<int> error_lines(const StudentPrograms::Drawn& d, ShaderStage stage) {
    std::set<int> out;
    if (!d.build) return out;
    for (const GlslDiagnostic& g : d.build->diagnostics)
        if (g.stage == stage && g.message.rfind("warning: ", 0) != 0) out.insert(g.line);
    return out;
}

}  // namespace

TEST(Gl33Student, ABrokenShadersErrorsAreAtTheDesktopsLines) {
    BothWays both;
    for (const Broken& b : broken_shaders()) {
        const StudentShader sh = with_stage(b.stage, b.source);
        const StudentPrograms::Drawn desk = both.desktop_build(sh), emu = both.emulated_build(sh);
        EXPECT_FALSE(desk.current) << b.what;
        EXPECT_FALSE(emu.current) << b.what;
        EXPECT_EQ(emu.program, 0u) << b.what << ": no fallback is set";
        const std::set<int> d = error_lines(desk, b.stage), e = error_lines(emu, b.stage);
        EXPECT_EQ(d, std::set<int>{b.line}) << b.what << ": the desktop says " << first_error(desk);
        EXPECT_EQ(e, d) << b.what << ": the emulator says " << first_error(emu);
        for (const GlslDiagnostic& g : emu.build->diagnostics) {
            EXPECT_EQ(g.message.find("gltutor_"), std::string::npos) << b.what << ": " << g.message;
            std::cout << "[gl33 student] " << b.what << ": " << describe(g) << "\n";
        }
    }
}

TEST(Gl33Student, AnEditThatDoesNotBuildDrawsTheFallbackWhereOneIsSet) {
    BothWays both;
    const Scene good = teapot(shader_start(ShaderStart::LecturePhong));
    Scene broken = good;
    broken.shader.fragment = broken_shaders()[0].source;
    const Image good_picture = both.emulated(good);
    Gl33Renderer& r = both.emulator();
    const unsigned before = r.generation();
    r.set_student_fallback(good.shader);
    EXPECT_NE(r.generation(), before);
    const StudentPrograms::Drawn d = r.student_program(broken.shader);
    EXPECT_FALSE(d.current);
    EXPECT_NE(d.program, 0u);
    ASSERT_NE(d.build, nullptr);
    EXPECT_EQ(d.build->diagnostics.at(0).line, 5);
    EXPECT_EQ(compare_rgb(both.emulated(broken), good_picture).worst, 0);
    // Without one, as the desktop: fixed function (the emulator's Gouraud) draws the model.
    r.set_student_fallback({});
    Scene gouraud = good;
    gouraud.shader = {};
    EXPECT_EQ(compare_rgb(both.emulated(broken), both.emulated(gouraud)).worst, 0);
}

TEST(Gl33Student, ALoopThatNeverEndsIsCutAndPaintedMagenta) {
    BothWays both;
    StudentShader sh = shader_start(ShaderStart::LecturePhong);
    sh.fragment = "varying vec3 eye_normal;\nvoid main()\n{\n    for (;;) {}\n"
                  "    gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);\n}\n";
    const Scene s = teapot(sh);
    const StudentPrograms::Drawn d = both.emulated_build(sh);
    ASSERT_TRUE(d.current) << first_error(d);
    EXPECT_EQ(d.build->unbounded_fragment_lines, std::vector<int>{4});
    const Image emu = both.emulated(s);  // it returns: the loop was cut
    EXPECT_GT(pixels_like(emu, 255, 0, 255), kW * kH / 20);
    EXPECT_EQ(pixels_like(emu, 0, 255, 0), 0);
    EXPECT_LE(compare_rgb(emu, both.desktop(s)).worst, 1);
}

// ---- `gltutor render --pipeline gl33` ------------------------------------------------------------

TEST(Gl33Student, RenderPipelineGl33DrawsTheShaderAndSaysWhereItIsBroken) {
    const std::string dir = temp_dir() + "/gl33_student";
    std::filesystem::create_directories(dir);
    const Scene good = teapot(shader_start(ShaderStart::LecturePhong));
    write_text(dir + "/good.json", scene_to_json(good));
    const std::string size = " --size " + std::to_string(kW) + "x" + std::to_string(kH);
    const RunResult a = run("env -u DISPLAY " + gltutor() + " render --state " + dir + "/good.json" + size + " --out " +
                            dir + "/fixed.png");
    const RunResult b = run("env -u DISPLAY " + gltutor() + " render --pipeline gl33 --state " + dir + "/good.json" +
                            size + " --out " + dir + "/gl33.png");
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    const Comparison c = compare_rgb(read_png(dir + "/fixed.png"), read_png(dir + "/gl33.png"));
    std::cout << "[gl33 student] render --pipeline gl33: worst " << c.worst << "/255\n";
    EXPECT_LE(c.worst, 1);

    Scene broken = good;
    broken.shader.fragment = broken_shaders()[0].source;
    write_text(dir + "/broken.json", scene_to_json(broken));
    write_text(dir + "/broken.frag", broken.shader.fragment);
    for (const std::string pipeline : {"", " --pipeline gl33"}) {
        const RunResult r = run("env -u DISPLAY " + gltutor() + " render" + pipeline + " --state " + dir +
                                "/broken.json" + size + " --out " + dir + "/no.png");
        EXPECT_EQ(r.status, 2) << pipeline;
        EXPECT_EQ(r.err.rfind("gltutor: error: shader.fragment:5: ", 0), 0u) << pipeline << ": " << r.err;
        const RunResult f = run("env -u DISPLAY " + gltutor() + " render" + pipeline + " --state " + dir +
                                "/good.json --fragment-shader " + dir + "/broken.frag" + size + " --out " + dir + "/no.png");
        EXPECT_EQ(f.status, 2) << pipeline;
        EXPECT_EQ(f.err.rfind("gltutor: error: " + dir + "/broken.frag:5: ", 0), 0u) << pipeline << ": " << f.err;
        EXPECT_FALSE(std::filesystem::exists(dir + "/no.png"));
    }
}
