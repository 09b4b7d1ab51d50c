// test_world_detail.cpp: the world view draws a small model with fewer triangles
// (world_view_tessellation, core/render/views.h): how many, and that the world view's pixels
// are those of that tessellation, under OSMesa.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/render/views.h"
#include "core/state/scene.h"

using namespace gt;

namespace {

// lightposition's world view at 1280x800 is 640x520.
constexpr Viewport kWorld{0, 0, 640, 520};

Scene teapot(int tessellation) {
    Scene s = default_scene(Tutor::LightPosition);
    s.model = ModelChoice{"teapot", tessellation};
    return s;
}

}  // namespace

TEST(WorldViewDetail, ASmallModelIsDrawnWithFewerTriangles) {
    const WorldCamera cam;  // distance 14: the teapot's half-size is 45 pixels of the 520
    EXPECT_EQ(world_view_tessellation(teapot(28), kWorld, cam), 10);
    EXPECT_EQ(world_view_tessellation(teapot(64), kWorld, cam), 23);
    EXPECT_EQ(world_view_tessellation(teapot(3), kWorld, cam), 3) << "never more than the scene's own";
    EXPECT_EQ(world_view_tessellation(teapot(28), {0, 0, 640, 130}, cam), 4) << "four at the least";
    // Zoomed in (the wheel) to a half-size of 128 pixels and more: the scene's own.
    WorldCamera near = cam;
    near.distance = 4.5f;
    EXPECT_EQ(world_view_tessellation(teapot(28), kWorld, near), 28);
    // glScalef's largest factor makes it larger.
    Scene big = teapot(28);
    big.model_scale = {1, 3, 1};
    EXPECT_EQ(world_view_tessellation(big, kWorld, cam), 28);
    // GLUT's torus (its outer radius 1, 45 pixels there): a ring of m sides strays
    // 45 (1 - cos(pi / m)) pixels from the circle, under half a pixel from 22 sides. Fewer
    // asked for are drawn as they are; zoomed in, the scene's own.
    Scene torus = teapot(28);
    torus.model = ModelChoice{"torus", 28};
    EXPECT_EQ(world_view_tessellation(torus, kWorld, cam), 22);
    torus.model.tessellation = 12;
    EXPECT_EQ(world_view_tessellation(torus, kWorld, cam), 12);
    torus.model.tessellation = 28;
    EXPECT_EQ(world_view_tessellation(torus, kWorld, near), 28);
    // A file's model is drawn as it is.
    Scene al = teapot(28);
    al.model = ModelChoice{"al", 28};
    EXPECT_EQ(world_view_tessellation(al, kWorld, cam), 28);
}

TEST(WorldViewDetail, TheWorldViewShowsThatTessellationsPixels) {
    constexpr int w = 320, h = 260;
    OffscreenContext ctx(w, h);
    Renderer r;
    const WorldCamera cam;
    const int lod = world_view_tessellation(teapot(28), {0, 0, w, h}, cam);
    ASSERT_LT(lod, 28);
    auto world = [&](const Scene& s, const WorldCamera& c) {
        r.draw_world_view(s, {0, 0, w, h}, c, 1.25f, true);
        return ctx.read_pixels();
    };
    auto differing = [](const Image& a, const Image& b) {
        long n = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x)
                for (int k = 0; k < 3; ++k)
                    if (a.at(x, y)[k] != b.at(x, y)[k]) {
                        ++n;
                        break;
                    }
        return n;
    };
    // Another scene tessellation drawn at the same one there: the same pixels, so neither
    // is drawn with its own.
    int other = 27;
    while (other > 1 && world_view_tessellation(teapot(other - 1), {0, 0, w, h}, cam) == lod) --other;
    ASSERT_EQ(world_view_tessellation(teapot(other), {0, 0, w, h}, cam), lod);
    EXPECT_EQ(differing(world(teapot(28), cam), world(teapot(other), cam)), 0) << lod << " " << other;
    // A tessellation drawn as a coarser one there differs.
    EXPECT_GT(differing(world(teapot(28), cam), world(teapot(lod - 1), cam)), 0);
    // Zoomed in, the scene's own: 28 and that coarser one differ.
    WorldCamera near = cam;
    near.distance = 2.5f;
    EXPECT_GT(differing(world(teapot(28), near), world(teapot(lod), near)), 50);
    // GLUT's torus too: drawn there with the sides its size needs, which differ close up.
    Scene torus = teapot(28);
    torus.model = ModelChoice{"torus", 28};
    Scene coarse = torus;
    coarse.model.tessellation = world_view_tessellation(torus, {0, 0, w, h}, cam);
    ASSERT_LT(coarse.model.tessellation, 28);
    EXPECT_EQ(differing(world(torus, cam), world(coarse, cam)), 0) << coarse.model.tessellation;
    EXPECT_GT(differing(world(torus, near), world(coarse, near)), 50);
}
