// test_inspector.cpp: the lighting inspector against the pixels GL draws. With per-pixel Phong
// the picture is the equation at each pixel, so what the inspector reports there must be what
// OSMesa put on screen, in every light space (the light given before gluLookAt, after it, or
// under the model's rotation), for every built-in model and every kind of light.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "core/render/execute.h"
#include "core/lighting/inspector.h"
#include "core/models/mesh.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/state/state_json.h"
#include "test_helpers.h"

using namespace gt;

namespace {

constexpr int kW = 128, kH = 128;

const char* space_name(LightSpace ls) {
    switch (ls) {
    case LightSpace::World: return "world";
    case LightSpace::Eye: return "eye";
    case LightSpace::Object: return "object";
    }
    return "?";
}

// A light given as a world-space place (aimed at the origin for a spotlight), written in the
// coordinates its light space reads: eye coordinates for an eye-space light, so the light is
// near the model in every space and the picture is not black.
void place_light(Scene& s, int i, const glm::vec4& world_pos, bool spot) {
    Light& l = s.lights[static_cast<size_t>(i)];
    glm::vec4 p = world_pos;
    glm::vec3 dir = -glm::vec3(world_pos);
    if (s.light_space == LightSpace::Eye) {
        const glm::mat4 view = view_matrix(s.camera);
        p = view * p;
        dir = glm::mat3(view) * dir;
    }
    l.enabled = true;
    l.position = {p.x, p.y, p.z, p.w};
    if (spot) {
        l.spot_direction = {dir.x, dir.y, dir.z};
        // A wide cone with a steep exponent: the pool fades to nothing long before the cutoff,
        // so no sample sits on a hard edge where one ulp decides between lit and unlit.
        l.spot_cutoff = 40;
        l.spot_exponent = 60;
    }
}

// Three lights (positional with attenuation, directional, spotlight), a specular front and a
// different back material, the camera off every axis, the model turned.
Scene inspector_scene(LightSpace space, const std::string& model, int variant, std::mt19937& rng) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.shading = Shading::Phong;
    s.light_space = space;
    s.model = {model, model == "teapot" ? 8 : model == "icosahedron" ? 33 : 16};
    s.camera.eye = {1.2f, 1.5f, 3.4f};
    s.camera.center = {0, 0, 0};
    s.camera.up = {0, 1, 0};
    s.camera.znear = 0.5f;
    s.camera.zfar = 10;
    for (Light& l : s.lights) l = Light{};
    place_light(s, 0, {1.8f, 2.2f, 2.4f, 1}, false);
    s.lights[0].diffuse = {0.55f, 0.5f, 0.45f, 1};
    s.lights[0].specular = {0.6f, 0.6f, 0.6f, 1};
    s.lights[0].ambient = {0.05f, 0.05f, 0.05f, 1};
    s.lights[0].linear_attenuation = 0.15f;
    s.lights[0].quadratic_attenuation = 0.02f;
    place_light(s, 1, {-1.5f, 0.6f, 1.0f, 0}, false);
    s.lights[1].diffuse = {0.15f, 0.2f, 0.45f, 1};
    s.lights[1].specular = {0.3f, 0.3f, 0.5f, 1};
    place_light(s, 2, {0.4f, -1.6f, 2.6f, 1}, true);
    s.lights[2].diffuse = {0.6f, 0.35f, 0.1f, 1};
    s.lights[2].specular = {0.5f, 0.4f, 0.2f, 1};
    s.front.ambient = {0.25f, 0.2f, 0.15f, 1};
    s.front.diffuse = {0.7f, 0.6f, 0.5f, 1};
    s.front.specular = {0.5f, 0.5f, 0.5f, 1};
    s.front.emission = {0.02f, 0.01f, 0, 1};
    s.front.shininess = 30;
    s.back.ambient = {0.1f, 0.2f, 0.3f, 1};
    s.back.diffuse = {0.3f, 0.6f, 0.8f, 1};
    s.back.specular = {0.4f, 0.4f, 0.4f, 1};
    s.back.shininess = 20;
    s.light_model.ambient = {0.1f, 0.1f, 0.1f, 1};
    s.light_model.local_viewer = variant % 2 == 1;
    s.light_model.two_side = variant >= 1;
    // Turned by a different angle each time; the plane shows its back to the camera.
    auto angle = [&rng] { return static_cast<float>(rng() % 1200) / 10.0f - 60.0f; };
    s.rotation = {angle(), angle(), angle()};
    if (model == "plane") s.rotation = {150 + angle() / 6, angle() / 3, 0};
    return s;
}

struct Tally {
    int points = 0, back = 0, worst = 0;
};

