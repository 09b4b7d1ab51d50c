// test_models_render.cpp: the models' normals as Mesa sees them, rendered through OSMesa.
//
// Geometry tests can prove normals are unit and outward; these prove they light correctly:
// a sphere lit from one side is brighter on that side everywhere, no pixel of any model is
// black for want of a normal, and the teapot's lid top (a degenerate patch corner) is lit
// smoothly.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "core/models/mesh.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"

using namespace gt;

namespace {

constexpr int kW = 256, kH = 256;

Image render(const Scene& s) {
    OffscreenContext ctx(kW, kH);
    Renderer r;
    r.draw_screen_view(s, {0, 0, kW, kH});
    Image img = ctx.read_pixels();
    r.clear_cache();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return img;
}

float luminance(const uint8_t* p) { return 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]; }

// Pure blue never comes out of white lights on a grey material: an exact background test.
bool is_background(const uint8_t* p) { return p[0] == 0 && p[1] == 0 && p[2] == 255; }

Light directional(const Vec4& position, float diffuse) {
    Light l;
    l.enabled = true;
    l.position = position;
    l.ambient = {0, 0, 0, 1};
    l.diffuse = {diffuse, diffuse, diffuse, 1};
    l.specular = {0, 0, 0, 1};
    return l;
}

// A matte grey scene with no lights, blue background, the default camera.
Scene matte_scene(const std::string& model, int tess) {
    Scene s = default_scene(Tutor::LightMaterial);
    for (Light& l : s.lights) l = Light{};
    s.model = ModelChoice{model, tess};
    s.front = Material{};
    s.front.specular = {0, 0, 0, 1};
    s.back = s.front;
    s.clear_color = {0, 0, 1, 1};
    s.rotation = {0, 0, 0};
    return s;
}

}  // namespace

TEST(ModelsRender, SphereNearHalfIsBrighterThanFarHalf) {
    Scene s = matte_scene("sphere", 28);
    s.lights[0] = directional({1, 0, 0, 0}, 1);  // from +x, the right of the picture
    const Image img = render(s);

    int x0 = kW, x1 = -1, y0 = kH, y1 = -1;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            if (!is_background(img.at(x, y))) {
                x0 = std::min(x0, x), x1 = std::max(x1, x);
                y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
    ASSERT_GT(x1 - x0, 50) << "sphere not visible";
    const double cx = 0.5 * (x0 + x1), r = 0.5 * (x1 - x0);
    // Beyond one triangle's width from the terminator every vertex of a pixel's triangle is on
    // the same side of it.
    float near_min = 1e9f, far_max = -1;
    int near_n = 0, far_n = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const uint8_t* p = img.at(x, y);
            if (is_background(p)) continue;
            const double dx = (x - cx) / r;
            if (dx > 0.15) near_min = std::min(near_min, luminance(p)), ++near_n;
            if (dx < -0.15) far_max = std::max(far_max, luminance(p)), ++far_n;
        }
    ASSERT_GT(near_n, 1000);
    ASSERT_GT(far_n, 1000);
    EXPECT_GT(near_min, far_max);
}

// Six directional lights along +-x, +-y, +-z: a unit normal n gets diffuse d * (|nx| + |ny| +
// |nz|) >= d from them, so only a missing, zero or NaN normal can make a model pixel dark.
TEST(ModelsRender, NoModelPixelIsBlackForLackOfANormal) {
    struct Case {
        std::string model;
        int tess;
    };
    std::vector<Case> cases{{"teapot", 10}, {"teapot", 2},      {"torus", 28},   {"sphere", 28},
                            {"cube", 4},    {"cone", 16},       {"cylinder", 16}, {"plane", 4},
                            {"icosahedron", 1}, {"icosahedron", 64}};
    for (const std::string& name : classic_model_names()) cases.push_back({name, 10});
    const float d = 0.35f;  // min lit 0.35 (89/255), max 0.61: no clamping, far from black
    for (const Case& c : cases) {
        for (const Vec3& rot : {Vec3{0, 0, 0}, Vec3{35, -50, 20}, Vec3{-80, 0, 0}}) {
            Scene s = matte_scene(c.model, c.tess);
            s.front.ambient = {0, 0, 0, 1};
            s.front.diffuse = {1, 1, 1, 1};
            s.back = s.front;
            s.light_model.ambient = {0, 0, 0, 1};
            s.light_model.two_side = true;  // inner walls seen through openings count too
            s.rotation = rot;
            const Vec4 dirs[6] = {{1, 0, 0, 0}, {-1, 0, 0, 0}, {0, 1, 0, 0},
                                  {0, -1, 0, 0}, {0, 0, 1, 0}, {0, 0, -1, 0}};
            for (int i = 0; i < 6; ++i) s.lights[i] = directional(dirs[i], d);
            const Image img = render(s);
            int model_pixels = 0, dark = 0;
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x) {
                    const uint8_t* p = img.at(x, y);
                    if (is_background(p)) continue;
                    ++model_pixels;
                    if (luminance(p) < 70) ++dark;
                }
            SCOPED_TRACE(c.model + " @" + std::to_string(c.tess) + " rotated " +
                         std::to_string(rot[0]) + "," + std::to_string(rot[1]) + "," +
                         std::to_string(rot[2]));
            EXPECT_GT(model_pixels, 2000);
            EXPECT_EQ(dark, 0);
        }
    }
}

