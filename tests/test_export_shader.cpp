// test_export_shader.cpp: the export of a state whose shader draws the model (the state's
// `shader`). The GLUT program (the lecture's dialect) and the OpenGL 3.3 program (a #version 330
// shader) are exported, built as a student builds them (-Werror), run under Xvfb (one server of
// this test's own), and their windows must show the pixels of `gltutor render` of the same
// state: the same program text (bound_loops' output) on the same Mesa. A loop that never ends
// is bounded in the export too (the program draws its frame, the cut pixels magenta, as
// `gltutor render` draws them); a shader that does not compile makes the program print the
// compiler's log and exit 1; a shader that fails gltutor's checks is one error line and no file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/code/export.h"
#include "core/lessons/lesson.h"
#include "core/shader/glsl_source.h"
#include "core/shader/shader_starts.h"
#include "core/state/state_json.h"
#include "export_test_util.h"
#include "test_helpers.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;

namespace {

bool have(const std::string& tool) { return run("command -v " + tool).status == 0; }

// The lecture's fragment shader with a loop in main that never ends by itself.
std::string endless_fragment() {
    std::string f = shader_start(ShaderStart::LecturePhong).fragment;
    const std::string at = "void main()\n{\n";
    const size_t p = f.find(at);
    EXPECT_NE(p, std::string::npos);
    f.insert(p + at.size(), "    for (;;) {}\n");
    return f;
}

// The Shader version's fragment shader lit per pixel whatever per_pixel says: a student's
// #version 330 Phong, which differs from the emulator's Gouraud half of a split view.
std::string per_pixel_330_fragment() {
    std::string f = shader_start(ShaderStart::ShaderVersion).fragment;
    const std::string decl = "uniform bool  per_pixel;";
    const size_t p = f.find(decl);
    EXPECT_NE(p, std::string::npos);
    f.replace(p, decl.size(), "const bool    per_pixel = true;");
    return f;
}

struct Job {
    std::string name;
    Scene scene;
    ExportFormat format = ExportFormat::Glut;
    int width = 256, height = 256;
};

std::vector<Job> jobs() {
    const Lesson lecture = load_lesson("lecture11");
    const StudentShader phong = shader_start(ShaderStart::LecturePhong);
    std::vector<Job> out;
    {
        Scene s = default_scene(Tutor::LightMaterial);  // the torus, drawn by glutSolidTorus
        s.shader = phong;
        out.push_back({"the lecture's Phong on lightmaterial's default", s});
    }
    out.push_back({"lecture11 step 21's target (the lecture's Phong, teapot)", *lecture.steps[20].target});
    out.push_back({"lecture11 step 23's target (a loop over two lights)", *lecture.steps[22].target});
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.shader = phong;
        s.shading = Shading::Split;
        out.push_back({"split: GL's Gouraud | the lecture's Phong", s, ExportFormat::Glut, 300, 200});
    }
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.model.name = "soccerball";  // the OBJ's groups in their own materials
        s.rotation = {20, 30, 0};
        s.polygon_mode = PolygonMode::FillAndLine;
        s.shader = phong;
        out.push_back({"soccerball in its materials, wireframe on top", s, ExportFormat::Glut, 240, 200});
    }
    {
        Scene s = *lecture.steps[20].target;
        s.shader.fragment = endless_fragment();
        out.push_back({"for (;;) {} in main: bounded, the cut pixels magenta", s, ExportFormat::Glut, 200, 200});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.shader = shader_start(ShaderStart::ShaderVersion);
        out.push_back({"gl33: the Shader version's program as the student's", s, ExportFormat::Gl33});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"sphere", 12};
        s.shader = shader_start(ShaderStart::ShaderVersion);
        s.shader.fragment = per_pixel_330_fragment();
        s.shading = Shading::Split;
        out.push_back({"gl33 split: the emulator's Gouraud | a student's 3.30 Phong", s, ExportFormat::Gl33, 300, 200});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"torus", 9};
        s.polygon_mode = PolygonMode::FillAndLine;
        s.shader = shader_start(ShaderStart::ShaderVersion);
        s.shader.fragment = per_pixel_330_fragment();
        out.push_back({"gl33: a student's 3.30 Phong, the emulator's wireframe on top", s, ExportFormat::Gl33, 220, 220});
    }
    return out;
}

