// test_gl33.cpp: the GLSL 3.30 emulator of fixed function (core/render/gl33.h) against Mesa's fixed
// function, pixel for pixel: the same scenes drawn by the tutor's renderer in a compatibility
// context and by the emulator in an OpenGL 3.3 core context, both under OSMesa.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>

#include "core/render/gl33.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/state/state_json.h"
#include "export_test_util.h"

using namespace gt;
using namespace gt::test;

namespace {

// The features a scene exercises, for the table.
std::vector<std::string> features(const Scene& s) {
    std::vector<std::string> f;
    int lights = 0;
    bool spot = false, attenuated = false, positional = false, directional = false;
    for (const Light& l : s.lights) {
        if (!l.enabled) continue;
        ++lights;
        spot |= l.is_spot();
        (l.position[3] != 0 ? positional : directional) = true;
        attenuated |= l.position[3] != 0 && (l.constant_attenuation != 1 || l.linear_attenuation != 0 ||
                                             l.quadratic_attenuation != 0);
    }
    if (lights == kMaxLights) f.push_back("8 lights");
    if (spot) f.push_back("spotlight");
    for (const Light& l : s.lights)
        if (l.enabled && l.is_spot() && l.spot_exponent == 0) {
            f.push_back("spot exponent 0");
            break;
        }
    if (attenuated) f.push_back("attenuation");
    if (positional) f.push_back("positional light");
    if (directional) f.push_back("directional light");
    if (s.light_model.local_viewer) f.push_back("local viewer");
    if (s.light_model.two_side) f.push_back("two-sided");
    f.push_back(s.shade_model == ShadeModel::Flat ? "flat" : "smooth");
    static const char* spaces[] = {"world light space", "eye light space", "object light space"};
    f.push_back(spaces[static_cast<int>(s.light_space)]);
    if (s.model_scale != Vec3{1, 1, 1}) f.push_back(s.normalize ? "scale, GL_NORMALIZE" : "scale without normalize");
    if (s.front.shininess == 0 || (s.light_model.two_side && s.back.shininess == 0)) f.push_back("shininess 0");
    if (s.polygon_mode == PolygonMode::Line) f.push_back("wireframe");
    if (s.polygon_mode == PolygonMode::FillAndLine) f.push_back("wireframe overlay");
    if (s.shading == Shading::Phong) f.push_back("Phong (per pixel)");
    if (s.shading == Shading::Split) f.push_back("split Gouraud | Phong");
    if (s.tutor == Tutor::LightPosition) f.push_back("lightposition");
    return f;
}

std::vector<Scene> truth_scenes(int count) {
    std::mt19937 rng(33);
    std::vector<Scene> out;
    for (int i = 0; i < count; ++i) {
        Scene s = random_scene(rng, true);
        if (i % 7 == 0)  // all eight lights
            for (Light& l : s.lights) l.enabled = true;
        if (i % 5 == 1) {
            s.normalize = false;
            s.model_scale = {0.7f, 1.2f, 0.9f};
        }
        if (i % 9 == 2) s.front.shininess = 0;
        if (i % 11 == 3)  // spotlights of exponent 0: all or nothing at the cone's edge
            for (Light& l : s.lights)
                if (l.is_spot()) l.spot_exponent = 0;
        out.push_back(s);
    }
    return out;
}

}  // namespace

TEST(Gl33Emulator, TheProgramBuildsInACoreContext) {
    OffscreenContext core(8, 8, GlProfile::Core33);
    Gl33Renderer r;
    EXPECT_TRUE(r.ready()) << r.log();
}

namespace {

constexpr int kW = 120, kH = 96;

struct Comparison {
    int worst = 0;      // the largest difference of one channel, in 1/255
    long differ = 0;    // pixels that differ at all
    long over_one = 0;  // pixels that differ by more than 1/255
};

Comparison compare_rgb(const Image& a, const Image& b) {
    Comparison c;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.at(x, y)[k]) - int(b.at(x, y)[k])));
            c.worst = std::max(c.worst, d);
            c.differ += d > 0;
            c.over_one += d > 1;
        }
    return c;
}

