// test_student_shader.cpp: a student's shader as part of the state, drawn by the renderer through
// OSMesa (real GL), and on the command line: the state file's `shader` field, the starts, the
// lecture's dialect reading the command window's own lighting state, GL's equation per pixel
// against `shading: phong`, the last good program while an edit does not build, `shader check`,
// `render --fragment-shader`, and the shader as a lesson's free parameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/code/gl_calls.h"
#include "core/code/printer.h"
#include "core/image/image.h"
#include "core/lessons/lesson.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/shader/shader_starts.h"
#include "core/shader/student_program.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "test_helpers.h"

using namespace gt;
using namespace gt::test;

namespace {

constexpr int kSize = 160;

Scene teapot_scene() {
    Scene s = default_scene(Tutor::LightMaterial);
    s.model = ModelChoice{"teapot", 12};
    s.rotation = {15, -25, 0};
    s.lights[0].position = {1, 1.5f, 3, 1};
    s.front.specular = {1, 1, 1, 1};
    s.front.shininess = 20;
    return s;
}

Image draw(Renderer& r, OffscreenContext& ctx, const Scene& s) {
    r.draw_screen_view(s, Viewport{0, 0, ctx.width(), ctx.height()});
    return ctx.read_pixels();
}

int max_channel_difference(const Image& a, const Image& b) {
    int worst = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    return worst;
}

// Pixels that are not the clear colour.
int covered(const Image& img, const Scene& s) {
    const int clear = static_cast<int>(std::lround(s.clear_color[0] * 255));
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (std::abs(img.at(x, y)[0] - clear) > 2 || std::abs(img.at(x, y)[2] - clear) > 2) ++n;
    return n;
}

int brightest(const Image& img) {
    int best = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) best = std::max(best, int(img.at(x, y)[1]));
    return best;
}

const char* kBrokenFragment = "varying vec3 eye_point;\nvarying vec3 eye_normal;\nvoid main()\n{\n"
                              "    gl_FragColor = vec4(undeclared_colour, 1.0);\n}\n";

}  // namespace

TEST(StudentShaderState, SavesAndLoadsBackAndOldStatesHaveNone) {
    Scene s = teapot_scene();
    EXPECT_EQ(scene_to_json(s).find("\"shader\""), std::string::npos);  // no shader: no field
    s.shader = shader_start(ShaderStart::LecturePhong);
    const std::string text = scene_to_json(s);
    EXPECT_NE(text.find("\"shader\""), std::string::npos);
    EXPECT_EQ(scene_from_json(text, "s.json", Tutor::LightMaterial), s);
    // A state written before shaders existed reads as before: no shader.
    const Scene old = scene_from_json(R"({"tutor": "lightmaterial", "shading": "phong"})", "old.json", Tutor::LightMaterial);
    EXPECT_FALSE(old.shader.active());
}

