// test_web.cpp: the web page (scripts/web.sh's build-web/) in Debian's headless Chromium,
// driven by tests/web/page_test.mjs, against the desktop's own answers: its screen view beside
// `gltutor render` of the same state (students' shaders among them, one whose loop never ends),
// a student's broken shader's errors at the desktop's lines, a lost WebGL context, a drag on a
// number, and Ctrl+C beside `gltutor export`; a lesson's exercise scored, checked and solved on
// the page beside `gltutor grade`.
//
// Skipped, with the reason, where the page is not built or Chromium or the driver's puppeteer-core
// is not installed; scripts/test.sh (CI) builds and installs all three.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "core/image/image.h"
#include "core/lessons/answers.h"
#include "core/lessons/lesson.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/shader/shader_starts.h"
#include "core/state/params.h"
#include "core/state/state_json.h"
#include "export_test_util.h"
#include "web_page.h"

using namespace gt;
using namespace gt::test;
using nlohmann::json;

namespace {

struct Named {
    std::string name;
    Scene scene;
};

// A fragment shader whose loop never ends: bound_loops cuts it, and paints the pixel magenta.
const char* kForeverFragment = "varying vec3 eye_normal;\nvoid main()\n{\n    for (;;) {}\n"
                               "    gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0);\n}\n";

// Broken shaders (the lecture's Phong with one stage changed) whose errors the page must put at
// the desktop's lines.
std::vector<std::pair<std::string, StudentShader>> broken_shaders() {
    const StudentShader lecture = shader_start(ShaderStart::LecturePhong);
    std::vector<std::pair<std::string, StudentShader>> out;
    out.push_back({"undeclared", {lecture.vertex, "varying vec3 eye_point;\nvarying vec3 eye_normal;\nvoid main()\n"
                                                  "{\n    gl_FragColor = vec4(undeclared_colour, 1.0);\n}\n"}});
    out.push_back({"type_after_version_120",
                   {lecture.vertex, "// a comment first\n#version 120\nvarying vec3 eye_normal;\nvoid main() {\n"
                                    "    vec4 c = gl_FrontLightProduct[0].diffuse;\n    vec3 wrong = c;\n"
                                    "    gl_FragColor = c;\n}\n"}});
    out.push_back({"in_a_loop", {lecture.vertex, "varying vec3 eye_normal;\nvoid main() {\n    vec4 c = vec4(0.0);\n"
                                                 "    for (int i = 0; i < 2; ++i) {\n        c += gl_LightSource[i].diffuse;\n"
                                                 "        c += not_a_function(i);\n    }\n    gl_FragColor = c;\n}\n"}});
    out.push_back({"vertex_stage", {"varying vec3 eye_point;\nvarying vec3 eye_normal;\n\nvoid main()\n{\n"
                                    "    eye_point = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
                                    "    eye_normal = normalize(gl_NormalMatrix * normal_typo);\n"
                                    "    gl_Position = ftransform();\n}\n",
                                    lecture.fragment}});
    return out;
}

long magenta_pixels(const Image& im) {
    long n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) n += im.at(x, y)[0] >= 254 && im.at(x, y)[1] <= 1 && im.at(x, y)[2] >= 254;
    return n;
}

