// test_term_isolation_mtl.cpp: term isolation with a model's own MTL materials (lightposition
// draws an OBJ in its file's materials). Each term alone must be that term only, so the four
// terms alone add up to the whole picture, in both renderers (fixed function, and the GLSL
// emulator the page and `render --pipeline gl33` use); before, an OBJ's materials ignored the
// terms, and "specular alone" was the whole picture.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/lessons/score.h"
#include "core/render/gl33.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"

using namespace gt;

namespace {

constexpr int kSize = 128;

template <typename R>
void check_terms_add_up(R& r, OffscreenContext& ctx, const std::string& model) {
    Scene s = default_scene(Tutor::LightPosition);
    s.model.name = model;
    s.clear_color = {0, 0, 0, 1};  // black: the terms' pictures add up around the model too
    s.light_model.ambient = {0.2f, 0.2f, 0.2f, 1};
    // Dim enough that no vertex saturates: GL clamps each vertex's sum, and a clamped vertex
    // would not be the sum of its terms.
    for (Light& l : s.lights) {
        for (int c = 0; c < 3; ++c) {
            l.diffuse[static_cast<size_t>(c)] *= 0.4f;
            l.specular[static_cast<size_t>(c)] *= 0.4f;
        }
    }
    auto draw = [&](const Scene& sc) {
        r.draw_screen_view(sc, Viewport{0, 0, kSize, kSize});
        return ctx.read_pixels();
    };
    const Image whole = draw(s);
    Image alone[4];
    for (int t = 0; t < 4; ++t) alone[t] = draw(term_alone(s, static_cast<Term>(t)));
    int lit = 0, off = 0, specular_differs = 0;
    for (size_t i = 0; i < whole.rgba.size(); i += 4) {
        bool saturated = false, any = false;
        for (int c = 0; c < 3; ++c) {
            saturated |= whole.rgba[i + c] >= 250;
            any |= whole.rgba[i + c] > 8;
        }
        if (!any || saturated) continue;
        ++lit;
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            int sum = 0;
            for (const Image& a : alone) sum += a.rgba[i + c];
            worst = std::max(worst, std::abs(sum - int(whole.rgba[i + c])));
        }
        off += worst > 4;
        specular_differs += std::abs(int(alone[3].rgba[i]) - int(whole.rgba[i])) > 8;
    }
    ASSERT_GT(lit, kSize * kSize / 20) << model;
    EXPECT_LE(off, lit / 100) << model << ": the four terms alone do not add up to the whole";
    EXPECT_GT(specular_differs, lit / 2) << model << ": the specular term alone is not the whole picture";
}

}  // namespace

TEST(TermIsolationMtl, EachTermAloneIsThatTermWithAModelsOwnMaterialsFixedFunction) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    for (const char* model : {"soccerball", "al"}) check_terms_add_up(r, ctx, model);
    r.clear_cache();
}

TEST(TermIsolationMtl, EachTermAloneIsThatTermWithAModelsOwnMaterialsEmulator) {
    OffscreenContext ctx(kSize, kSize, GlProfile::Core33);
    Gl33Renderer r;
    ASSERT_TRUE(r.ready()) << r.log();
    for (const char* model : {"soccerball", "al"}) check_terms_add_up(r, ctx, model);
    r.clear_cache();
}