TEST(StudentShaderState, AHostileShaderIsOneErrorAtItsLineBeforeAnyDriverSeesIt) {
    const std::string text =
        R"({"shader": {"fragment": "void main()\n{\n#extension GL_ARB_foo : enable\n}\n"}})";
    try {
        (void)scene_from_json(text, "hostile.json", Tutor::LightMaterial);
        FAIL() << "accepted";
    } catch (const StateError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        EXPECT_NE(m.find("hostile.json:1:"), std::string::npos) << m;
        EXPECT_NE(m.find("shader.fragment"), std::string::npos) << m;
        EXPECT_NE(m.find("line 3"), std::string::npos) << m;
        EXPECT_NE(m.find("#extension"), std::string::npos) << m;
    }
    EXPECT_THROW((void)scene_from_json(R"({"shader": {"vertex": 3}})", "n.json", Tutor::LightMaterial), StateError);
}

TEST(StudentShaderState, AStageLeftOutTakesTheStartItBelongsWith) {
    const StudentShader lecture = shader_start(ShaderStart::LecturePhong);
    const StudentShader core = shader_start(ShaderStart::ShaderVersion);
    nlohmann::json j;
    j["shader"]["fragment"] = "#version 120\n" + lecture.fragment;
    Scene s = scene_from_json(j.dump(), "f.json", Tutor::LightMaterial);
    EXPECT_EQ(s.shader.vertex, lecture.vertex);
    j["shader"]["fragment"] = core.fragment;
    s = scene_from_json(j.dump(), "f.json", Tutor::LightMaterial);
    EXPECT_EQ(s.shader.vertex, core.vertex);
}

TEST(StudentShaderRender, TheLecturesDialectLightsTheTeapotFromTheCommandWindowsState) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    Scene s = teapot_scene();
    s.shader = shader_start(ShaderStart::LecturePhong);
    const StudentPrograms::Drawn d = r.student_program(s.shader);
    ASSERT_TRUE(d.current) << (d.build && !d.build->diagnostics.empty() ? describe(d.build->diagnostics[0]) : "");
    const Image lit = draw(r, ctx, s);
    EXPECT_GT(covered(lit, s), kSize * kSize / 20);
    EXPECT_GT(brightest(lit), 230);  // the white highlight of the specular term
    // The built-ins read what glLightfv set: moving light_pos moves the picture.
    Scene moved = s;
    moved.lights[0].position = {-2, 0.5f, 1, 1};
    EXPECT_GT(max_channel_difference(lit, draw(r, ctx, moved)), 60);
    // And the material: a black diffuse and specular leave only the ambient.
    Scene dark = s;
    dark.front.diffuse = {0, 0, 0, 1};
    dark.front.specular = {0, 0, 0, 1};
    EXPECT_LT(brightest(draw(r, ctx, dark)), 80);
    r.clear_cache();
}

TEST(StudentShaderRender, GlsEquationPerPixelMatchesShadingPhong) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    Scene base = teapot_scene();
    std::vector<Scene> scenes;
    scenes.push_back(base);
    Scene two = base;  // two lights, a spot and attenuation, a local viewer
    two.lights[1].enabled = true;
    two.lights[1].position = {-1, -0.5f, 2, 1};
    two.lights[1].diffuse = {0.2f, 0.3f, 0.9f, 1};
    two.lights[1].specular = {0, 0.5f, 1, 1};
    two.lights[1].spot_cutoff = 30;
    two.lights[1].spot_direction = {0.5f, 0.2f, -1};
    two.lights[1].spot_exponent = 4;
    two.lights[0].linear_attenuation = 0.2f;
    two.light_model.local_viewer = true;
    scenes.push_back(two);
    Scene directional = base;
    directional.lights[0].position = {1, 1, 1, 0};
    directional.light_space = LightSpace::Eye;
    scenes.push_back(directional);
    for (const Scene& s : scenes) {
        Scene phong = s;
        phong.shading = Shading::Phong;
        Scene student = s;
        student.shader = shader_start(ShaderStart::GlEquation);
        ASSERT_TRUE(r.student_program(student.shader).current);
        EXPECT_LE(max_channel_difference(draw(r, ctx, phong), draw(r, ctx, student)), 1);
    }
    r.clear_cache();
}

TEST(StudentShaderRender, AnEditThatDoesNotBuildDrawsTheLastGoodOneOnlyWhereAFallbackIsSet) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    Scene good = teapot_scene();
    good.shader = shader_start(ShaderStart::LecturePhong);
    Scene broken = good;
    broken.shader.fragment = kBrokenFragment;
    const Image good_picture = draw(r, ctx, good);
    // Headless, where nothing is set: a source that does not build draws nothing of its own.
    StudentPrograms::Drawn d = r.student_program(broken.shader);
    EXPECT_FALSE(d.current);
    EXPECT_EQ(d.program, 0u);
    ASSERT_NE(d.build, nullptr);
    ASSERT_FALSE(d.build->diagnostics.empty());
    EXPECT_EQ(d.build->diagnostics[0].line, 5);
    EXPECT_EQ(d.build->diagnostics[0].stage, ShaderStage::Fragment);
    // The window names the student's last good one: it draws, the same picture.
    r.set_student_fallback(good.shader);
    d = r.student_program(broken.shader);
    EXPECT_FALSE(d.current);
    EXPECT_NE(d.program, 0u);
    EXPECT_EQ(max_channel_difference(draw(r, ctx, broken), good_picture), 0);
    r.clear_cache();
}