// How far, in window pixels, the sample lies from the nearest edge of the triangle the ray hit.
// Mesa snaps vertices to 1/256 pixel, so within a hair of an edge the rasterizer may give the
// pixel to the neighbour; with flat facets (cube, icosahedron) that is another normal.
float edge_distance(const Scene& s, const Mesh& m, const Inspection& at) {
    const glm::mat4 pvm =
        projection_matrix(s.camera, static_cast<float>(kW) / kH) * view_matrix(s.camera) * model_matrix(s);
    glm::vec2 w[3];
    for (int k = 0; k < 3; ++k) {
        const uint32_t i = m.indices[static_cast<size_t>(at.triangle) * 3 + static_cast<size_t>(k)];
        const glm::vec4 c = pvm * glm::vec4(m.positions[i * 3], m.positions[i * 3 + 1], m.positions[i * 3 + 2], 1);
        w[k] = {(c.x / c.w * 0.5f + 0.5f) * kW, (c.y / c.w * 0.5f + 0.5f) * kH};
    }
    const glm::vec2 e1 = w[1] - w[0], e2 = w[2] - w[0];
    const float area2 = std::abs(e1.x * e2.y - e1.y * e2.x);
    float d = std::numeric_limits<float>::infinity();
    for (int k = 0; k < 3; ++k)
        d = std::min(d, at.barycentric[k] * area2 / glm::length(w[(k + 2) % 3] - w[(k + 1) % 3]));
    return d;
}

}  // namespace

// The check, from inside: for every light space, the inspector's equation at each hit
// pixel against the Phong pixel OSMesa drew there.
TEST(Inspector, AgreesWithPhongPixelsInEveryLightSpace) {
    std::mt19937 rng(11);
    std::map<LightSpace, Tally> tally;
    int misses_on_model = 0, hits_on_background = 0, on_edges = 0;
    for (LightSpace space : {LightSpace::World, LightSpace::Eye, LightSpace::Object}) {
        for (const std::string& model : builtin_model_names()) {
            for (int variant = 0; variant < 3; ++variant) {
                const Scene s = inspector_scene(space, model, variant, rng);
                OffscreenContext ctx(kW, kH);
                Renderer r;
                const Mesh mesh = r.mesh(s.model);
                r.draw_screen_view(s, {0, 0, kW, kH});
                ASSERT_NE(r.phong_program(), 0u) << r.phong_log();
                const Image img = ctx.read_pixels();
                ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
                r.clear_cache();
                Tally& t = tally[space];
                for (int y = 3; y < kH; y += 7)
                    for (int x = 3; x < kW; x += 7) {
                        const uint8_t* px = img.at(x, y);
                        const bool background = px[0] == 51 && px[1] == 51 && px[2] == 51;
                        const auto at = inspect_pixel(s, mesh, x + 0.5f, y + 0.5f, kW, kH);
                        if (!at) {
                            misses_on_model += !background;
                            continue;
                        }
                        if (background) {
                            ++hits_on_background;
                            continue;
                        }
                        int d = 0;
                        for (int c = 0; c < 3; ++c)
                            d = std::max(d, std::abs(static_cast<int>(std::lround(at->expected[c] * 255)) - px[c]));
                        // Excused only where the rasterizer's choice of triangle is ambiguous.
                        if (d > 1 && edge_distance(s, mesh, *at) < 1.0f / 64) {
                            ++on_edges;
                            continue;
                        }
                        EXPECT_LE(d, 1) << space_name(space) << " " << model << " variant " << variant << " pixel "
                                        << x << "," << y << (at->front_facing ? " front" : " back") << ": inspector ("
                                        << at->expected.r * 255 << ", " << at->expected.g * 255 << ", "
                                        << at->expected.b * 255 << "), pixel (" << int(px[0]) << ", " << int(px[1])
                                        << ", " << int(px[2]) << ")";
                        t.worst = std::max(t.worst, d);
                        ++t.points;
                        t.back += !at->front_facing;
                    }
            }
        }
    }
    int total = 0;
    for (const auto& [space, t] : tally) {
        std::cout << "[inspector vs phong] light_space " << space_name(space) << ": " << t.points << " points ("
                  << t.back << " on back faces), worst |inspector - pixel| " << t.worst << "/255\n";
        EXPECT_GE(t.points, 300) << space_name(space);
        EXPECT_GT(t.back, 10) << space_name(space) << ": the plane's back must be sampled";
        EXPECT_LE(t.worst, 1) << space_name(space);
        total += t.points;
    }
    std::cout << "[inspector vs phong] " << total << " points; left out: " << on_edges
              << " different and within 1/64 pixel of a triangle edge, " << misses_on_model << " drawn but missed by the ray, "
              << hits_on_background << " hit by the ray but not drawn\n";
    // The ray and the rasterizer may disagree about a pixel whose centre is on the silhouette or
    // on an edge between facets; more than a handful would mean the inspector looks at the
    // wrong place.
    EXPECT_LE(misses_on_model + hits_on_background + on_edges, total / 200);
}