TEST(ModelsRender, TeapotLidTopIsLitSmoothly) {
    for (int tess : {10, 16, 32}) {  // coarser patches shade coarsely anywhere
        // Tip the lid towards the eye and light it head-on: the knob's top, where four patches
        // collapse to a point, should be an even bright patch, not a dark or blotchy spot.
        Scene s = matte_scene("teapot", tess);
        s.rotation = {90, 0, 0};
        s.lights[0] = directional({0, 0, 1, 0}, 1);
        const Image img = render(s);

        const Mesh m = make_builtin_model("teapot", tess);
        size_t top = 0;
        for (size_t i = 0; i < m.vertex_count(); ++i)
            if (m.positions[3 * i + 1] > m.positions[3 * top + 1]) top = i;
        const glm::vec4 apex(m.positions[3 * top], m.positions[3 * top + 1],
                             m.positions[3 * top + 2], 1);
        const glm::mat4 model = glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(1, 0, 0));
        const glm::vec4 clip =
            projection_matrix(s.camera, float(kW) / kH) * view_matrix(s.camera) * model * apex;
        const int px = int((clip.x / clip.w + 1) / 2 * kW),
                  py = int((1 - (clip.y / clip.w + 1) / 2) * kH);
        ASSERT_TRUE(px > 10 && px < kW - 10 && py > 10 && py < kH - 10) << px << "," << py;

        float lo = 1e9f, hi = -1, brightest = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                if (!is_background(img.at(x, y)))
                    brightest = std::max(brightest, luminance(img.at(x, y)));
        // The knob is about 20 pixels across here: look at its middle few.
        for (int y = py - 2; y <= py + 2; ++y)
            for (int x = px - 2; x <= px + 2; ++x) {
                ASSERT_FALSE(is_background(img.at(x, y))) << "lid top not where expected";
                lo = std::min(lo, luminance(img.at(x, y)));
                hi = std::max(hi, luminance(img.at(x, y)));
            }
        SCOPED_TRACE("tessellation " + std::to_string(tess));
        EXPECT_LE(hi - lo, 3.0f);           // smooth
        EXPECT_GE(lo, 0.97f * brightest);    // and facing the light, as the top of the lid does
    }
}

namespace {

// Pixels that are not the tutor's grey background.
int model_pixel_count(const Image& img, const Scene& s) {
    const auto bg = [&](int c) { return static_cast<int>(std::lround(s.clear_color[c] * 255)); };
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t* p = img.at(x, y);
            if (std::abs(p[0] - bg(0)) > 1 || std::abs(p[1] - bg(1)) > 1 || std::abs(p[2] - bg(2)) > 1) ++n;
        }
    return n;
}

}  // namespace

// Every model known by name (the built-ins and the classic OBJ models), in each tutor's own
// default scene.
TEST(ModelsRender, EveryModelRendersInBothTutors) {
    const std::vector<std::string> models = model_names();
    ASSERT_EQ(models.size(), builtin_model_names().size() + 2);
    for (Tutor t : {Tutor::LightMaterial, Tutor::LightPosition})
        for (const std::string& m : models) {
            Scene s = default_scene(t);
            s.model.name = m;
            const Image img = render(s);
            SCOPED_TRACE(std::string(tutor_name(t)) + " " + m);
            // Unitized: every model covers a fair part of the view; from lightmaterial's eye at
            // distance 3 none overflows it (lightposition's eye at 2 is close enough for a
            // cube's front face to fill the view).
            const int n = model_pixel_count(img, s);
            EXPECT_GT(n, kW * kH / 30);
            if (t == Tutor::LightMaterial) {
                EXPECT_LT(n, kW * kH * 9 / 10);
            }
        }
}

// lightposition draws an OBJ model in its MTL materials (the soccer ball's white and black
// patches); lightmaterial draws it all in the panel's material.
TEST(ModelsRender, ObjMaterialsInLightpositionPanelMaterialInLightmaterial) {
    const std::string ball = "soccerball";  // by name, from the data folder
    auto dark_and_bright = [](const Image& img, const Scene& s) {
        int dark = 0, bright = 0;
        const int bg = static_cast<int>(std::lround(s.clear_color[0] * 255));
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const uint8_t* p = img.at(x, y);
                if (std::abs(p[0] - bg) <= 1 && std::abs(p[1] - bg) <= 1 && std::abs(p[2] - bg) <= 1) continue;
                const float l = luminance(p);
                if (l < 40) ++dark;
                if (l > 150 && std::abs(p[0] - p[2]) < 12) ++bright;  // white, not Pewter's blue
            }
        return std::pair{dark, bright};
    };
    Scene pos = default_scene(Tutor::LightPosition);
    pos.model.name = ball;
    const auto [pos_dark, pos_white] = dark_and_bright(render(pos), pos);
    EXPECT_GT(pos_dark, 500) << "black patches";
    EXPECT_GT(pos_white, 500) << "white patches";

    Scene mat = default_scene(Tutor::LightMaterial);
    mat.model.name = ball;
    mat.front.diffuse = {0.2f, 0.4f, 1, 1};  // a blue panel material: nothing comes out white
    mat.front.specular = {0, 0, 0, 1};
    const auto [mat_dark, mat_white] = dark_and_bright(render(mat), mat);
    EXPECT_EQ(mat_white, 0);
    std::printf("[ info ] soccer ball: lightposition %d dark, %d white pixels; lightmaterial %d white\n",
                pos_dark, pos_white, mat_white);
}
