// test_export_glut.cpp: the exported GLUT programs as a student meets them. Each compiles with
// `cc -std=c99 -Wall -Wextra -Werror prog.c -lglut -lGLU -lGL -lm`, runs in a GLX window
// under Xvfb (one server of this test's own for all of them), and its window, grabbed with ImageMagick's import,
// must show the pixels of `gltutor render` of the same state and size (OSMesa): the same GL
// calls on the same Mesa, so at most 1/255 apart anywhere, and in practice identical.
// Also: glu_exact.c (the snippet harness's gluLookAt / gluPerspective) is the real libGLU,
// matrix for matrix, and snippets paste unchanged into a homework file that builds.
#include <gtest/gtest.h>

#include <chrono>

#include "core/code/export.h"
#include "core/state/state_json.h"
#include "export_test_util.h"
#include "test_helpers.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;

namespace {

bool have(const std::string& tool) { return run("command -v " + tool).status == 0; }

std::vector<NamedScene> glut_scenes() {
    std::vector<NamedScene> out;
    out.push_back({"lightmaterial default (glutSolidTorus)", default_scene(Tutor::LightMaterial), 512, 512});
    out.push_back({"lightposition default (teapot arrays)", default_scene(Tutor::LightPosition), 512, 512});
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.model.name = "soccerball";
        s.rotation = {20, 30, 0};
        out.push_back({"soccerball in its own materials", s, 400, 300});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model.name = "al";
        s.rotation = {0, -35, 0};
        s.front = *find_preset("Polished Gold");
        out.push_back({"al in the panel's material", s, 300, 400});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"plane", 16};
        s.shade_model = ShadeModel::Flat;
        s.lights[0].position = {0, 0, 1.5f, 1};
        s.lights[0].spot_direction = {0.2f, 0.1f, -1};
        s.lights[0].spot_cutoff = 30;
        s.lights[0].spot_exponent = 10;
        out.push_back({"flat spotlight on a plane", s, 256, 256});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"torus", 7};
        s.camera.eye = {1.3f, 0.7f, 2.9f};
        s.camera.center = {0.1f, -0.2f, 0.05f};
        s.camera.up = {0.1f, 1, 0.2f};
        s.camera.fovy = 47.3f;
        s.rotation = {17, 33, -12};
        s.polygon_mode = PolygonMode::FillAndLine;
        out.push_back({"coarse torus, wireframe on top, off-axis camera", s, 333, 250});
    }
    std::mt19937 rng(314);
    for (int i = 0; i < 4; ++i) {
        Scene s = random_scene(rng, true);
        if (i == 0) s.shading = Shading::Phong;
        if (i == 1) s.shading = Shading::Split;
        if (i == 2) s.polygon_mode = PolygonMode::Line;
        out.push_back({"random " + std::to_string(i), s, 240 + 40 * i, 300 - 30 * i});
    }
    return out;
}

}  // namespace

