// test_features.cpp: the lecture's features beyond the classic tutors, each checked on the
// pixels it should change: flat shading, the wireframe overlay, Phong against Gouraud, the
// three light motions, term isolation, GL_NORMALIZE, the inspector and the shader fallback.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/lighting/inspector.h"
#include "core/render/offscreen.h"
#include "core/state/params.h"
#include "core/code/printer.h"
#include "core/render/render.h"
#include "core/state/state_json.h"

using namespace gt;

namespace {

constexpr int kW = 200, kH = 200;

struct Frame {
    Image img;
    Mesh mesh;
};

Frame render(const Scene& s, int w = kW, int h = kH) {
    OffscreenContext ctx(w, h);
    Renderer r;
    Frame f;
    f.mesh = r.mesh(s.model);
    r.draw_screen_view(s, {0, 0, w, h});
    f.img = ctx.read_pixels();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    r.clear_cache();
    return f;
}

// A sphere lit head-on by a white directional light from the upper right.
Scene sphere_scene(int tess) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.model = {"sphere", tess};
    s.lights[0].position = {1, 1, 2, 0};
    s.front.diffuse = {0.6f, 0.3f, 0.2f, 1};
    s.front.specular = {1, 1, 1, 1};
    s.front.shininess = 40;
    return s;
}

int max_diff(const Image& a, const Image& b) {
    int m = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) m = std::max(m, std::abs(a.rgba[i] - b.rgba[i]));
    return m;
}

double mean_diff(const Image& a, const Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c) sum += std::abs(a.rgba[i + c] - b.rgba[i + c]);
    return sum / (a.rgba.size() / 4 * 3);
}

// Window pixel (top-left origin) of an object-space point.
glm::vec2 project(const Scene& s, const glm::vec3& p, int w = kW, int h = kH) {
    const glm::vec4 c = projection_matrix(s.camera, static_cast<float>(w) / h) * view_matrix(s.camera) *
                        model_matrix(s) * glm::vec4(p, 1);
    return {(c.x / c.w * 0.5f + 0.5f) * w, (0.5f - c.y / c.w * 0.5f) * h};
}

glm::vec3 vtx(const Mesh& m, uint32_t i) { return {m.positions[i * 3], m.positions[i * 3 + 1], m.positions[i * 3 + 2]}; }

const uint8_t* pixel(const Image& img, glm::vec2 p) {
    return img.at(static_cast<int>(p.x), static_cast<int>(p.y));
}

// Front-facing triangles large enough on screen to sample inside.
std::vector<size_t> big_visible_triangles(const Scene& s, const Mesh& m, float min_area) {
    std::vector<size_t> out;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        glm::vec2 p[3];
        for (int k = 0; k < 3; ++k) p[k] = project(s, vtx(m, m.indices[t * 3 + k]));
        const float area = 0.5f * ((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y));
        // Window y points down here, so counter-clockwise front faces have negative area.
        if (-area > min_area) out.push_back(t);
    }
    return out;
}

glm::vec2 at_bary(const Scene& s, const Mesh& m, size_t t, float a, float b, float c) {
    const glm::vec3 p = a * vtx(m, m.indices[t * 3]) + b * vtx(m, m.indices[t * 3 + 1]) + c * vtx(m, m.indices[t * 3 + 2]);
    return project(s, p);
}

}  // namespace

TEST(Features, FlatShadingGivesOneColourPerFace) {
    Scene s = sphere_scene(6);
    s.shade_model = ShadeModel::Flat;
    const Frame flat = render(s);
    s.shade_model = ShadeModel::Smooth;
    const Frame smooth = render(s);
    const auto tris = big_visible_triangles(s, flat.mesh, 60);
    ASSERT_GT(tris.size(), 10u);
    int smooth_varies = 0;
    for (size_t t : tris) {
        const uint8_t* centre = pixel(flat.img, at_bary(s, flat.mesh, t, 1 / 3.f, 1 / 3.f, 1 / 3.f));
        for (auto [a, b, c] : {std::tuple{0.6f, 0.2f, 0.2f}, {0.2f, 0.6f, 0.2f}, {0.2f, 0.2f, 0.6f}}) {
            const uint8_t* q = pixel(flat.img, at_bary(s, flat.mesh, t, a, b, c));
            for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(q[ch], centre[ch]) << "triangle " << t;
            const uint8_t* sq = pixel(smooth.img, at_bary(s, flat.mesh, t, a, b, c));
            const uint8_t* sc = pixel(smooth.img, at_bary(s, flat.mesh, t, 1 / 3.f, 1 / 3.f, 1 / 3.f));
            smooth_varies += std::abs(sq[0] - sc[0]) > 2;
        }
    }
    EXPECT_GT(smooth_varies, static_cast<int>(tris.size())) << "smooth shading should vary inside faces";
}