// The states the page is held to: both tutors' defaults and the classic models, a spotlight,
// two-sided lighting, flat shading, 8 lights, and the rest of what the lighting pages reach.
std::vector<Named> web_scenes() {
    std::vector<Named> out;
    out.push_back({"lightmaterial_default", default_scene(Tutor::LightMaterial)});
    out.push_back({"lightposition_default", default_scene(Tutor::LightPosition)});
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.lights[0].spot_cutoff = 12.5f;
        s.lights[0].spot_exponent = 4;
        s.lights[0].position = {0.3f, 1.2f, 1.6f, 1};
        s.lights[0].spot_direction = {-0.2f, -0.6f, -1};
        out.push_back({"spotlight", s});
    }
    const Scene four = four_lights_scene();
    {
        Scene s = four;
        s.light_model.two_side = true;
        s.light_model.local_viewer = true;
        s.back = *find_preset("Ruby");
        s.model = {"teapot", 10};  // its open spout shows back faces
        s.rotation = {35, -20, 10};
        out.push_back({"two_sided_local_viewer", s});
    }
    {
        Scene s = four;
        s.shade_model = ShadeModel::Flat;
        s.light_space = LightSpace::Eye;
        out.push_back({"flat_eye_space", s});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        for (int i = 0; i < kMaxLights; ++i) {
            Light& l = s.lights[static_cast<size_t>(i)];
            l.enabled = true;
            const float a = 0.785f * static_cast<float>(i);
            l.position = {2 * std::cos(a), 2 * std::sin(a), 1.5f, 1};
            l.diffuse = {0.15f + 0.1f * static_cast<float>(i % 3), 0.12f, 0.3f - 0.03f * static_cast<float>(i), 1};
            l.specular = {0.2f, 0.2f, 0.2f, 1};
        }
        out.push_back({"eight_lights", s});
    }
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.model.name = "soccerball";
        out.push_back({"soccerball_own_materials", s});
        s.model.name = "al";
        out.push_back({"al", s});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.shading = Shading::Phong;
        s.front = *find_preset("Gold");
        out.push_back({"phong_gold", s});
        s.shading = Shading::Split;
        out.push_back({"split_gouraud_phong", s});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.light_space = LightSpace::Object;
        s.rotation = {0, 60, 0};
        s.front.shininess = 0;
        s.lights[0].position = {1, 1, 2, 1};
        s.lights[0].quadratic_attenuation = 0.2f;
        out.push_back({"object_space_attenuation_shininess_0", s});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.polygon_mode = PolygonMode::FillAndLine;
        s.shade_model = ShadeModel::Flat;
        out.push_back({"flat_wireframe_overlay", s});
    }
    // Students' shaders, drawn by the emulator's translation of the lecture's dialect: the
    // lecture's Phong, lecture11's two lights in a loop, and a loop that never ends (cut by the
    // loop bound: magenta), with states after it that the page must still open and draw.
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"teapot", 12};
        s.rotation = {15, -25, 0};
        s.lights[0].position = {1, 1.5f, 3, 1};
        s.front.specular = {1, 1, 1, 1};
        s.front.shininess = 20;
        s.shader = shader_start(ShaderStart::LecturePhong);
        out.push_back({"shader_lecture_phong", s});
        s.shader.fragment = kForeverFragment;
        out.push_back({"shader_for_ever", s});
        out.push_back({"shader_lecture11_two_lights", *load_lesson("lecture11").steps.at(22).target});
        // Gouraud in the lecture's dialect: gl_FrontColor, gl_Color and gl_FragData.
        s.shader = {"void main()\n{\n"
                    "    vec3 p = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
                    "    vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
                    "    vec3 l = normalize(gl_LightSource[0].position.xyz - p);\n"
                    "    float d = max(dot(n, l), 0.0);\n"
                    "    gl_FrontColor = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient\n"
                    "                  + gl_FrontLightProduct[0].diffuse * d;\n"
                    "    gl_Position = ftransform();\n}\n",
                    "void main()\n{\n    gl_FragData[0] = gl_Color;\n}\n"};
        out.push_back({"shader_gouraud", s});
        // A compatibility context flattens gl_FrontColor too. Facets large enough that the edge
        // mask finds their borders (two rasterisers cover a border's pixels differently).
        s.shade_model = ShadeModel::Flat;
        s.model.tessellation = 5;
        out.push_back({"shader_gouraud_flat", s});
    }
    std::mt19937 rng(1414);
    for (int i = 0; i < 2; ++i) {
        Scene s = random_scene(rng, true);
        if (s.polygon_mode == PolygonMode::Line) s.polygon_mode = PolygonMode::Fill;  // see below
        out.push_back({"random_" + std::to_string(i), s});
    }
    return out;
}

// "03_spotlight": the page opens the states in this order.
std::string file_name(size_t i, const Named& n) { return (i < 10 ? "0" : "") + std::to_string(i) + "_" + n.name; }

struct Diff {
    double mean = 0;    // over every channel of every pixel, in 1/255
    int interior = 0;   // the largest channel difference away from edges
    long edges = 0;     // pixels left out as edges
    long model = 0;     // interior pixels of the model (not the background)
};