TEST(ExportGlut, ProgramsCompileRunAndShowTheTutorsPixels) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    for (const char* tool : {"Xvfb", "xdotool", "import"})
        ASSERT_TRUE(have(tool)) << tool << " is needed (Debian: xvfb, xdotool, imagemagick)";
    const std::string dir = temp_dir() + "/glut";
    std::filesystem::create_directories(dir);
    const std::vector<NamedScene> scenes = glut_scenes();

    // Export, compile as the student would, and render the reference with `gltutor render`.
    std::string script = "set -u\ncd " + dir + "\n";
    for (size_t i = 0; i < scenes.size(); ++i) {
        const NamedScene& n = scenes[i];
        const std::string base = dir + "/prog" + std::to_string(i);
        ExportOptions eo;
        eo.format = ExportFormat::Glut;
        eo.width = n.width;
        eo.height = n.height;
        eo.window_title = "gltutor export test " + std::to_string(i);
        write_text(base + ".c", export_glut_program(n.scene, load_model(n.scene.model), eo));
        const RunResult cc = run(student_compile(base + ".c", base));
        ASSERT_EQ(cc.status, 0) << n.name << ": the program does not compile:\n" << cc.err;
        EXPECT_TRUE(cc.err.empty()) << cc.err;
        write_text(base + ".json", scene_to_json(n.scene));
        // `gltutor render` must see this very state, or a difference would be the JSON's.
        ASSERT_EQ(scene_from_json(scene_to_json(n.scene), base + ".json", n.scene.tutor), n.scene);
        const RunResult ref = run("env -u DISPLAY " + gltutor() + " render --state " + base + ".json --size " +
                                  std::to_string(n.width) + "x" + std::to_string(n.height) + " --out " + base + "-ref.png");
        ASSERT_EQ(ref.status, 0) << ref.err;
        script += run_and_grab_script("prog" + std::to_string(i), eo.window_title);
    }
    // glu_exact.c against the real libGLU, in the same server.
    const std::string harness = std::string(GLTUTOR_SOURCE_DIR) + "/tests/harness";
    const RunResult gc = run(c_compiler() + " -std=c99 -Wall -Wextra -Werror -D'GLU_EXACT_NAME(n)=exact_##n' -o " + dir +
                             "/glu_check " + harness + "/glu_check.c " + harness + "/glu_exact.c -lglut -lGLU -lGL -lm");
    ASSERT_EQ(gc.status, 0) << gc.err;
    script += "./glu_check > glu_check.out 2>&1; echo $? >> glu_check.out\n";
    write_text(dir + "/run.sh", script);

    const auto t_x = clock::now();
    const XServer xserver;  // -displayfd: a display of its own, whatever else runs in parallel
    ASSERT_TRUE(xserver.ok()) << "Xvfb did not start";
    const RunResult x = run("DISPLAY=" + xserver.display() + " sh " + dir + "/run.sh");
    EXPECT_EQ(x.status, 0) << x.err;
    const auto t_cmp = clock::now();

    const std::string gcheck = slurp(dir + "/glu_check.out");
    EXPECT_NE(gcheck.find("matrices identical\n0\n"), std::string::npos) << gcheck;

    int worst = 0;
    long differing = 0;
    for (size_t i = 0; i < scenes.size(); ++i) {
        const NamedScene& n = scenes[i];
        SCOPED_TRACE(n.name);
        const std::string base = dir + "/prog" + std::to_string(i);
        ASSERT_TRUE(std::filesystem::exists(base + "-grab.png")) << "no grab of " << n.name << "\n" << x.err;
        const Image window = read_png(base + "-grab.png");
        const Image ref = read_png(base + "-ref.png");
        const PixelDiff d = compare_images(ref, window, 3);  // a window has no alpha
        ASSERT_TRUE(d.same_size) << window.width << "x" << window.height;
        EXPECT_LE(d.max, 1) << n.name << ": " << d.pixels << " pixels differ, by up to " << d.max << "/255 ("
                            << base << ".c)";
        worst = std::max(worst, d.max);
        differing += d.pixels;
    }
    const auto ms = [](auto a, auto b) { return std::chrono::duration_cast<std::chrono::milliseconds>(b - a).count(); };
    std::cout << "[ glut ] " << scenes.size() << " programs compiled and rendered in " << ms(t0, t_x)
              << " ms, run and grabbed under Xvfb in " << ms(t_x, t_cmp) << " ms; largest difference from "
              << "gltutor render " << worst << "/255, " << differing << " pixels differ in all\n";
    RecordProperty("max_difference", worst);
}

// The snippet is the body of a display function: pasted unchanged into a homework file with
// its own draw_model(), the file builds with the student's command and -Werror.
TEST(ExportGlut, SnippetPastesIntoAHomeworkFileUnchanged) {
    const std::string dir = temp_dir() + "/homework";
    std::filesystem::create_directories(dir);
    std::mt19937 rng(11);
    std::vector<Scene> states = {default_scene(Tutor::LightMaterial), default_scene(Tutor::LightPosition)};
    for (int i = 0; i < 3; ++i) states.push_back(random_scene(rng, false));
    Scene phong = default_scene(Tutor::LightMaterial);
    phong.shading = Shading::Phong;
    states.push_back(phong);
    for (size_t i = 0; i < states.size(); ++i) {
        const std::string snippet = export_snippet(states[i]);
        const bool needs_program = snippet.find("phong_program") != std::string::npos;
        std::string hw = "/* homework.c: my lighting assignment */\n";
        if (needs_program) hw += "#define GL_GLEXT_PROTOTYPES 1\n";
        hw += "#include <GL/glut.h>\n\n";
        if (needs_program) hw += "static GLuint phong_program; /* built from gltutor's shaders */\n\n";
        hw += "static void draw_model(void)\n{\n    glutSolidTeapot(0.5);\n}\n\n"
              "static void display(void)\n{\n" + snippet + "    glutSwapBuffers();\n}\n\n"
              "int main(int argc, char **argv)\n{\n"
              "    glutInit(&argc, argv);\n"
              "    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH | GLUT_DOUBLE);\n"
              "    glutCreateWindow(\"homework\");\n"
              "    glutDisplayFunc(display);\n"
              "    glutMainLoop();\n"
              "    return 0;\n}\n";
        const std::string base = dir + "/homework" + std::to_string(i);
        write_text(base + ".c", hw);
        const RunResult cc = run(student_compile(base + ".c", base));
        EXPECT_EQ(cc.status, 0) << "state " << i << ":\n" << cc.err << "\n" << hw;
        EXPECT_TRUE(cc.err.empty()) << cc.err;
    }
}