// Draws each scene by fixed function (a compatibility context) and by the emulator (a 3.3 core
// context) and compares them.
class BothWays {
public:
    BothWays() : fixed_(kW, kH), core_(kW, kH, GlProfile::Core33) {}
    Gl33Renderer& emulator() { return emu_; }
    Comparison run(const Scene& s, Image* fixed_out = nullptr, Image* emu_out = nullptr) {
        fixed_.make_current();
        ff_.draw_screen_view(s, {0, 0, kW, kH});
        const Image a = fixed_.read_pixels();
        core_.make_current();
        emu_.draw_screen_view(s, {0, 0, kW, kH});
        const Image b = core_.read_pixels();
        if (fixed_out) *fixed_out = a;
        if (emu_out) *emu_out = b;
        return compare_rgb(a, b);
    }

private:
    OffscreenContext fixed_, core_;
    Renderer ff_;
    Gl33Renderer emu_;
};

}  // namespace

// The proof: >= 200 random scenes with every feature, worst <= 1/255 everywhere, no
// pixel excluded (not even at edges: both draw the same triangles with the same matrices on the
// same rasteriser). Phong and the split view's right half are compared against the tutor's
// GLSL 1.20 program (fixed function has no per-pixel lighting). GLTUTOR_GL33_DUMP=DIR writes
// both pictures and the state of any scene that fails.
TEST(Gl33Emulator, RandomScenesMatchMesasFixedFunction) {
    struct Row {
        int scenes = 0;
        long pixels = 0, differ = 0;
        int worst = 0;
    };
    std::map<std::string, Row> table;
    Row all;
    BothWays both;
    const std::vector<Scene> scenes = truth_scenes(240);
    const char* dump = std::getenv("GLTUTOR_GL33_DUMP");
    for (size_t i = 0; i < scenes.size(); ++i) {
        const Scene& s = scenes[i];
        Image a, b;
        const Comparison c = both.run(s, &a, &b);
        std::vector<std::string> fs = features(s);
        fs.push_back("all");
        for (const std::string& f : fs) {
            Row& r = table[f];
            ++r.scenes;
            r.pixels += kW * kH;
            r.differ += c.differ;
            r.worst = std::max(r.worst, c.worst);
        }
        if (c.worst > 1 && dump) {
            const std::string base = std::string(dump) + "/scene" + std::to_string(i);
            write_png(base + "-fixed.png", a);
            write_png(base + "-gl33.png", b);
            write_text(base + ".json", scene_to_json(s));
        }
        EXPECT_LE(c.worst, 1) << "scene " << i << ": " << c.over_one << " pixels differ by more than 1/255, up to "
                              << c.worst << "/255\n" << scene_to_json(s);
    }
    all = table["all"];
    table.erase("all");
    auto line = [](const std::string& name, const Row& r) {
        std::cout << "[gl33] " << std::left << std::setw(26) << name << std::right << std::setw(7) << r.scenes
                  << std::setw(10) << r.pixels << std::setw(9) << r.differ << std::setw(7) << r.worst << "\n";
    };
    std::cout << "[gl33] GLSL 3.30 emulator (3.3 core) vs Mesa's fixed function, " << kW << "x" << kH << " each\n"
              << "[gl33] " << std::left << std::setw(26) << "feature" << std::right << std::setw(7) << "scenes"
              << std::setw(10) << "pixels" << std::setw(9) << "differ" << std::setw(7) << "worst" << "\n";
    for (const auto& [name, r] : table) line(name, r);
    line("all", all);
    EXPECT_GE(all.scenes, 200);
    EXPECT_GE(table["8 lights"].scenes, 20);
    EXPECT_GE(table["flat"].scenes, 20);
    EXPECT_GE(table["shininess 0"].scenes, 10);
    EXPECT_GE(table["scale without normalize"].scenes, 20);
    EXPECT_GE(table["object light space"].scenes, 20);
    EXPECT_GE(table["spot exponent 0"].scenes, 10);
}