// Edge pixels, where two rasterisers may cover pixels differently: in either picture, within a
// pixel of a discontinuity. A pixel is a discontinuity where its 3x3 neighbourhood holds both the
// background (the clear colour) and the model, or where it breaks from the straight line through
// its two neighbours (|2p - left - right| or |2p - up - down| above 4/255): a silhouette, a line,
// a spotlight's rim, the border of two flat facets, however little they differ. Smooth shading
// changes linearly from pixel to pixel and stays in (the table's last column counts it).
std::vector<bool> edge_mask(const Image& im, const uint8_t bg[3]) {
    const int w = im.width, h = im.height;
    auto px = [&](int x, int y) { return im.at(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1)); };
    auto is_bg = [&](const uint8_t* p) { return p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]; };
    std::vector<bool> raw(static_cast<size_t>(w) * h), out(raw.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool some_bg = false, some_model = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) (is_bg(px(x + dx, y + dy)) ? some_bg : some_model) = true;
            bool kink = false;
            for (int k = 0; k < 3; ++k) {
                const int c = 2 * px(x, y)[k];
                kink = kink || std::abs(c - px(x - 1, y)[k] - px(x + 1, y)[k]) > 4 ||
                       std::abs(c - px(x, y - 1)[k] - px(x, y + 1)[k]) > 4;
            }
            raw[static_cast<size_t>(y) * w + x] = (some_bg && some_model) || kink;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int u = std::clamp(x + dx, 0, w - 1), v = std::clamp(y + dy, 0, h - 1);
                    if (raw[static_cast<size_t>(v) * w + u]) out[static_cast<size_t>(y) * w + x] = true;
                }
    return out;
}

Diff compare(const Image& a, const Image& b, const Vec4& clear) {
    Diff d;
    double sum = 0;
    uint8_t bg[3];
    for (int k = 0; k < 3; ++k) bg[k] = static_cast<uint8_t>(std::lround(std::clamp(clear[k], 0.0f, 1.0f) * 255));
    auto is_bg = [&](const uint8_t* p) { return p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]; };
    const std::vector<bool> ea = edge_mask(a, bg), eb = edge_mask(b, bg);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int worst = 0;
            for (int k = 0; k < 3; ++k) {
                const int e = std::abs(int(a.at(x, y)[k]) - int(b.at(x, y)[k]));
                sum += e;
                worst = std::max(worst, e);
            }
            if (ea[static_cast<size_t>(y) * a.width + x] || eb[static_cast<size_t>(y) * a.width + x]) {
                ++d.edges;
            } else {
                d.interior = std::max(d.interior, worst);
                d.model += !is_bg(a.at(x, y));
            }
        }
    d.mean = sum / (3.0 * a.width * a.height);
    return d;
}

long changed_pixels(const Image& a, const Image& b) {
    long n = 0;
    for (int y = 0; y < std::min(a.height, b.height); ++y)
        for (int x = 0; x < std::min(a.width, b.width); ++x)
            for (int k = 0; k < 3; ++k)
                if (std::abs(int(a.at(x, y)[k]) - int(b.at(x, y)[k])) > 8) {
                    ++n;
                    break;
                }
    return n;
}

}  // namespace