std::string compile_command(ExportFormat f, const std::string& base) {
    if (f == ExportFormat::Glut) return student_compile(base + ".c", base);
    return c_compiler() + " -std=c99 -Wall -Wextra -Werror " + base + ".c -lglfw -lGL -lm -o " + base;
}

int count_colour(const Image& img, uint8_t r, uint8_t g, uint8_t b) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            n += p[0] == r && p[1] == g && p[2] == b;
        }
    return n;
}

}  // namespace

TEST(ExportShader, ProgramsDrawTheStudentsShaderAsRenderDoes) {
    for (const char* tool : {"Xvfb", "xdotool", "import"})
        ASSERT_TRUE(have(tool)) << tool << " is needed (Debian: xvfb, xdotool, imagemagick)";
    const std::string dir = temp_dir() + "/export-shader";
    std::filesystem::create_directories(dir);
    const std::vector<Job> list = jobs();
    std::string script = "set -u\ncd " + dir + "\n";
    for (size_t i = 0; i < list.size(); ++i) {
        const Job& j = list[i];
        SCOPED_TRACE(j.name);
        const std::string p = "prog" + std::to_string(i), base = dir + "/" + p;
        ExportOptions eo;
        eo.format = j.format;
        eo.width = j.width;
        eo.height = j.height;
        eo.window_title = "gltutor shader export test " + std::to_string(i);
        const std::string code = export_code(j.scene, eo);
        // The program compiles the bounded text, which says why in a comment.
        EXPECT_NE(code.find("gltutor_loop()"), std::string::npos);
        EXPECT_NE(code.find("cannot hang your machine"), std::string::npos);
        EXPECT_NE(code.find("make_student_program()"), std::string::npos);
        write_text(base + ".c", code);
        const RunResult cc = run(compile_command(j.format, base));
        ASSERT_EQ(cc.status, 0) << j.name << ": the program does not compile:\n" << cc.err;
        EXPECT_TRUE(cc.err.empty()) << cc.err;
        write_text(base + ".json", scene_to_json(j.scene));
        ASSERT_EQ(scene_from_json(scene_to_json(j.scene), base + ".json", j.scene.tutor), j.scene);
        const RunResult ref =
            run("env -u DISPLAY " + gltutor() + " render --state " + base + ".json --size " + std::to_string(j.width) +
                "x" + std::to_string(j.height) + (j.format == ExportFormat::Gl33 ? " --pipeline gl33" : "") +
                " --out " + base + "-ref.png");
        ASSERT_EQ(ref.status, 0) << ref.err;
        script += run_and_grab_script(p, eo.window_title);
    }
    write_text(dir + "/run.sh", script);
    const XServer xserver;
    ASSERT_TRUE(xserver.ok()) << "Xvfb did not start";
    const RunResult x = run("DISPLAY=" + xserver.display() + " sh " + dir + "/run.sh");
    EXPECT_EQ(x.status, 0) << x.err;

    int worst = 0;
    for (size_t i = 0; i < list.size(); ++i) {
        const Job& j = list[i];
        SCOPED_TRACE(j.name);
        const std::string base = dir + "/prog" + std::to_string(i);
        ASSERT_TRUE(std::filesystem::exists(base + "-grab.png")) << "no grab of " << j.name << "\n" << x.err;
        const Image window = read_png(base + "-grab.png"), ref = read_png(base + "-ref.png");
        const PixelDiff d = compare_images(ref, window, 3);  // a window has no alpha
        ASSERT_TRUE(d.same_size) << window.width << "x" << window.height;
        // The GLUT programs make gltutor's very calls: identical. The OpenGL 3.3 ones are held to
        // the bar of every gl33 export (at most 1/255 anywhere): the emulator's own draws (the
        // wireframe) come from its specialised variants in gltutor render, from the whole
        // program in the export.
        EXPECT_LE(d.max, j.format == ExportFormat::Glut ? 0 : 1) << j.name << ": " << d.pixels << " pixels differ, by up to " << d.max << "/255 (" << base
                            << ".c)";
        // The model is there (not only the clear colour), and the endless loop's pixels are cut.
        const uint8_t* clear = window.at(0, 0);
        EXPECT_GT(window.width * window.height - count_colour(window, clear[0], clear[1], clear[2]), 500);
        const int magenta = count_colour(window, 255, 0, 255);
        if (j.name.starts_with("for (;;)"))
            EXPECT_GT(magenta, 1000) << "the loop was not cut where render cuts it";
        else
            EXPECT_EQ(magenta, 0);
        std::cout << "[ shader export ] " << j.name << ", " << export_format_name(j.format) << " " << j.width << "x"
                  << j.height << ": " << d.pixels << " pixels differ from gltutor render, by up to " << d.max
                  << "/255\n";
        worst = std::max(worst, d.max);
    }
    RecordProperty("max_difference", worst);
}