// The comparison sees what it claims to: a deliberately wrong emulator fails it.
TEST(Gl33Emulator, AWrongEmulatorFailsTheComparison) {
    BothWays both;
    const std::vector<Scene> scenes = truth_scenes(40);
    struct Mutant {
        const char* what;
        std::string from, to;
    };
    const Mutant mutants[] = {
        {"the highlight's exponent 10% off", "pow(n_dot_H, shininess)", "pow(n_dot_H, shininess * 0.9)"},
        {"GL_FLAT shaded smooth", "} else if (flat_shading) {", "} else if (false) {"},
        {"attenuation ignored", "attenuation = 1.0 / (", "attenuation = 1.0 + 0.0 * ("},
        {"no two-sided lighting", "bool back = two_side && !gl_FrontFacing;", "bool back = false;"},
    };
    for (const Mutant& m : mutants) {
        std::string vs = gl33_vertex_source(), fs = gl33_fragment_source();
        // The lighting function is in both stages: change it wherever it is.
        int changed = 0;
        for (std::string* stage : {&vs, &fs})
            if (const size_t at = stage->find(m.from); at != std::string::npos) {
                stage->replace(at, m.from.size(), m.to);
                ++changed;
            }
        ASSERT_GT(changed, 0) << m.what;
        both.emulator().set_sources(vs, fs);
        ASSERT_TRUE(both.emulator().ready()) << m.what << ": " << both.emulator().log();
        int failing = 0;
        for (const Scene& s : scenes) failing += both.run(s).worst > 1;
        std::cout << "[gl33] mutant \"" << m.what << "\": " << failing << " of " << scenes.size()
                  << " scenes fail\n";
        EXPECT_GT(failing, 0) << m.what;
    }
}

// The same source as GLSL ES 3.00 (WebGL 2's language; Mesa takes it through
// ARB_ES3_compatibility) builds and draws the same picture, bit for bit.
TEST(Gl33Emulator, TheSameSourceAsGlslEs300DrawsTheSamePicture) {
    OffscreenContext core(kW, kH, GlProfile::Core33);
    Gl33Renderer desktop, es;
    es.set_sources(gl33_vertex_source(kGlslEs300Header), gl33_fragment_source(kGlslEs300Header));
    ASSERT_TRUE(es.ready()) << es.log();
    for (const Scene& s : truth_scenes(12)) {
        desktop.draw_screen_view(s, {0, 0, kW, kH});
        const Image a = core.read_pixels();
        es.draw_screen_view(s, {0, 0, kW, kH});
        const Image b = core.read_pixels();
        EXPECT_EQ(compare_rgb(a, b).worst, 0);
    }
}

