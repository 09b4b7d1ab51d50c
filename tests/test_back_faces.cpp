// test_back_faces.cpp: when the emulator may leave a model's back faces out
// (core/render/back_faces.h). That the pictures stay Mesa's: test_gl33.cpp (its random scenes
// draw tori culled where these say so, against fixed function drawing every face).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/models/mesh.h"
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