// A shader that passes gltutor's checks but not the compiler's: the exported program prints
// the compiler's log (the student's line, bound_loops moved none) and exits with status 1.
TEST(ExportShader, AShaderThatDoesNotCompilePrintsTheLogAndExits1) {
    for (const char* tool : {"Xvfb"}) ASSERT_TRUE(have(tool)) << tool << " is needed";
    const std::string dir = temp_dir() + "/export-shader-log";
    std::filesystem::create_directories(dir);
    Scene lecture = default_scene(Tutor::LightMaterial);
    lecture.shader = shader_start(ShaderStart::LecturePhong);
    lecture.shader.fragment = "// mine\nvoid main()\n{\n    gl_FragColor = undeclared_colour;\n}\n";
    Scene modern = default_scene(Tutor::LightMaterial);
    modern.shader = shader_start(ShaderStart::ShaderVersion);
    modern.shader.fragment = "#version 330 core\nout vec4 c;\nvoid main()\n{\n    c = undeclared_colour;\n}\n";
    std::string script = "cd " + dir + "\n";
    const std::pair<ExportFormat, const Scene*> progs[] = {{ExportFormat::Glut, &lecture}, {ExportFormat::Gl33, &modern}};
    for (size_t i = 0; i < 2; ++i) {
        ExportOptions eo;
        eo.format = progs[i].first;
        const std::string base = dir + "/bad" + std::to_string(i);
        write_text(base + ".c", export_code(*progs[i].second, eo));
        const RunResult cc = run(compile_command(eo.format, base));
        ASSERT_EQ(cc.status, 0) << cc.err;
        script += "timeout 60 ./bad" + std::to_string(i) + " > bad" + std::to_string(i) + ".out 2> bad" +
                  std::to_string(i) + ".err; echo $? > bad" + std::to_string(i) + ".status\n";
    }
    write_text(dir + "/run.sh", script);
    const XServer xserver;
    ASSERT_TRUE(xserver.ok()) << "Xvfb did not start";
    const RunResult x = run("DISPLAY=" + xserver.display() + " sh " + dir + "/run.sh");
    EXPECT_EQ(x.status, 0) << x.err;
    for (size_t i = 0; i < 2; ++i) {
        SCOPED_TRACE(export_format_name(progs[i].first));
        const std::string base = dir + "/bad" + std::to_string(i);
        EXPECT_EQ(slurp(base + ".status"), "1\n");
        const std::string err = slurp(base + ".err");
        EXPECT_NE(err.find("your fragment shader does not compile:\n"), std::string::npos) << err;
        // Mesa's "0:4(20): error: `undeclared_colour' undeclared": the student's own line 4 (glut),
        // line 5 (gl33).
        EXPECT_NE(err.find(i == 0 ? "0:4(" : "0:5("), std::string::npos) << err;
        EXPECT_NE(err.find("undeclared_colour"), std::string::npos) << err;
    }
}