TEST(Gl33Emulator, RenderPipelineGl33DrawsWhatFixedFunctionDraws) {
    const std::string dir = temp_dir() + "/gl33_cli";
    std::filesystem::create_directories(dir);
    const RunResult a = run("env -u DISPLAY " + gltutor() + " render --tutor lightposition --size 200x150 --out " +
                            dir + "/fixed.png");
    const RunResult b = run("env -u DISPLAY " + gltutor() + " render --tutor lightposition --size 200x150 " +
                            "--pipeline gl33 --out " + dir + "/gl33.png");
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    const Comparison c = compare_rgb(read_png(dir + "/fixed.png"), read_png(dir + "/gl33.png"));
    EXPECT_LE(c.worst, 1);
    const RunResult bad = run(gltutor() + " render --pipeline gl21 --out " + dir + "/x.png");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--pipeline gl21: legal: fixed, gl33"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

namespace {

// The scenes of the world-view and no-polygon-mode tests: random states, a third of them
// wireframe and a third with the lit surface under its wireframe.
std::vector<Scene> world_scenes(int count) {
    std::vector<Scene> out = truth_scenes(count);
    for (size_t i = 0; i < out.size(); ++i)
        out[i].polygon_mode = i % 3 == 0 ? PolygonMode::Line : i % 3 == 1 ? PolygonMode::FillAndLine : PolygonMode::Fill;
    return out;
}

}  // namespace

// The world view (the web page's, drawn by the emulator and its overlay program) against the
// fixed-function renderer's: the model under the orbiting camera, the axes, the eye, the
// frustum and each light's marker and spot cone, from the same batches (core/render/views.h).
TEST(Gl33Emulator, TheWorldViewMatchesFixedFunction) {
    constexpr int w = 160, h = 120;
    OffscreenContext fixed(w, h), core(w, h, GlProfile::Core33);
    Renderer ff;
    Gl33Renderer emu;
    const WorldCamera cams[3] = {{}, {120, 10, 11}, {-60, 50, 16}};
    long differ = 0, over_one = 0, total = 0, overlay_pixels = 0;
    int worst = 0, n = 0;
    for (const Scene& s : world_scenes(36)) {
        const WorldCamera& cam = cams[n++ % 3];
        fixed.make_current();
        ff.draw_world_view(s, {0, 0, w, h}, cam, 1.25f, n % 4 != 0);
        const Image a = fixed.read_pixels();
        core.make_current();
        emu.draw_world_view(s, {0, 0, w, h}, cam, 1.25f, n % 4 != 0);
        const Image b = core.read_pixels();
        const Comparison c = compare_rgb(a, b);
        worst = std::max(worst, c.worst);
        differ += c.differ;
        over_one += c.over_one;
        total += w * h;
        // The overlay is there: pixels of the frustum's bright yellow (1, 0.85, 0.3).
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (const Image* im : {&a, &b}) {
                    const auto* p = im->at(x, y);
                    overlay_pixels += p[0] == 255 && std::abs(p[1] - 217) <= 1 && std::abs(p[2] - 77) <= 1;
                }
        EXPECT_LE(c.worst, 1) << "scene " << n << ": " << scene_to_json(s);
        if (const char* dump = std::getenv("GLTUTOR_GL33_DUMP"); dump && c.worst > 1) {
            write_png(std::string(dump) + "/world" + std::to_string(n) + "_fixed.png", a);
            write_png(std::string(dump) + "/world" + std::to_string(n) + "_gl33.png", b);
        }
    }
    std::cout << "[gl33] world view: " << n << " scenes, " << total << " pixels, " << differ << " differ, " << over_one
              << " by more than 1/255, worst " << worst << "/255; " << overlay_pixels << " frustum pixels in both\n";
    EXPECT_GT(overlay_pixels, 100);
}

// Without glPolygonMode (OpenGL ES, WebGL) the emulator draws GL_LINE as each triangle's edges
// with GL_LINES: the same pixels as polygon mode GL_LINE, for the wireframe and the overlay,
// smooth and one-sided. Two things differ and are left out here: a line has no back face (a
// two-sided wireframe is lit as front faces), and GL_FLAT takes a line's second vertex where a
// triangle's edges all take its third.
TEST(Gl33Emulator, WithoutPolygonModeTheWireframeIsTheSame) {
    OffscreenContext core(kW, kH, GlProfile::Core33);
    Gl33Renderer with_mode, edges(false);
    long differ = 0, line_pixels = 0;
    int worst = 0;
    for (Scene s : world_scenes(24)) {
        if (s.polygon_mode == PolygonMode::Fill) continue;
        s.shade_model = ShadeModel::Smooth;
        s.light_model.two_side = false;
        with_mode.draw_screen_view(s, {0, 0, kW, kH});
        const Image a = core.read_pixels();
        edges.draw_screen_view(s, {0, 0, kW, kH});
        const Image b = core.read_pixels();
        const Comparison c = compare_rgb(a, b);
        worst = std::max(worst, c.worst);
        differ += c.differ;
        if (const char* dump = std::getenv("GLTUTOR_GL33_DUMP"); dump && c.worst > 1) {
            write_png(std::string(dump) + "/edges" + std::to_string(differ) + "_mode.png", a);
            write_png(std::string(dump) + "/edges" + std::to_string(differ) + "_lines.png", b);
        }
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) line_pixels += a.at(x, y)[0] != a.at(0, 0)[0];
    }
    std::cout << "[gl33] GL_LINES for glPolygonMode(GL_LINE): " << differ << " pixels differ, worst " << worst
              << "/255, " << line_pixels << " pixels drawn\n";
    EXPECT_LE(worst, 1);
    EXPECT_GT(line_pixels, 1000);
}