// The traced state is GL's own: read back with glGetLightfv after the screen view's list ran,
// every enabled light's eye-space position and spot direction equal what eye_lights() reports,
// and the matrices left in effect are the traced ones.
TEST(Inspector, TracedLightsAreWhatGlHolds) {
    std::mt19937 rng(5);
    for (LightSpace space : {LightSpace::World, LightSpace::Eye, LightSpace::Object}) {
        const Scene s = inspector_scene(space, "sphere", 2, rng);
        OffscreenContext ctx(64, 64);
        Renderer r;
        // draw_screen_view restores GL's state afterwards; run the list by hand to read it.
        execute(Renderer::screen_calls(s, {0, 0, 64, 64}));
        const auto traced = eye_lights(s);
        for (int i = 0; i < kMaxLights; ++i) {
            if (!s.lights[static_cast<size_t>(i)].enabled) continue;
            GLfloat pos[4], dir[3];
            glGetLightfv(GL_LIGHT0 + i, GL_POSITION, pos);
            glGetLightfv(GL_LIGHT0 + i, GL_SPOT_DIRECTION, dir);
            for (int k = 0; k < 4; ++k)
                EXPECT_NEAR(traced[static_cast<size_t>(i)].position[k], pos[k], 1e-5f)
                    << space_name(space) << " light " << i << " position[" << k << "]";
            if (!s.lights[static_cast<size_t>(i)].is_spot()) continue;
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(traced[static_cast<size_t>(i)].spot_direction[k], dir[k], 1e-5f)
                    << space_name(space) << " light " << i << " spot_direction[" << k << "]";
            }
        }
        // And the matrices the inspector casts its ray with are the ones the model was drawn with.
        const TracedGlState traced_gl = trace_gl_state(Renderer::screen_calls(s, {0, 0, 64, 64}));
        GLfloat modelview[16], projection[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, modelview);
        glGetFloatv(GL_PROJECTION_MATRIX, projection);
        for (int k = 0; k < 16; ++k) {
            EXPECT_NEAR(traced_gl.modelview[k / 4][k % 4], modelview[k], 1e-5f) << space_name(space) << " " << k;
            EXPECT_NEAR(traced_gl.projection[k / 4][k % 4], projection[k], 1e-5f) << space_name(space) << " " << k;
        }
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
}

// From outside, as the issue measured it: `gltutor inspect` on a state whose light moves with
// the object reports the colour that is on screen.
TEST(Inspector, CommandLineInspectIsRightForALightThatMovesWithTheObject) {
    using namespace gt::test;
    std::mt19937 rng(3);
    Scene s = inspector_scene(LightSpace::Object, "sphere", 0, rng);
    s.camera.eye = {0.7f, 0.9f, 2.1f};  // the sphere fills the middle of the view
    const std::string path = temp_dir() + "/object-light.json";
    write_text(path, scene_to_json(s));
    int hits = 0;
    for (int y = 50; y <= 110; y += 20)
        for (int x = 50; x <= 110; x += 20) {
            const RunResult r = run("env -u DISPLAY " + gltutor() + " inspect --state " + path +
                                    " --size 160x160 --at " + std::to_string(x) + "," + std::to_string(y));
            ASSERT_EQ(r.status, 0) << r.err;
            const auto j = nlohmann::json::parse(r.out);
            ASSERT_TRUE(j["hit"].get<bool>()) << "pixel " << x << "," << y;
            ++hits;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(j["equation"][c].get<double>(), j["screen"][c].get<double>(), 1.0 / 255 + 1e-6)
                    << "pixel " << x << "," << y << "\n" << r.out;
        }
    EXPECT_EQ(hits, 16);
}

// The world view's markers (and the window's labels beside them) come from the same traced
// list: each is where the lighting says the light is, in every light space.
TEST(Inspector, WorldViewMarkersAreWhereTheLightingPutsTheLights) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.camera.eye = {1, 2, 3};
    s.rotation = {0, 90, 0};
    s.lights[0].position = {0, 2.5f, 1.5f, 1};
    const glm::vec3 given(0, 2.5f, 1.5f);
    s.light_space = LightSpace::World;
    const glm::vec3 world = light_marker_position(s, 0);
    s.light_space = LightSpace::Eye;
    const glm::vec3 eye = light_marker_position(s, 0);
    s.light_space = LightSpace::Object;
    const glm::vec3 object = light_marker_position(s, 0);
    const glm::vec3 from_eye = glm::vec3(glm::inverse(view_matrix(s.camera)) * glm::vec4(given, 1));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(world[k], given[k], 1e-5f);
        EXPECT_NEAR(eye[k], from_eye[k], 1e-5f);
        EXPECT_NEAR(object[k], glm::vec3(1.5f, 2.5f, 0)[k], 1e-5f) << "glRotatef(90, 0, 1, 0) takes +z to +x";
    }
    // And the marker is drawn there.
    OffscreenContext ctx(320, 240);
    Renderer r;
    WorldCamera cam;
    r.draw_world_view(s, {0, 0, 320, 240}, cam);
    const Image img = ctx.read_pixels();
    r.clear_cache();
    const glm::vec4 c = cam.projection(320.0f / 240) * cam.view() * glm::vec4(object, 1);
    const int x = static_cast<int>((c.x / c.w * 0.5f + 0.5f) * 320), y = static_cast<int>((0.5f - c.y / c.w * 0.5f) * 240);
    const glm::vec3 want = light_marker_colour(s.lights[0]) * 255.0f;
    const uint8_t* px = img.at(x + 3, y);  // beside the drop line through the marker's centre
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(px[k], want[k], 2) << "marker at " << x << "," << y;
}
