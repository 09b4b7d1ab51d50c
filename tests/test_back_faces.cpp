// test_back_faces.cpp: when the emulator may leave a model's back faces out
// (core/render/back_faces.h). That the pictures stay Mesa's: test_gl33.cpp (its random scenes
// draw tori culled where these say so, against fixed function drawing every face).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <set>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/models/mesh.h"
#include "core/models/vertex_order.h"
#include "core/render/back_faces.h"
#include "core/render/execute.h"
#include "core/render/views.h"
#include "core/state/scene.h"

using namespace gt;

TEST(BackFaces, GlutsTorusIsAClosedSurfaceTheOpenOrSplitModelsAreNot) {
    for (const int n : {3, 8, 28, 64}) EXPECT_TRUE(closed_surface(make_builtin_model("torus", n))) << n;
    EXPECT_FALSE(closed_surface(make_builtin_model("teapot", 8))) << "open at the spout and under the lid";
    EXPECT_FALSE(closed_surface(make_builtin_model("cube", 1))) << "each face has vertices of its own";
    Mesh inside_out = make_builtin_model("torus", 8);
    for (size_t t = 0; t + 2 < inside_out.indices.size(); t += 3) std::swap(inside_out.indices[t], inside_out.indices[t + 1]);
    EXPECT_FALSE(closed_surface(inside_out)) << "wound clockwise from outside";
    Mesh holed = make_builtin_model("torus", 8);
    holed.indices.resize(holed.indices.size() - 3);  // one triangle gone
    EXPECT_FALSE(closed_surface(holed));
    EXPECT_FALSE(closed_surface(Mesh{}));
    EXPECT_EQ(mesh_box(make_builtin_model("torus", 8)).hi.x, 1.0f) << "the box the emulator tests";
    Mesh stray = make_builtin_model("torus", 8);
    stray.indices[0] = 1000000;  // no such vertex
    EXPECT_FALSE(closed_surface(stray));
}

namespace {

constexpr Viewport kView{0, 0, 640, 480};
const Box kBox{{-1, -1, -0.25f}, {1, 1, 0.25f}};  // the torus's

// The matrices the screen view draws the model under.
TracedGlState drawn(const Scene& s) { return trace_gl_state(screen_calls(s, kView)); }

}  // namespace

TEST(BackFaces, HiddenForTheTutorsTorusNotWhenMirroredCutOrSeenFromInside) {
    const Scene s = default_scene(Tutor::LightMaterial);
    ASSERT_TRUE(drawn(s).draws_model);
    const auto hidden = [](const Scene& x) {
        const TracedGlState st = drawn(x);
        return back_faces_hidden(kBox, st.modelview, st.projection);
    };
    EXPECT_TRUE(hidden(s));
    const float eye_distance = glm::length(glm::vec3(s.camera.eye[0], s.camera.eye[1], s.camera.eye[2]));
    Scene mirrored = s;  // a mirroring glScalef: the front faces turn clockwise on screen
    mirrored.model_scale = {-1, 1, 1};
    EXPECT_FALSE(hidden(mirrored));
    Scene cut = s;  // the near plane through the model: its inside shows through the cut
    cut.camera.znear = eye_distance;
    EXPECT_FALSE(hidden(cut));
    Scene inside = s;  // the eye inside the box
    inside.camera.eye = {0.1f, 0.1f, 0.1f};
    inside.camera.znear = 0.01f;
    EXPECT_FALSE(hidden(inside));
    Scene far = s;  // beyond the far plane in part
    far.camera.zfar = eye_distance;
    EXPECT_FALSE(hidden(far));
}

TEST(BackFaces, OnlyUnderProjectionsWhereCounterClockwiseIsFront) {
    const glm::mat4 mv = glm::translate(glm::mat4(1), glm::vec3(0, 0, -5));
    EXPECT_TRUE(back_faces_hidden(kBox, mv, glm::perspective(glm::radians(45.0f), 1.3f, 1.0f, 20.0f)));
    EXPECT_TRUE(back_faces_hidden(kBox, mv, glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 1.0f, 20.0f)));
    EXPECT_TRUE(back_faces_hidden(kBox, mv, glm::frustum(-0.5f, 1.0f, -0.4f, 0.6f, 1.0f, 20.0f)));
    // Flipped on screen (a negative width), or with the depth axis the other way.
    EXPECT_FALSE(back_faces_hidden(kBox, mv, glm::ortho(2.0f, -2.0f, -2.0f, 2.0f, 1.0f, 20.0f)));
    EXPECT_FALSE(back_faces_hidden(kBox, mv, glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, -1.0f, -20.0f)));
    // Rotated within the projection.
    EXPECT_FALSE(back_faces_hidden(
        kBox, mv, glm::rotate(glm::mat4(1), 0.3f, glm::vec3(0, 0, 1)) * glm::perspective(0.8f, 1.0f, 1.0f, 20.0f)));
}