TEST(StudentShaderCode, TheCommandWindowShowsTheStudentsProgramInUse) {
    Scene s = teapot_scene();
    s.shader = shader_start(ShaderStart::LecturePhong);
    const std::string code = print_code(lower(s)).text;
    EXPECT_NE(code.find("glUseProgram(student_program);"), std::string::npos) << code;
    EXPECT_EQ(code.find("phong_program"), std::string::npos) << code;
    s.shading = Shading::Split;  // Gouraud on the left, the student's on the right
    const std::string split = print_code(lower(s)).text;
    EXPECT_NE(split.find("glUseProgram(student_program);"), std::string::npos);
    EXPECT_NE(split.find("glScissor"), std::string::npos);
}

TEST(StudentShaderLesson, TheShaderIsFreeOrLockedAsAWhole) {
    const Lesson l = load_lesson("lecture11");
    int shader_steps = 0;
    for (const LessonStep& st : l.steps) {
        if (!st.is_exercise() || !st.state.shader.active()) continue;
        ++shader_steps;
        const ParamDesc& vertex = *find_param("shader.vertex");
        const ParamDesc& fragment = *find_param("shader.fragment");
        EXPECT_TRUE(st.is_free(fragment, 0)) << st.title;
        EXPECT_FALSE(st.is_free(vertex, 0)) << st.title;
        // A hand-edited answer cannot change the locked stage.
        Scene answer = *st.target;
        answer.shader.vertex = "void main() { gl_Position = vec4(0.0); }\n";
        EXPECT_EQ(st.apply_free(answer).shader.vertex, st.state.shader.vertex);
        EXPECT_EQ(st.apply_free(answer).shader.fragment, st.target->shader.fragment);
    }
    EXPECT_GE(shader_steps, 3);
}

TEST(ShaderCli, CheckSaysWhatCompiledAndPutsEachErrorAtItsLine) {
    const std::string dir = temp_dir() + "/shader_check";
    std::filesystem::create_directories(dir);
    const StudentShader lecture = shader_start(ShaderStart::LecturePhong);
    write_text(dir + "/good.vert", lecture.vertex);
    write_text(dir + "/good.frag", lecture.fragment);
    write_text(dir + "/bad.frag", kBrokenFragment);
    write_text(dir + "/hostile.frag", "void main()\n{\n#extension GL_ARB_foo : enable\n}\n");
    write_text(dir + "/shader.txt", lecture.fragment);
    RunResult r = run("env -u DISPLAY " + gltutor() + " shader check " + dir + "/good.vert " + dir + "/good.frag");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("good.vert: compiled (vertex shader"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("good.frag: compiled (fragment shader"), std::string::npos) << r.out;
    r = run(gltutor() + " shader check " + dir + "/bad.frag " + dir + "/good.frag");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(dir + "/bad.frag:5: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("undeclared_colour"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("good.frag: compiled"), std::string::npos) << r.out;  // the others still checked
    r = run(gltutor() + " shader check " + dir + "/hostile.frag");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(dir + "/hostile.frag:3: #extension"), std::string::npos) << r.err;
    r = run(gltutor() + " shader check " + dir + "/shader.txt");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(".vert or .frag"), std::string::npos) << r.err;
    r = run(gltutor() + " shader check --stage fragment " + dir + "/shader.txt");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST(ShaderCli, RenderAndStateTakeShaderFilesAndABrokenOneWritesNothing) {
    const std::string dir = temp_dir() + "/shader_render";
    std::filesystem::create_directories(dir);
    const StudentShader lecture = shader_start(ShaderStart::LecturePhong);
    write_text(dir + "/lit.frag", lecture.fragment);
    write_text(dir + "/bad.frag", kBrokenFragment);
    // Only the fragment stage given: the vertex stage is the lecture's start.
    RunResult r = run(gltutor() + " state --fragment-shader " + dir + "/lit.frag");
    ASSERT_EQ(r.status, 0) << r.err;
    const Scene s = scene_from_json(r.out, "state.json", Tutor::LightMaterial);
    EXPECT_EQ(s.shader.fragment, lecture.fragment);
    EXPECT_EQ(s.shader.vertex, lecture.vertex);
    r = run("env -u DISPLAY " + gltutor() + " render --model teapot --fragment-shader " + dir + "/lit.frag --size 96x96 --out " +
            dir + "/lit.png");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_png(dir + "/lit.png").width, 96);
    r = run(gltutor() + " render --fragment-shader " + dir + "/bad.frag --out " + dir + "/bad.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("gltutor: error: " + dir + "/bad.frag:5: "), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad.png"));
    r = run(gltutor() + " render --fragment-shader " + dir + "/missing.frag --out " + dir + "/m.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("missing.frag"), std::string::npos) << r.err;
}