// What gltutor refuses to hand a compiler it refuses to export: one line naming the field and
// the line, exit status 2 from the command line, and no file written.
TEST(ExportShader, AShaderThatFailsItsChecksIsOneErrorAndNoFile) {
    const std::string ext = "// mine\nvarying vec3 n;\n#extension GL_ARB_gpu_shader5 : enable\nvoid main() {}\n";
    for (const ExportFormat f : {ExportFormat::Glut, ExportFormat::Gl33}) {
        for (const ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment}) {
            Scene s = default_scene(Tutor::LightMaterial);
            s.shader = shader_start(f == ExportFormat::Glut ? ShaderStart::LecturePhong : ShaderStart::ShaderVersion);
            (stage == ShaderStage::Vertex ? s.shader.vertex : s.shader.fragment) = ext;
            ExportOptions eo;
            eo.format = f;
            try {
                (void)export_code(s, eo);
                ADD_FAILURE() << "exported a shader with #extension";
            } catch (const std::runtime_error& e) {
                const std::string what = e.what();
                EXPECT_EQ(what, std::string("field shader.") + stage_name(stage) +
                                    ": line 3: #extension is not allowed: gltutor's dialects need none");
            }
        }
    }
    // The lecture's dialect in an OpenGL 3.3 core program, a 3.30 one in a GLUT program.
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.shader = shader_start(ShaderStart::LecturePhong);
        ExportOptions eo;
        eo.format = ExportFormat::Gl33;
        EXPECT_THROW((void)export_code(s, eo), std::runtime_error);
        s.shader = shader_start(ShaderStart::ShaderVersion);
        eo.format = ExportFormat::Glut;
        EXPECT_THROW((void)export_code(s, eo), std::runtime_error);
    }

    // On the command line: a state file, a shader file, and the dialect the format cannot take.
    const std::string dir = temp_dir() + "/export-shader-bad";
    std::filesystem::create_directories(dir);
    Scene s = default_scene(Tutor::LightMaterial);
    s.shader = shader_start(ShaderStart::LecturePhong);
    write_text(dir + "/lecture.json", scene_to_json(s));
    nlohmann::json state = nlohmann::json::parse(scene_to_json(s));
    state["shader"]["fragment"] = ext;
    write_text(dir + "/bad.json", state.dump(2));
    write_text(dir + "/bad.frag", ext);
    struct Case {
        std::string args, says;
    };
    const Case cases[] = {
        {"--format glut --state " + dir + "/bad.json", "field shader.fragment: line 3: #extension is not allowed"},
        {"--format gl33 --state " + dir + "/bad.json", "field shader.fragment: line 3: #extension is not allowed"},
        {"--format glut --fragment-shader " + dir + "/bad.frag", dir + "/bad.frag:3: #extension is not allowed"},
        {"--format gl33 --state " + dir + "/lecture.json",
         "field shader: the lecture's dialect needs the compatibility profile: export --format glut"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const std::string out = dir + "/out.c";
        const RunResult r = run(gltutor() + " export " + c.args + " --out " + out);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind("gltutor: error: ", 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
}

// The snippet's glUseProgram(student_program) says what student_program is, with the sources
// in a comment that nothing in them can break: it pastes unchanged into a homework file that
// builds with -Werror.
TEST(ExportShader, TheSnippetSaysWhatStudentProgramIs) {
    Scene s = *load_lesson("lecture11").steps[20].target;
    // Text that could end or nest a comment, a trigraph and a tab, in the student's comments.
    s.shader.fragment = "/* mine */ // a */ b /* c ?" "?/\n\t// tab\n" + s.shader.fragment;
    const std::string snippet = export_snippet(s);
    EXPECT_NE(snippet.find("/* student_program is the GL program built from this state's shader"), std::string::npos)
        << snippet;
    EXPECT_NE(snippet.find(" * Fragment shader:\n"), std::string::npos);
    EXPECT_NE(snippet.find(" *         vec3 mirrored = reflect(-to_light, n);\n"), std::string::npos) << snippet;
    EXPECT_NE(snippet.find(" *     / * mine * / // a * / b / * c ? ?/\n"), std::string::npos) << snippet;
    EXPECT_NE(snippet.find("glUseProgram(student_program);"), std::string::npos);
    const std::string dir = temp_dir() + "/export-shader-homework";
    std::filesystem::create_directories(dir);
    const std::string hw = "/* homework.c */\n#define GL_GLEXT_PROTOTYPES 1\n#include <GL/glut.h>\n\n"
                           "static GLuint student_program; /* built from my shaders */\n\n"
                           "static void draw_model(void)\n{\n    glutSolidTeapot(0.5);\n}\n\n"
                           "static void display(void)\n{\n" + snippet + "    glutSwapBuffers();\n}\n\n"
                           "int main(int argc, char **argv)\n{\n"
                           "    glutInit(&argc, argv);\n"
                           "    glutCreateWindow(\"homework\");\n"
                           "    glutDisplayFunc(display);\n"
                           "    glutMainLoop();\n"
                           "    return 0;\n}\n";
    write_text(dir + "/homework.c", hw);
    const RunResult cc = run(student_compile(dir + "/homework.c", dir + "/homework"));
    EXPECT_EQ(cc.status, 0) << cc.err << "\n" << hw;
    EXPECT_TRUE(cc.err.empty()) << cc.err;
}