TEST(Features, WireframeOverlayDrawsEdgesAndKeepsTheSurface) {
    Scene s = sphere_scene(6);
    const Frame fill = render(s);
    s.polygon_mode = PolygonMode::FillAndLine;
    const Frame both = render(s);
    const auto tris = big_visible_triangles(s, fill.mesh, 150);
    ASSERT_GT(tris.size(), 5u);
    int on_edge = 0, edges = 0;
    for (size_t t : tris) {
        // Between the lines: the very same surface colour (no z-fighting speckle).
        const glm::vec2 c = at_bary(s, fill.mesh, t, 1 / 3.f, 1 / 3.f, 1 / 3.f);
        for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(pixel(both.img, c)[ch], pixel(fill.img, c)[ch]);
        // On an edge's midpoint: the overlay's 0.9 grey (230), give or take rasterization.
        const glm::vec2 e = at_bary(s, fill.mesh, t, 0.5f, 0.5f, 0);
        bool found = false;
        for (int dy = -1; dy <= 1 && !found; ++dy)
            for (int dx = -1; dx <= 1 && !found; ++dx) {
                const uint8_t* p = both.img.at(static_cast<int>(e.x) + dx, static_cast<int>(e.y) + dy);
                found = p[0] == 230 && p[1] == 230 && p[2] == 230;
            }
        on_edge += found;
        ++edges;
    }
    EXPECT_GE(on_edge, edges * 9 / 10) << on_edge << " of " << edges << " edge midpoints are line-coloured";
    // Line mode alone: no surface between the lines.
    s.polygon_mode = PolygonMode::Line;
    const Frame lines = render(s);
    int background = 0;
    for (size_t t : tris) {
        const uint8_t* p = pixel(lines.img, at_bary(s, fill.mesh, t, 1 / 3.f, 1 / 3.f, 1 / 3.f));
        background += p[0] == 51 && p[1] == 51 && p[2] == 51;
    }
    // Back faces' lines show through here and there; most face centres are empty.
    EXPECT_GT(background, static_cast<int>(tris.size()) * 2 / 3);
}

TEST(Features, PhongAndGouraudDifferAtTheHighlightAndConverge) {
    double previous = 1e9;
    for (int tess : {4, 8, 16, 32}) {
        Scene s = sphere_scene(tess);
        const Frame gouraud = render(s);
        s.shading = Shading::Phong;
        const Frame phong = render(s);
        const double d = mean_diff(gouraud.img, phong.img);
        std::cout << "[phong] tessellation " << tess << ": mean |Gouraud - Phong| " << d
                  << "/255, max " << max_diff(gouraud.img, phong.img) << "/255\n";
        EXPECT_LT(d, previous) << "the two must converge as tessellation rises";
        previous = d;
        if (tess == 4) {
            // Where they differ most: near Phong's highlight.
            int bx = 0, by = 0, hx = 0, hy = 0, best = -1, bright = -1;
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x) {
                    int diff = 0;
                    for (int c = 0; c < 3; ++c) diff += std::abs(gouraud.img.at(x, y)[c] - phong.img.at(x, y)[c]);
                    if (diff > best) best = diff, bx = x, by = y;
                    const int lum = phong.img.at(x, y)[0] + phong.img.at(x, y)[1] + phong.img.at(x, y)[2];
                    if (lum > bright) bright = lum, hx = x, hy = y;
                }
            EXPECT_LT(std::hypot(bx - hx, by - hy), 25) << "largest difference at " << bx << "," << by
                                                        << ", highlight at " << hx << "," << hy;
        }
    }
    EXPECT_LT(previous, 1.0);
}

TEST(Features, LightWithTheCameraKeepsThePictureWhenTheEyeCirclesTheObject) {
    // The sphere has 2n slices about y; an eye moved by one slice sees the same mesh.
    Scene s = sphere_scene(8);
    s.shade_model = ShadeModel::Smooth;
    apply_scene_preset(s, "light-with-camera");
    const float step = 360.0f / 16 * 3;
    auto eye_at = [](Scene sc, float deg) {
        const float r = glm::radians(deg);
        sc.camera.eye = {3 * std::sin(r), 0, 3 * std::cos(r)};
        return sc;
    };
    const Frame a = render(eye_at(s, 0)), b = render(eye_at(s, step));
    const double camera_light = mean_diff(a.img, b.img);
    Scene w = s;
    w.light_space = LightSpace::World;
    w.lights[0].position = {0, 0, 3, 1};
    const Frame c = render(eye_at(w, 0)), d = render(eye_at(w, step));
    const double world_light = mean_diff(c.img, d.img);
    std::cout << "[light motion] eye moved 67.5 degrees: camera light changes " << camera_light
              << "/255 on average, world light " << world_light << "/255\n";
    EXPECT_LT(camera_light, 0.05);
    EXPECT_LE(max_diff(a.img, b.img), 2);
    EXPECT_GT(world_light, 5);
    // The code a student sees: identity modelview, then the light at the eye, then gluLookAt.
    const std::string code = print_code(lower(s)).text;
    EXPECT_LT(code.find("GLfloat light_pos[] = { 0.00 , 0.00 , 0.00 , 1.00 };"), code.find("gluLookAt("));
}