TEST(StudentShaderRender, ADraggedLiteralIsDrawnThroughOneProgramWithThePixelsOfEachValue) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    Scene s = teapot_scene();
    s.shader = shader_start(ShaderStart::LecturePhong);
    s.shader.fragment = "void main()\n{\n    gl_FragColor = vec4(0.50, 0.25, 0.75, 1.0);\n}\n";
    const size_t begin = s.shader.fragment.find("0.50");
    r.set_student_live_literal(StudentPrograms::LiveLiteral{s.shader, ShaderStage::Fragment, begin, begin + 4});
    unsigned live_program = 0;
    for (const char* value : {"0.62", "0.10", "-0.30", "1.00"}) {
        Scene v = s;
        v.shader.fragment.replace(begin, 4, value);
        const StudentPrograms::Drawn d = r.student_program(v.shader);
        ASSERT_TRUE(d.current) << value;
        if (!live_program) live_program = d.program;
        EXPECT_EQ(d.program, live_program) << "one program for every value";
        const Image live = draw(r, ctx, v);
        // The same value compiled as a literal, with no drag going on.
        r.set_student_live_literal(std::nullopt);
        const StudentPrograms::Drawn compiled = r.student_program(v.shader);
        EXPECT_NE(compiled.program, live_program);
        EXPECT_EQ(max_channel_difference(live, draw(r, ctx, v)), 0) << value;
        r.set_student_live_literal(StudentPrograms::LiveLiteral{s.shader, ShaderStage::Fragment, begin, begin + 4});
    }
    // A literal that must stay constant (an array's size) cannot be a uniform: each value is
    // compiled as written, and still draws.
    Scene c = s;
    c.shader.fragment = "const int n = 2;\nfloat w[n];\nvoid main()\n{\n    gl_FragColor = vec4(0.50, 0.2, 0.2, 1.0);\n}\n";
    const size_t at = c.shader.fragment.find("0.50");
    r.set_student_live_literal(StudentPrograms::LiveLiteral{c.shader, ShaderStage::Fragment, at, at + 4});
    Scene c2 = c;
    c2.shader.fragment.replace(at, 4, "0.70");
    EXPECT_TRUE(r.student_program(c2.shader).current);
    r.set_student_live_literal(std::nullopt);
    r.clear_cache();
}

TEST(ShaderCli, AThreeThirtyProgramIsDrawnByTheEmulatorWhichSetsItsUniforms) {
    const std::string dir = temp_dir() + "/shader_330";
    std::filesystem::create_directories(dir);
    write_text(dir + "/green.frag", "#version 330\nout vec4 colour;\nvoid main() { colour = vec4(0.1, 0.6, 0.2, 1.0); }\n");
    const RunResult r = run("env -u DISPLAY " + gltutor() + " render --model sphere --fragment-shader " + dir +
                            "/green.frag --size 64x64 --out " + dir + "/green.png");
    ASSERT_EQ(r.status, 0) << r.err;
    const Image img = read_png(dir + "/green.png");
    EXPECT_NEAR(img.at(32, 32)[0], 26, 1);  // 0.1, 0.6, 0.2 of 255
    EXPECT_NEAR(img.at(32, 32)[1], 153, 1);
    EXPECT_NEAR(img.at(32, 32)[2], 51, 1);
}
