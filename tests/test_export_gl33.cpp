// test_export_gl33.cpp: the exported OpenGL 3.3 core programs as a student meets them. Each
// compiles with `cc -std=c99 -Wall -Wextra -Werror prog.c -lglfw -lGL -lm`, runs in a window
// with a 3.3 core context under Xvfb (one server of this test's own), and its window must show
// the pixels of `gltutor render` of the same state and size, which fixed function draws: at
// most 1/255 apart anywhere.
#include <gtest/gtest.h>

#include "core/code/export.h"
#include "core/state/state_json.h"
#include "export_test_util.h"
#include "test_helpers.h"
#include "x_server.h"

using namespace gt;
using namespace gt::test;

namespace {

std::vector<NamedScene> gl33_scenes() {
    std::vector<NamedScene> out;
    out.push_back({"lightmaterial default", default_scene(Tutor::LightMaterial), 320, 320});
    out.push_back({"lightposition default (teapot)", default_scene(Tutor::LightPosition), 320, 320});
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.model.name = "soccerball";
        s.rotation = {20, 30, 0};
        out.push_back({"soccerball in its own materials", s, 300, 240});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.light_space = LightSpace::Object;
        s.rotation = {25, 60, -10};
        s.lights[0].position = {1.5f, 0.5f, 1, 1};
        out.push_back({"object light space", s, 256, 200});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.shading = Shading::Split;
        s.model = {"sphere", 10};
        out.push_back({"split: Gouraud | Phong", s, 300, 200});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.shade_model = ShadeModel::Flat;
        s.polygon_mode = PolygonMode::FillAndLine;
        s.model = {"torus", 9};
        s.rotation = {30, 10, 0};
        out.push_back({"flat, wireframe overlay", s, 280, 210});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        for (int i = 0; i < kMaxLights; ++i) {
            Light& l = s.lights[static_cast<size_t>(i)];
            l.enabled = true;
            const float a = 0.785f * static_cast<float>(i);
            l.position = {2 * std::cos(a), 2 * std::sin(a), 1.5f, i % 3 == 0 ? 0.0f : 1.0f};
            l.diffuse = {0.15f + 0.1f * (i % 3), 0.12f * (i % 4), 0.3f - 0.03f * i, 1};
            l.specular = {0.2f, 0.2f, 0.2f, 1};
            l.linear_attenuation = 0.05f * i;
        }
        s.front.shininess = 40;
        out.push_back({"8 lights", s, 256, 256});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"plane", 16};
        s.lights[0].position = {0, 0, 1.5f, 1};
        s.lights[0].spot_direction = {0.2f, 0.1f, -1};
        s.lights[0].spot_cutoff = 30;
        s.lights[0].spot_exponent = 10;
        out.push_back({"spotlight", s, 240, 240});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"cylinder", 12};  // open ends: the inside shows the back faces
        s.light_model.two_side = true;
        s.light_model.local_viewer = true;
        s.back = *find_preset("Ruby");
        s.rotation = {70, 0, 20};
        out.push_back({"two-sided, local viewer", s, 260, 260});
    }
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.light_space = LightSpace::Eye;
        s.model_scale = {1.3f, 0.7f, 1};
        s.normalize = false;
        out.push_back({"eye light space, scale without GL_NORMALIZE", s, 300, 220});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.shading = Shading::Phong;
        s.front.shininess = 0;
        s.lights[0].linear_attenuation = 0.2f;
        out.push_back({"Phong, shininess 0, attenuated", s, 220, 220});
    }
    std::mt19937 rng(3303);
    for (int i = 0; i < 3; ++i) out.push_back({"random " + std::to_string(i), random_scene(rng, true), 200 + 30 * i, 240 - 20 * i});
    return out;
}

bool have(const std::string& tool) { return run("command -v " + tool).status == 0; }

}  // namespace