TEST(Features, LightWithTheObjectTurnsWithIt) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.light_space = LightSpace::Object;
    const Frame still = render(s);
    Scene world = s;
    world.light_space = LightSpace::World;
    EXPECT_EQ(max_diff(still.img, render(world).img), 0) << "no rotation: the same place";
    s.rotation = {0, 0, 90};  // the torus is symmetric under 90 degrees about z up to tessellation
    world.rotation = s.rotation;
    const Frame turned = render(s), turned_world = render(world);
    EXPECT_GT(mean_diff(turned.img, turned_world.img), 3);
    const std::string code = print_code(lower(s)).text;
    const auto push = code.find("glPushMatrix();"), pos = code.find("GL_POSITION"), pop = code.find("glPopMatrix();");
    EXPECT_LT(push, pos);
    EXPECT_LT(pos, pop);
}

TEST(Features, TermIsolationZeroesTheTermsAndTheEchoShowsIt) {
    Scene s = sphere_scene(16);
    s.terms = {false, false, false, true};  // specular only
    const Frame f = render(s);
    int black = 0, bright = 0, inside = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const uint8_t* p = f.img.at(x, y);
            if (p[0] == 51 && p[1] == 51 && p[2] == 51) continue;
            ++inside;
            black += p[0] == 0 && p[1] == 0 && p[2] == 0;
            bright += p[0] > 200;
        }
    EXPECT_GT(black, inside / 2) << "away from the highlight, specular alone is black";
    EXPECT_GT(bright, 10);
    const std::string code = print_code(lower(s)).text;
    EXPECT_NE(code.find("GLfloat material_Kd[] = { 0.00 , 0.00 , 0.00 , 1.00 };"), std::string::npos) << code;
    // The zeroed numbers are not the scene's values, so they are not draggable.
    for (const NumberSpan& sp : print_code(lower(s)).spans) EXPECT_NE(sp.param_path, "material.front.diffuse");
}

TEST(Features, NormalizeRepairsScaledNormals) {
    Scene s = sphere_scene(16);
    s.lights[0].position = {0, 0, 1, 0};
    s.front.specular = {0, 0, 0, 1};
    s.light_model.ambient = {0, 0, 0, 1};
    const uint8_t base = pixel(render(s).img, {kW / 2.f, kH / 2.f})[0];
    s.model_scale = {0.5f, 0.5f, 0.5f};
    const uint8_t shrunk = pixel(render(s).img, {kW / 2.f, kH / 2.f})[0];
    s.normalize = true;
    const uint8_t fixed = pixel(render(s).img, {kW / 2.f, kH / 2.f})[0];
    std::cout << "[normalize] centre red: unit " << int(base) << ", glScalef(0.5) " << int(shrunk)
              << ", with GL_NORMALIZE " << int(fixed) << "\n";
    // glScalef(0.5) makes GL's transformed normals twice as long: the diffuse term doubles.
    EXPECT_GT(shrunk, base + 50);
    EXPECT_NEAR(fixed, base, 1);
}

TEST(Features, InspectorSumsTheReferenceAndMatchesThePixel) {
    for (Shading sh : {Shading::FixedFunction, Shading::Phong}) {
        Scene s = default_scene(Tutor::LightMaterial);
        s.shading = sh;
        s.lights[1] = s.lights[0];
        s.lights[1].position = {2, -1, 1, 1};
        s.lights[1].diffuse = {0.2f, 0.4f, 0.9f, 1};
        s.lights[1].linear_attenuation = 0.3f;
        s.front.emission = {0.05f, 0.02f, 0, 1};
        const Frame f = render(s);
        int checked = 0, worst = 0;
        for (int y = 10; y < kH; y += 9)
            for (int x = 10; x < kW; x += 9) {
                const auto r = inspect_pixel(s, f.mesh, x + 0.5f, y + 0.5f, kW, kH);
                if (!r) {
                    EXPECT_EQ(f.img.at(x, y)[0], 51);
                    continue;
                }
                // The sum of the terms is the equation's colour, clamped.
                glm::vec3 sum = r->at_point.emission + r->at_point.global_ambient;
                for (const auto& l : r->at_point.lights) sum += l.sum;
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(std::clamp(sum[c], 0.0f, 1.0f), r->at_point.color[c], 1e-6f);
                for (int c = 0; c < 3; ++c) {
                    const int d = std::abs(static_cast<int>(std::lround(r->expected[c] * 255)) - f.img.at(x, y)[c]);
                    worst = std::max(worst, d);
                }
                ++checked;
            }
        std::cout << "[inspector] " << (sh == Shading::Phong ? "phong" : "gouraud") << ": " << checked
                  << " pixels, worst |expected - pixel| " << worst << "/255\n";
        EXPECT_GT(checked, 100);
        EXPECT_LE(worst, 2);
    }
}

