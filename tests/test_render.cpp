// test_render.cpp: known facts of the default lightmaterial picture, rendered through OSMesa,
// checked against geometry and the reference equation, never against a stored image.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/render/offscreen.h"
#include "core/lighting/reference_lighting.h"
#include "core/render/render.h"

using namespace gt;

namespace {

constexpr int kW = 268, kH = 256;

Image render_default(const Scene& s) {
    OffscreenContext ctx(kW, kH);
    Renderer r;
    r.draw_screen_view(s, {0, 0, kW, kH});
    Image img = ctx.read_pixels();
    r.clear_cache();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return img;
}

float luminance(const uint8_t* p) { return 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]; }

bool is_background(const uint8_t* p) { return p[0] == 51 && p[1] == 51 && p[2] == 51; }

}  // namespace

TEST(DefaultPicture, BackgroundIsExactlyPointTwoGrey) {
    const Image img = render_default(default_scene(Tutor::LightMaterial));
    for (auto [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}, {kW / 2, kH / 2}}) {
        // The centre is the torus's hole: background too.
        EXPECT_EQ(img.at(x, y)[0], 51) << x << "," << y;
        EXPECT_EQ(img.at(x, y)[1], 51);
        EXPECT_EQ(img.at(x, y)[2], 51);
        EXPECT_EQ(img.at(x, y)[3], 255);
    }
}

TEST(DefaultPicture, TheSideFacingTheLightIsBrighter) {
    // Light at (-2, 2, 2): the torus's outer rim at the upper left faces it, the outer rim at
    // the lower right faces away. Compare the two at mirror-image points of the surface.
    const Scene s = default_scene(Tutor::LightMaterial);
    const Image img = render_default(s);
    const glm::mat4 pv = projection_matrix(s.camera, static_cast<float>(kW) / kH) * view_matrix(s.camera);
    auto pixel_of = [&](float th_deg, float ph_deg) {
        const float th = glm::radians(th_deg), ph = glm::radians(ph_deg);
        const glm::vec3 p = glm::vec3(std::cos(th), std::sin(th), 0) * (0.75f + 0.25f * std::cos(ph)) +
                            glm::vec3(0, 0, 0.25f * std::sin(ph));
        const glm::vec4 c = pv * glm::vec4(p, 1);
        return img.at(static_cast<int>((c.x / c.w * 0.5f + 0.5f) * kW),
                      static_cast<int>((0.5f - c.y / c.w * 0.5f) * kH));
    };
    for (float ph : {20.0f, 45.0f, 70.0f}) {
        const uint8_t* toward = pixel_of(135, ph);
        const uint8_t* away = pixel_of(315, ph);
        EXPECT_FALSE(is_background(toward));
        EXPECT_FALSE(is_background(away));
        EXPECT_GT(luminance(toward), luminance(away) + 30) << "phi " << ph;
    }
}

// The highlight sits where the reference equation puts the strongest specular term: sample the
// torus analytically (glutSolidTorus(0.25, 0.75)), evaluate the equation, project the best point.
TEST(DefaultPicture, HighlightIsWhereTheHalfVectorSays) {
    const Scene s = default_scene(Tutor::LightMaterial);
    const Image img = render_default(s);
    const auto lights = eye_lights(s);
    const glm::mat4 view = view_matrix(s.camera);
    const glm::mat4 proj = projection_matrix(s.camera, static_cast<float>(kW) / kH);
    float best = -1;
    glm::vec2 best_px{};
    for (int i = 0; i < 720; ++i)
        for (int j = 0; j < 360; ++j) {
            const float th = i * 6.2831853f / 720, ph = j * 6.2831853f / 360;
            const glm::vec3 n(std::cos(ph) * std::cos(th), std::cos(ph) * std::sin(th), std::sin(ph));
            const glm::vec3 p = glm::vec3(std::cos(th), std::sin(th), 0) * (0.75f + 0.25f * std::cos(ph)) +
                                glm::vec3(0, 0, 0.25f * std::sin(ph));
            const glm::vec3 pe = glm::vec3(view * glm::vec4(p, 1));
            const glm::vec3 ne = glm::normalize(glm::mat3(view) * n);
            if (glm::dot(ne, -pe) <= 0) continue;  // faces away from the eye
            const LightingResult r = evaluate_lighting(lights, s.front, s.back, s.light_model, pe, ne);
            const float spec = r.lights[0].specular.x + r.lights[0].specular.y + r.lights[0].specular.z;
            if (spec > best) {
                best = spec;
                const glm::vec4 c = proj * glm::vec4(pe, 1);
                best_px = {(c.x / c.w * 0.5f + 0.5f) * kW, (0.5f - c.y / c.w * 0.5f) * kH};
            }
        }
    ASSERT_GT(best, 0);
    // The brightest pixel of the picture.
    float top = -1;
    int bx = 0, by = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            if (luminance(img.at(x, y)) > top) {
                top = luminance(img.at(x, y));
                bx = x;
                by = y;
            }
    EXPECT_LT(std::hypot(bx - best_px.x, by - best_px.y), 8.0)
        << "brightest pixel (" << bx << "," << by << "), reference highlight (" << best_px.x << ","
        << best_px.y << ")";
}

TEST(WorldView, ShowsTheEyeAndTheLight) {
    const Scene s = default_scene(Tutor::LightMaterial);
    OffscreenContext ctx(320, 240);
    Renderer r;
    WorldCamera cam;
    r.draw_world_view(s, {0, 0, 320, 240}, cam);
    const Image img = ctx.read_pixels();
    r.clear_cache();
    // Project the light (-2,2,2) and the eye (0,0,3) with the world camera: the markers are there.
    const glm::mat4 pv = cam.projection(320.0f / 240) * cam.view();
    for (glm::vec3 p : {glm::vec3(-2, 2, 2), glm::vec3(0, 0, 3)}) {
        const glm::vec4 c = pv * glm::vec4(p, 1);
        const int x = static_cast<int>((c.x / c.w * 0.5f + 0.5f) * 320);
        const int y = static_cast<int>((0.5f - c.y / c.w * 0.5f) * 240);
        ASSERT_TRUE(x > 2 && x < 318 && y > 2 && y < 238);
        const uint8_t* px = img.at(x, y);
        EXPECT_GT(px[0], 200) << "marker at " << x << "," << y;
        EXPECT_GT(px[1], 150);
    }
}