// The proof of the page: >= 10 states' screen views beside `gltutor render` (mean <=
// 0.5/255, interior <= 2/255; a student's shader <= 1/255), a drag on a number that changes the
// state and the picture, and Ctrl+C that puts the exact `gltutor export` snippet on the system
// clipboard.
// (A wireframe of GL_LINE alone is left to the emulator's own test, WithoutPolygonMode...: a
// line has no back face, and GL_FLAT takes another vertex.)
TEST(WebPage, ShowsWhatRenderShowsDragsANumberAndCopiesTheExportedCode) {
    const std::string why = missing();
    if (!why.empty()) GTEST_SKIP() << why;
    const std::string work = temp_dir() + "/web_page";
    std::filesystem::remove_all(work);
    std::filesystem::create_directories(work + "/states");
    const std::vector<Named> scenes = web_scenes();
    ASSERT_GE(scenes.size(), 10u);
    for (size_t i = 0; i < scenes.size(); ++i) {
        write_text(work + "/states/" + file_name(i, scenes[i]) + ".json", scene_to_json(scenes[i].scene));
    }
    std::filesystem::create_directories(work + "/shaders");
    for (const auto& [name, sh] : broken_shaders())
        write_text(work + "/shaders/" + name + ".json", json{{"vertex", sh.vertex}, {"fragment", sh.fragment}}.dump());
    const RunResult r = run("cd " + std::string(GLTUTOR_SOURCE_DIR) + "/tests/web && timeout 900 node page_test.mjs " +
                            web_dir() + " " + work + " --no-lesson");
    ASSERT_EQ(r.status, 0) << r.out << r.err << slurp(work + "/page/console.txt");

    std::cout << "[web] state                                 size      mean/255  interior/255  edge px  interior model px\n";
    for (size_t i = 0; i < scenes.size(); ++i) {
        const std::string name = file_name(i, scenes[i]);
        const Image page = read_png(work + "/page/" + name + ".png");
        const json layout = json::parse(slurp(work + "/page/" + name + ".layout.json"));
        const int w = layout["screen"][2], h = layout["screen"][3];
        ASSERT_EQ(page.width, w);
        ASSERT_EQ(page.height, h);
        const std::string ref = work + "/" + name + ".render.png";
        const RunResult rr = run("env -u DISPLAY " + gltutor() + " render --state " + work + "/states/" + name +
                                 ".json --size " + std::to_string(w) + "x" + std::to_string(h) + " --out " + ref);
        ASSERT_EQ(rr.status, 0) << rr.err;
        const Diff d = compare(read_png(ref), page, scenes[i].scene.clear_color);
        std::cout << "[web] " << std::left << std::setw(38) << scenes[i].name << std::setw(10)
                  << (std::to_string(w) + "x" + std::to_string(h)) << std::fixed << std::setprecision(3)
                  << std::setw(10) << d.mean << std::setw(14) << d.interior << std::setw(9) << d.edges << d.model << "\n";
        if (scenes[i].scene.polygon_mode == PolygonMode::Fill) {  // a dense wireframe is all edges
            EXPECT_GT(d.model, 1000) << name << ": the model's interior is compared";
        }
        EXPECT_LE(d.mean, 0.5) << name;
        // A student's shader: in float on both sides, within 1/255 away from edges. But for the
        // borders of flat facets within 4/255 of their neighbour, which the edge mask cannot see
        // (the two rasterisers cover a border's pixels differently: 4/255 at most, where a colour
        // left smooth would differ by tens).
        const bool shader = scenes[i].scene.shader.active(), flat = scenes[i].scene.shade_model == ShadeModel::Flat;
        EXPECT_LE(d.interior, shader ? (flat ? 4 : 1) : 2) << name;
        if (scenes[i].name == "shader_for_ever") {
            EXPECT_GT(magenta_pixels(page), 1000) << name << ": the loop is cut and the pixel painted";
        }
    }

    // A lost WebGL context: a message, then the page starts again from the session, the same
    // state drawn again (the student's program built again), as `gltutor render` draws it.
    {
        const json ctx = json::parse(slurp(work + "/page/context.json"));
        EXPECT_NE(ctx["message"].get<std::string>().find("graphics context was lost"), std::string::npos) << ctx["message"];
        EXPECT_EQ(ctx["after"], ctx["before"]) << "the work came back";
        EXPECT_EQ(ctx["after"]["shader"]["fragment"], shader_start(ShaderStart::LecturePhong).fragment);
        const Image page = read_png(work + "/page/context_restored.png");
        write_text(work + "/context_state.json", ctx["after"].dump());
        const std::string ref = work + "/context.render.png";
        const RunResult rr = run("env -u DISPLAY " + gltutor() + " render --state " + work + "/context_state.json --size " +
                                 std::to_string(page.width) + "x" + std::to_string(page.height) + " --out " + ref);
        ASSERT_EQ(rr.status, 0) << rr.err;
        const Scene restored = scene_from_json(ctx["after"].dump(), "context.json", Tutor::LightMaterial);
        const Diff d = compare(read_png(ref), page, restored.clear_color);
        std::cout << "[web] after the context came back: mean " << d.mean << "/255, interior " << d.interior << "/255\n";
        EXPECT_GT(d.model, 1000);
        EXPECT_LE(d.mean, 0.5);
        EXPECT_LE(d.interior, 1);
    }

    // The same broken shaders through the desktop's renderer (Mesa's compatibility context)
    // and the page's (the translation, on WebGL 2): the same lines, the student's own names.
    {
        OffscreenContext ctx(16, 16);
        Renderer desktop;
        for (const auto& [name, sh] : broken_shaders()) {
            const json page = json::parse(slurp(work + "/page/" + name + ".build.json"));
            const StudentPrograms::Drawn d = desktop.student_program(sh);
            std::set<std::pair<std::string, int>> want, got;
            for (const GlslDiagnostic& g : d.build->diagnostics)
                if (g.message.rfind("warning: ", 0) != 0) want.insert({stage_name(g.stage), g.line});
            for (const json& g : page["diagnostics"]) {
                std::cout << "[web] " << name << ": " << g["stage"].get<std::string>() << " shader, line " << g["line"]
                          << ": " << g["message"].get<std::string>() << "\n";
                EXPECT_EQ(g["message"].get<std::string>().find("gltutor_"), std::string::npos) << g.dump();
                if (g["message"].get<std::string>().rfind("warning: ", 0) != 0)
                    got.insert({g["stage"].get<std::string>(), g["line"].get<int>()});
            }
            EXPECT_FALSE(d.current) << name;
            EXPECT_FALSE(page["built"].get<bool>()) << name;
            EXPECT_EQ(want.size(), 1u) << name;
            EXPECT_EQ(got, want) << name << ": " << page.dump();
        }
        desktop.clear_cache();
    }

    // The drag: 60 pixels to the right on the diffuse red, as on the desktop (Window.Dragging...).
    const json drag = json::parse(slurp(work + "/page/drag.json"));
    EXPECT_EQ(drag["before"], "0.43");
    EXPECT_EQ(drag["after"], "0.73") << drag.dump();
    EXPECT_EQ(drag["undo_depth"], 1) << "the release ends the drag: one undo step";
    EXPECT_NEAR(drag["state"]["material"]["front"]["diffuse"][0].get<float>(), 0.727451f, 0.01f);
    EXPECT_EQ(drag["state"]["material"]["front"]["diffuse"][1].get<float>(), 0.470588f) << "only the dragged number";
    const long changed =
        changed_pixels(read_png(work + "/page/drag_before.png"), read_png(work + "/page/drag_after.png"));
    std::cout << "[web] the drag changed " << changed << " pixels of the screen view\n";
    EXPECT_GT(changed, 2000);
    // Software WebGL (Chromium's SwiftShader here) copies only what each frame changed into
    // the canvas the page shows: after the drag, that canvas is the window the page drew,
    // every pixel of it.
    EXPECT_EQ(drag["present"], "copy");
    for (const char* when : {"drag", "resized"}) {
        const Image shown = read_png(work + "/page/" + when + "_shown.png");
        const Image drawn = read_png(work + "/page/" + when + "_window.png");
        ASSERT_EQ(shown.width, drawn.width) << when;
        ASSERT_EQ(shown.height, drawn.height) << when;
        long differ = 0;
        std::string first;
        for (int y = 0; y < shown.height; ++y)
            for (int x = 0; x < shown.width; ++x)
                if (std::memcmp(shown.at(x, y), drawn.at(x, y), 3) != 0 && differ++ == 0)
                    first = " first at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
        EXPECT_EQ(differ, 0) << when << ": pixels the browser shows that the page did not draw there" << first;
    }
    // Larger than before: drawn to its bottom right corner (the command window's backdrop, as
    // at the first size), where a canvas left at the old size would have nothing.
    const Image resized = read_png(work + "/page/resized_shown.png"), before = read_png(work + "/page/drag_shown.png");
    ASSERT_EQ(resized.width, 1440) << "the page took the new size";
    EXPECT_EQ(std::memcmp(resized.at(resized.width - 2, resized.height - 2), before.at(before.width - 2, before.height - 2), 3), 0);

    // Ctrl+C: the system clipboard holds exactly what `gltutor export` writes for that view.
    const json copied = json::parse(slurp(work + "/page/copied.json"));
    write_text(work + "/copied_state.json", copied["state"].dump());
    const std::string size =
        std::to_string(copied["screen"][2].get<int>()) + "x" + std::to_string(copied["screen"][3].get<int>());
    const RunResult ex = run(gltutor() + " export --format snippet --state " + work + "/copied_state.json --size " +
                             size + " --out " + work + "/export.c");
    ASSERT_EQ(ex.status, 0) << ex.err;
    const std::string clip = slurp(work + "/page/copied.c"), expected = slurp(work + "/export.c");
    EXPECT_GT(std::count(expected.begin(), expected.end(), '\n'), 20);
    EXPECT_EQ(clip, expected);

    // Export, Save PNG and Save session: each after its dialog, as a download of that name.
    const json dl = json::parse(slurp(work + "/page/downloads.json"));
    EXPECT_EQ(dl["F12"], "gltutor-screen-001.png");
    EXPECT_EQ(dl["e"], "lightmaterial-snippet.c");
    EXPECT_EQ(dl["s"], "gltutor-session.json");
    const Image png = read_png(work + "/downloads/gltutor-screen-001.png");
    EXPECT_EQ(png.width, copied["screen"][2].get<int>());
    EXPECT_EQ(slurp(work + "/downloads/lightmaterial-snippet.c"), expected) << "the export is the copied snippet";
    const Session ses = session_from_json(slurp(work + "/downloads/gltutor-session.json"), "the downloaded session");
    EXPECT_NEAR(ses.scenes[0].front.diffuse[0], 0.727451f, 0.01f);

    // Bad input: one clear message in the window, naming the file and line; nothing changes.
    const json bad = json::parse(slurp(work + "/page/bad_input.json"));
    EXPECT_TRUE(bad["bad_state"]["error"].get<bool>());
    EXPECT_TRUE(bad["bad_state"]["unchanged"].get<bool>());
    EXPECT_NE(bad["bad_state"]["status"].get<std::string>().find("broken.json:1:"), std::string::npos) << bad.dump();
    EXPECT_TRUE(bad["bad_obj"]["error"].get<bool>());
    EXPECT_TRUE(bad["bad_obj"]["unchanged"].get<bool>());
    EXPECT_EQ(bad["bad_obj"]["status"], "/uploads/index-out-of-range.obj:6: vertex index 9 out of range (the file has 3 vertices)");

    // The session comes back on the next visit; an OBJ and its MTL open from the file chooser.
    const json restored = json::parse(slurp(work + "/page/restored.json"));
    EXPECT_EQ(restored["kept"], restored["restored"]);
    const json obj = json::parse(slurp(work + "/page/good_obj.json"));
    EXPECT_EQ(obj["model"]["name"], "/uploads/al.obj") << obj.dump();
    EXPECT_EQ(obj["status"], "") << "al.mtl was found beside it";
}