TEST(Features, BrokenShaderShowsItsLogAndFallsBackToFixedFunction) {
    Scene s = sphere_scene(8);
    OffscreenContext ctx(kW, kH);
    Renderer r;
    r.draw_screen_view(s, {0, 0, kW, kH});
    const Image fixed = ctx.read_pixels();
    ASSERT_NE(r.phong_program(), 0u) << r.phong_log();
    r.set_phong_sources(r.phong_vertex_source(), "#version 120\nvoid main() { gl_FragColor = oops; }\n");
    s.shading = Shading::Phong;
    r.draw_screen_view(s, {0, 0, kW, kH});
    const Image fallback = ctx.read_pixels();
    EXPECT_EQ(r.phong_program(), 0u);
    EXPECT_NE(r.phong_log().find("fragment shader"), std::string::npos) << r.phong_log();
    EXPECT_EQ(max_diff(fixed, fallback), 0);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    r.clear_cache();
}

TEST(Features, SplitViewShowsBothHalves) {
    Scene s = sphere_scene(4);
    const Frame g = render(s);
    s.shading = Shading::Phong;
    const Frame p = render(s);
    s.shading = Shading::Split;
    const Frame split = render(s);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            for (int c = 0; c < 3; ++c)
                ASSERT_EQ(split.img.at(x, y)[c], (x < kW / 2 ? g : p).img.at(x, y)[c]) << x << "," << y;
}

TEST(Features, TwoLightsTeapotPresetHasTheLecturesValues) {
    Scene s = default_scene(Tutor::LightMaterial);
    ASSERT_TRUE(apply_scene_preset(s, "two-lights-teapot"));
    EXPECT_EQ(s.lights[0].position, (Vec4{0.5f, 0, 0, 1}));
    EXPECT_EQ(s.lights[0].specular, (Vec4{1, 0.5f, 0, 1}));
    EXPECT_EQ(s.lights[1].position, (Vec4{0, -0.5f, 0, 1}));
    EXPECT_EQ(s.lights[1].specular, (Vec4{0, 0.5f, 1, 1}));
    EXPECT_EQ(s.front.shininess, 100);
    EXPECT_EQ(s.model.name, "teapot");
    const std::string code = print_code(lower(s)).text;
    EXPECT_NE(code.find("glEnable(GL_LIGHT1);"), std::string::npos);
    EXPECT_NE(code.find("GLfloat light1_pos[] = { 0.00 , -0.50 , 0.00 , 1.00 };"), std::string::npos) << code;
    EXPECT_FALSE(apply_scene_preset(s, "no-such-preset"));
    // Both highlights show on the teapot: an orange one (red well above blue) and a blue one.
    EXPECT_EQ(s.light_space, LightSpace::Eye);
    const Frame f = render(s);
    int orange = 0, blue = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const uint8_t* p = f.img.at(x, y);
            if (p[0] > 200 && p[0] > p[2] + 40) ++orange;
            if (p[2] > 200 && p[2] > p[0] + 40) ++blue;
        }
    EXPECT_GT(orange, 3);
    EXPECT_GT(blue, 3);
    std::printf("[preset] two-lights-teapot: %d orange and %d blue highlight pixels\n", orange, blue);
}

TEST(Features, EveryFeatureIsReachableThroughTheStateFile) {
    const Scene s = scene_from_json(R"({"polygon_mode": "fill_and_line", "shading": "split",
        "terms": {"ambient": false}, "normalize": true, "model_scale": [1, 2, 1],
        "light_space": "object", "shade_model": "flat"})", "f.json", Tutor::LightMaterial);
    EXPECT_EQ(s.polygon_mode, PolygonMode::FillAndLine);
    EXPECT_EQ(s.shading, Shading::Split);
    EXPECT_FALSE(s.terms.ambient);
    EXPECT_TRUE(s.terms.specular);
    EXPECT_TRUE(s.normalize);
    EXPECT_EQ(s.model_scale, (Vec3{1, 2, 1}));
    EXPECT_EQ(s.light_space, LightSpace::Object);
    EXPECT_EQ(s.shade_model, ShadeModel::Flat);
    EXPECT_TRUE(scene_from_json(scene_to_json(s), "g.json", Tutor::LightMaterial) == s);
}