TEST(ExportGl33, ProgramsCompileRunAndShowTheTutorsPixels) {
    for (const char* tool : {"Xvfb", "xdotool", "import"})
        ASSERT_TRUE(have(tool)) << tool << " is needed (Debian: xvfb, xdotool, imagemagick)";
    const std::string dir = temp_dir() + "/gl33";
    std::filesystem::create_directories(dir);
    const std::vector<NamedScene> scenes = gl33_scenes();
    std::string script = "set -u\ncd " + dir + "\n";
    for (size_t i = 0; i < scenes.size(); ++i) {
        const NamedScene& n = scenes[i];
        const std::string p = "prog" + std::to_string(i), base = dir + "/" + p;
        ExportOptions eo;
        eo.format = ExportFormat::Gl33;
        eo.width = n.width;
        eo.height = n.height;
        eo.window_title = "gltutor gl33 export test " + std::to_string(i);
        write_text(base + ".c", export_code(n.scene, eo));
        const RunResult cc = run(c_compiler() + " -std=c99 -Wall -Wextra -Werror " + base + ".c -lglfw -lGL -lm -o " + base);
        ASSERT_EQ(cc.status, 0) << n.name << ": the program does not compile:\n" << cc.err;
        EXPECT_TRUE(cc.err.empty()) << cc.err;
        write_text(base + ".json", scene_to_json(n.scene));
        ASSERT_EQ(scene_from_json(scene_to_json(n.scene), base + ".json", n.scene.tutor), n.scene);
        const RunResult ref = run("env -u DISPLAY " + gltutor() + " render --state " + base + ".json --size " +
                                  std::to_string(n.width) + "x" + std::to_string(n.height) + " --out " + base + "-ref.png");
        ASSERT_EQ(ref.status, 0) << ref.err;
        script += run_and_grab_script(p, eo.window_title);
    }
    write_text(dir + "/run.sh", script);
    const XServer xserver;
    ASSERT_TRUE(xserver.ok()) << "Xvfb did not start";
    const RunResult x = run("DISPLAY=" + xserver.display() + " sh " + dir + "/run.sh");
    EXPECT_EQ(x.status, 0) << x.err;

    int worst = 0;
    long differing = 0, pixels = 0;
    for (size_t i = 0; i < scenes.size(); ++i) {
        const NamedScene& n = scenes[i];
        SCOPED_TRACE(n.name);
        const std::string base = dir + "/prog" + std::to_string(i);
        ASSERT_TRUE(std::filesystem::exists(base + "-grab.png")) << "no grab of " << n.name << "\n" << x.err;
        const PixelDiff d = compare_images(read_png(base + "-ref.png"), read_png(base + "-grab.png"), 3);
        ASSERT_TRUE(d.same_size);
        EXPECT_LE(d.max, 1) << n.name << ": " << d.pixels << " pixels differ, by up to " << d.max << "/255 (" << base
                            << ".c)";
        std::cout << "[ gl33 ] " << n.name << ", " << n.width << "x" << n.height << ": worst " << d.max << "/255, "
                  << d.pixels << " pixels differ\n";
        worst = std::max(worst, d.max);
        differing += d.pixels;
        pixels += static_cast<long>(n.width) * n.height;
    }
    std::cout << "[ gl33 ] " << scenes.size() << " OpenGL 3.3 core programs built with -Werror and run: largest "
              << "difference from gltutor render (fixed function) " << worst << "/255, " << differing << " of "
              << pixels << " pixels differ\n";
}

// The uniform-setting code names what it replaces, line by line, and spells out the eye-space
// transform of a light's position.
TEST(ExportGl33, EachFixedFunctionCallIsShownAboveItsReplacement) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.lights[0].spot_cutoff = 40;
    ExportOptions eo;
    eo.format = ExportFormat::Gl33;
    const std::string code = export_code(s, eo);
    for (const char* pair : {
             "    /* glLightfv(GL_LIGHT0, GL_POSITION, light_pos): GL keeps the point in eye space, modelview * "
             "light_pos */\n    glUniform4fv(u_light_pos[0], 1, eye_point(modelview, light_pos));\n",
             "    /* glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_direction): GL keeps the direction in eye space, "
             "modelview's 3x3 * spot_direction */\n    glUniform3fv(u_light_spot_direction[0], 1, "
             "eye_direction(modelview, spot_direction));\n",
             "    /* glMaterialfv(GL_FRONT, GL_DIFFUSE, material_Kd); */\n    glUniform4fv(u_material_Kd[0], 1, "
             "material_Kd);\n",
             "    /* glEnable(GL_LIGHT0); */\n    glUniform1i(u_light_enabled[0], GL_TRUE);\n",
             "    /* draw_model(); */\n    draw_model(projection, modelview);\n",
         })
        EXPECT_NE(code.find(pair), std::string::npos) << pair << "\n---\n" << code.substr(0, 6000);
    // In display(), no fixed-function call is left outside a comment.
    const size_t from = code.find("static void display(void)");
    ASSERT_NE(from, std::string::npos);
    const std::string body = code.substr(from, code.find("\n}\n", from) - from);
    for (const char* ff : {"glLightfv(", "glMaterialfv(", "glMatrixMode(", "gluLookAt(", "glShadeModel("}) {
        int seen = 0;
        for (size_t at = body.find(ff); at != std::string::npos; at = body.find(ff, at + 1), ++seen) {
            const size_t line = body.rfind('\n', at) + 1;
            EXPECT_EQ(body.compare(body.find_first_not_of(' ', line), 2, "/*"), 0)
                << ff << " outside a comment: " << body.substr(line, body.find('\n', at) - line);
        }
        EXPECT_GT(seen, 0) << ff << " is not shown at all";
    }
}