// Issue 24 on the page: ?lesson=lecture11&step=4 opens the panel on step 4; on the shininess
// exercise Check says "not yet", naming the specular term; a locked number does not move on a
// drag; the student's drags on the free number bring the live score under the pass, and Check
// then passes. The page's numbers are the desktop's (`gltutor grade` of the same states) up to
// the two renderers' rounding.
TEST(WebPage, ScoresAndSolvesAnExercise) {
    const std::string why = missing();
    if (!why.empty()) GTEST_SKIP() << why;
    const std::string work = temp_dir() + "/web_lesson";
    std::filesystem::remove_all(work);
    std::filesystem::create_directories(work);
    const RunResult r = run("cd " + std::string(GLTUTOR_SOURCE_DIR) + "/tests/web && timeout 900 node page_test.mjs " +
                            web_dir() + " " + work + " --lesson-only");
    ASSERT_EQ(r.status, 0) << r.out << r.err << slurp(work + "/page/console.txt");
    const json got = json::parse(slurp(work + "/page/lesson.json"));
    std::cout << "[web] lesson: " << got.dump(1) << "\n";

    EXPECT_EQ(got["opened"]["step"], 4);
    EXPECT_EQ(got["opened"]["steps"], load_lesson("lecture11").steps.size());  // 20, and the shader exercises
    EXPECT_EQ(got["opened"]["title"], "Exercise: colour comes from the material");
    EXPECT_EQ(got["exercise"]["title"], "Exercise: shininess");
    const int step = got["exercise"]["step"];
    const double pass = got["exercise"]["pass"];

    // Check at the start: not passed, the specular term, the advice in the verdict.
    const json& before = got["before"];
    EXPECT_FALSE(before["passed"].get<bool>());
    EXPECT_EQ(before["term"], "specular");
    EXPECT_GT(before["check_mean"].get<double>(), pass);
    EXPECT_EQ(before["verdict"].get<std::string>().rfind("Not yet: the pictures differ by ", 0), 0u) << before;
    EXPECT_NE(before["verdict"].get<std::string>().find("the highlight is too wide"), std::string::npos) << before;
    EXPECT_EQ(before["shininess"], "4.00");
    EXPECT_GT(before["live_mean"].get<double>(), pass);
    ASSERT_EQ(got["hints"].size(), 1u);
    EXPECT_EQ(got["hints"][0], "The target's highlight is small and sharp.");

    // The locked number stayed.
    EXPECT_TRUE(got["locked"]["locked"].get<bool>());
    EXPECT_EQ(got["locked"]["after"], got["locked"]["before"]);
    EXPECT_TRUE(got["locked"]["state_unchanged"].get<bool>()) << got["locked"];
    EXPECT_EQ(got["locked"]["undo_depth"], 0);
    const std::string why_locked = got["locked"]["error"];
    EXPECT_NE(why_locked.find("material.front.diffuse[0] is locked in this exercise"), std::string::npos) << why_locked;

    // The drags, and Check after them.
    ASSERT_GE(got["drags"].size(), 1u);
    const json& after = got["after"];
    EXPECT_LE(got["drags"].back()["live_mean"].get<double>(), pass);
    EXPECT_TRUE(after["passed"].get<bool>()) << after;
    EXPECT_LE(after["check_mean"].get<double>(), pass);
    EXPECT_EQ(after["verdict"].get<std::string>().rfind("Passed: the pictures differ by ", 0), 0u) << after;
    EXPECT_EQ(after["term"], "");
    const float shininess = got["end_state"]["material"]["front"]["shininess"];
    EXPECT_GT(shininess, 30) << "the target's is 60";
    EXPECT_EQ(got["end_state"]["material"]["front"]["diffuse"], got["start_state"]["material"]["front"]["diffuse"]);

    // The desktop grades the same two states with the fixed-function renderer: the same verdicts,
    // the same means up to rounding (the emulator is within 1/255 a channel of fixed function).
    const Lesson lecture = load_lesson("lecture11");
    for (const char* which : {"start_state", "end_state"}) {
        Answers a;
        a.lesson = lecture.title;
        a.states[step] = scene_from_json(got[which].dump(), which, Tutor::LightMaterial);
        const std::string file = work + "/" + which + ".answers.json";
        write_text(file, answers_to_json(a));
        const RunResult g = run("env -u DISPLAY " + gltutor() + " grade --lesson lecture11 --format json " + file);
        ASSERT_EQ(g.status, 0) << g.out << g.err;
        const json graded = json::parse(g.out);
        json row;
        for (const json& st : graded["results"][0]["steps"])
            if (st["step"] == step) row = st;
        ASSERT_FALSE(row.is_null()) << g.out;
        const json& page = std::string(which) == "start_state" ? before : after;
        std::cout << "[web] " << which << ": page " << page["check_mean"] << ", desktop " << row["mean"] << "\n";
        EXPECT_NEAR(page["check_mean"].get<double>(), row["mean"].get<double>(), 0.5) << which;
        EXPECT_EQ(page["passed"], row["passed"]) << which;
        if (!row["term"].is_null()) {
            EXPECT_EQ(page["term"], row["term"]) << which;
        }
    }
}
