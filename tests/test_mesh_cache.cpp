// test_mesh_cache.cpp: the renderers keep only the models drawn last (core/render/mesh_cache.h):
// the cache's order and bound, and, under OSMesa, that both renderers stay within it through a
// drag of the tessellation and draw a model dropped from it with the same pixels as before.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/render/gl33.h"
#include "core/render/mesh_cache.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"
#include "core/state/scene.h"

using namespace gt;

TEST(MeshCache, KeepsTheEntriesFoundOrAddedLastAndDropsTheOldest) {
    MeshCache<int> c;
    std::vector<int> dropped;
    const auto drop = [&](int e) { dropped.push_back(e); };
    const size_t n = MeshCache<int>::kCapacity;
    for (size_t i = 0; i < n; ++i) c.add("m" + std::to_string(i), static_cast<int>(i), drop);
    EXPECT_EQ(c.size(), n);
    EXPECT_TRUE(dropped.empty());
    ASSERT_NE(c.find("m0"), nullptr);  // drawn again: now the newest
    EXPECT_EQ(*c.find("m0"), 0);
    c.add("new", 100, drop);
    EXPECT_EQ(c.size(), n);
    EXPECT_EQ(dropped, std::vector<int>{1}) << "m1 was drawn longest ago";
    EXPECT_EQ(c.find("m1"), nullptr);
    EXPECT_NE(c.find("m0"), nullptr);
    c.clear(drop);
    EXPECT_EQ(c.size(), 0u);
    EXPECT_EQ(dropped.size(), n + 1) << "clear drops every entry";
}

namespace {

constexpr int kW = 96, kH = 80;

Scene teapot(int tessellation) {
    Scene s = default_scene(Tutor::LightPosition);
    s.model = ModelChoice{"teapot", tessellation};
    return s;
}

bool same_pixels(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) return false;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int k = 0; k < 3; ++k)
                if (a.at(x, y)[k] != b.at(x, y)[k]) return false;
    return true;
}

// Drags the tessellation from 3 to 24 in one renderer, then draws 3 again (dropped by then).
template <class R>
void drag_the_tessellation(OffscreenContext& ctx, R& r) {
    const Viewport vp{0, 0, kW, kH};
    r.draw_screen_view(teapot(3), vp);
    const Image first = ctx.read_pixels();
    for (int t = 4; t <= 24; ++t) {
        r.draw_screen_view(teapot(t), vp);
        EXPECT_LE(r.cached_models(), 6u) << "tessellation " << t << ": the last six drawn";
    }
    r.draw_screen_view(teapot(3), vp);  // loaded again
    EXPECT_TRUE(same_pixels(ctx.read_pixels(), first));
    // The world view of a teapot drawn meanwhile at another tessellation, then the screen
    // view's again: both still draw.
    r.draw_world_view(teapot(24), vp, WorldCamera{}, 1.2f, true);
    r.draw_screen_view(teapot(3), vp);
    EXPECT_TRUE(same_pixels(ctx.read_pixels(), first));
}

}  // namespace

TEST(MeshCache, TheFixedFunctionRendererKeepsOnlyTheModelsDrawnLast) {
    OffscreenContext ctx(kW, kH);
    Renderer r;
    drag_the_tessellation(ctx, r);
}

TEST(MeshCache, TheEmulatorKeepsOnlyTheModelsDrawnLast) {
    OffscreenContext ctx(kW, kH, GlProfile::Core33);
    Gl33Renderer r;
    ASSERT_TRUE(r.ready()) << r.log();
    drag_the_tessellation(ctx, r);
}