// The triangles kept are every one facing the eye (by exact arithmetic, without rounding's
// slack) and few more: the rest are back faces GL would cull. Fewer vertices are then shaded
// in SwiftShader's cache model (vertex_order.h). That GL draws the same picture with them
// left out: test_gl33.cpp's random scenes (tori drawn so, against Mesa drawing every face).
TEST(BackFaces, FacingTrianglesAreTheFrontOnesAndHalveTheTorussShaderRuns) {
    const Scene s = default_scene(Tutor::LightMaterial);
    const TracedGlState st = drawn(s);
    const Mesh m = make_builtin_model("torus", 28);
    const std::vector<uint32_t> ordered = order_for_vertex_cache(m.indices, 0, m.indices.size());
    const glm::mat4 mvp = st.projection * st.modelview;
    const std::vector<uint32_t> kept = facing_triangles(m, ordered, 0, ordered.size(), mvp, kView.width, kView.height);
    ASSERT_EQ(kept.size() % 3, 0u);
    const auto window = [&](uint32_t v) {
        const glm::dvec4 c = glm::dmat4(mvp) * glm::dvec4(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2], 1);
        return glm::dvec2((c.x / c.w + 1) * 0.5 * kView.width, (c.y / c.w + 1) * 0.5 * kView.height);
    };
    const auto front = [&](const uint32_t* t) {
        const glm::dvec2 a = window(t[0]), b = window(t[1]), c = window(t[2]);
        return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0;
    };
    std::set<std::array<uint32_t, 3>> in_kept;
    for (size_t t = 0; t < kept.size(); t += 3) in_kept.insert({kept[t], kept[t + 1], kept[t + 2]});
    size_t fronts = 0;
    for (size_t t = 0; t < ordered.size(); t += 3) {
        if (!front(&ordered[t])) continue;
        ++fronts;
        EXPECT_TRUE(in_kept.count({ordered[t], ordered[t + 1], ordered[t + 2]})) << "front triangle " << t / 3 << " left out";
    }
    // In the order given: each kept triangle after the one before it in `ordered`.
    size_t at = 0;
    for (size_t t = 0; t < kept.size(); t += 3) {
        while (at < ordered.size() && !std::equal(kept.begin() + t, kept.begin() + t + 3, ordered.begin() + at)) at += 3;
        ASSERT_LT(at, ordered.size()) << "kept triangle " << t / 3 << " out of order";
    }
    const size_t back_kept = kept.size() / 3 - fronts;
    EXPECT_LE(back_kept, fronts / 20) << "at most a few back faces kept (those nearly edge-on)";
    EXPECT_GT(fronts, ordered.size() / 3 / 3) << "the torus is seen";
    const size_t before = vertex_shader_runs(ordered, 0, ordered.size()), after = vertex_shader_runs(kept, 0, kept.size());
    std::cout << "[back faces] torus 28, lightmaterial's screen view: " << fronts << " front of " << ordered.size() / 3
              << " triangles, " << back_kept << " back ones kept; vertex shader runs " << before << " -> " << after << "\n";
    EXPECT_LT(after, before * 3 / 4);
}

// A triangle turned clockwise by less than the rasteriser's rounding of its corners may be
// drawn as a front face (its corners snapped to the pixel grid): it is kept. One clearly
// clockwise is not; nor are those left out when a vertex is behind the eye.
TEST(BackFaces, FacingTrianglesKeepTheOnesRoundingCouldTurn) {
    Mesh m;
    // In a 100x100 viewport under the identity, x and y in [-1, 1] span 100 pixels.
    m.positions = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0, 0.5f, 0,  // counter-clockwise: front
                   -0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, -0.5f + 0.001f, 0};  // a sliver
    m.indices = {0, 1, 2, 0, 2, 1, 3, 5, 4, 3, 4, 5};
    m.groups = {MeshGroup{0, 12, "", std::nullopt}};
    const std::vector<uint32_t> kept = facing_triangles(m, m.indices, 0, m.indices.size(), glm::mat4(1), 100, 100);
    EXPECT_EQ(kept, (std::vector<uint32_t>{0, 1, 2, 3, 5, 4, 3, 4, 5}))
        << "the front face, and the sliver both ways (0.05 px high); not the clockwise one";
    EXPECT_EQ(facing_triangles(m, m.indices, 6, 6, glm::mat4(1), 100, 100), (std::vector<uint32_t>{3, 5, 4, 3, 4, 5}))
        << "from `first`, `count` indices";
    glm::mat4 behind(1);
    behind[3][3] = -1;  // every w negative
    EXPECT_EQ(facing_triangles(m, m.indices, 0, m.indices.size(), behind, 100, 100), m.indices);
}
