// test_lessons_coverage.cpp: the score's coverage mask (which pixels the model covers) drawn
// twice over two clear colours (core/lessons/score.h, render_scored) is exactly the depth
// buffer's mask (depth < 1), the method the desktop used before and WebGL 2 cannot read: on the
// teapot, an OBJ model, a spotlight that leaves most of the model pure black over a black clear
// colour, two-sided lighting seen from inside, a wireframe, per-pixel Phong and every exercise
// of lecture11, with both renderers (fixed function and the emulator the web page draws with).
// And the test can fail: a renderer that ignores the clear colour, two clear colours too close
// for 8 bits, or one render compared with the clear colour each give another mask.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/lessons/lesson.h"
#include "core/lessons/score.h"
#include "core/render/gl33.h"
#include "core/render/offscreen.h"
#include "core/render/render.h"

using namespace gt;

namespace {

constexpr int kSize = 96;

// The oracle: the depth buffer of what was drawn last, 1 where a fragment was written (its
// depth is below the cleared 1.0), top row first as ScoredView::covered.
std::vector<uint8_t> depth_coverage(int width, int height) {
    std::vector<float> depth(static_cast<size_t>(width) * height);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    std::vector<uint8_t> covered(depth.size());
    for (int y = 0; y < height; ++y) {
        const float* row = &depth[static_cast<size_t>(height - 1 - y) * width];
        for (int x = 0; x < width; ++x) covered[static_cast<size_t>(y) * width + x] = row[x] < 1.0f ? 1 : 0;
    }
    return covered;
}

size_t mismatches(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

size_t count(const std::vector<uint8_t>& mask) {
    size_t n = 0;
    for (auto c : mask) n += c;
    return n;
}

struct Named {
    std::string name;
    Scene scene;
};

Scene teapot() {
    Scene s = default_scene(Tutor::LightMaterial);
    s.model = {"teapot", 12};
    s.rotation = {15, -25, 0};
    return s;
}

// A narrow spotlight on the teapot, no ambient anywhere, over black: most of the model is drawn
// exactly in the clear colour, which a coverage by colour alone would miss.
Scene dark_spotlight() {
    Scene s = teapot();
    s.clear_color = {0, 0, 0, 1};
    s.light_model.ambient = {0, 0, 0, 1};
    s.front.ambient = {0, 0, 0, 1};
    for (Light& l : s.lights) l.ambient = {0, 0, 0, 1};
    Light& l = s.lights[0];
    l.enabled = true;
    l.position = {0, 0, 2, 1};
    l.spot_direction = {0, 0, -1};
    l.spot_cutoff = 12;
    l.spot_exponent = 10;
    return s;
}

// Two-sided lighting: the teapot tipped towards a close camera, so that the inside of the spout
// and the lid's edge show back faces, lit with the back material.
Scene two_sided() {
    Scene s = teapot();
    s.light_model.two_side = true;
    s.back.diffuse = {0.1f, 0.7f, 0.2f, 1};
    s.back.ambient = {0, 0, 0, 1};
    s.rotation = {70, 0, 0};
    s.camera.eye = {0, 0, 1.6f};
    s.camera.znear = 0.1f;
    return s;
}

std::vector<Named> scenes() {
    std::vector<Named> out;
    out.push_back({"teapot", teapot()});
    Scene al = default_scene(Tutor::LightMaterial);
    al.model = {"al", 1};
    out.push_back({"al.obj", al});
    out.push_back({"soccerball.obj", [] {
                       Scene s = default_scene(Tutor::LightPosition);
                       s.model = {"soccerball", 1};
                       return s;
                   }()});
    out.push_back({"dark spotlight", dark_spotlight()});
    for (Term t : kAllTerms) out.push_back({std::string("dark spotlight, ") + term_name(t) + " alone", term_alone(dark_spotlight(), t)});
    out.push_back({"two-sided", two_sided()});
    Scene wire = teapot();
    wire.polygon_mode = PolygonMode::Line;
    out.push_back({"wireframe", wire});
    Scene lecture = teapot();
    lecture.polygon_mode = PolygonMode::FillAndLine;
    lecture.shading = Shading::Phong;
    out.push_back({"fill and line, Phong", lecture});
    Scene white = teapot();
    white.clear_color = {1, 1, 1, 1};
    white.front.emission = {1, 1, 1, 1};  // the model itself white on white
    out.push_back({"white on white", white});
    for (const LessonStep& st : load_lesson("lecture11").steps)
        if (st.is_exercise()) {
            out.push_back({st.title + " (start)", st.state});
            out.push_back({st.title + " (target)", *st.target});
        }
    return out;
}

// Every scene's two-clear coverage against its depth buffer, with one renderer in its context.
template <class R>
void expect_depth_masks(R& r) {
    for (const Named& n : scenes()) {
        const ScoredView v = render_scored(r, n.scene, kSize, kSize);
        const std::vector<uint8_t> depth = depth_coverage(kSize, kSize);  // of the second draw: same geometry
        EXPECT_EQ(mismatches(v.covered, depth), 0u) << n.name;
        // Not a trivial scene: the model covers some pixels, the clear colour others (the spot
        // step's plane fills the view, the wireframe only a little of it).
        EXPECT_GT(count(depth), 30u) << n.name;
    }
}

}  // namespace

TEST(LessonCoverage, TheSecondClearColourDiffersInEveryChannel) {
    for (const Vec4& c : {Vec4{0.2f, 0.2f, 0.2f, 1}, Vec4{0, 0, 0, 1}, Vec4{1, 1, 1, 0.5f}, Vec4{0.49f, 0.5f, 0.51f, 1}}) {
        const Vec4 o = coverage_clear_color(c);
        for (int i = 0; i < 3; ++i) EXPECT_GE(std::abs(o[i] - c[i]), 0.49f) << i;
        EXPECT_EQ(o[3], c[3]);
    }
}

TEST(LessonCoverage, TwoClearColoursGiveTheDepthMaskWithFixedFunction) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    expect_depth_masks(r);
    r.clear_cache();
}

TEST(LessonCoverage, TwoClearColoursGiveTheDepthMaskWithTheEmulator) {
    OffscreenContext ctx(kSize, kSize, GlProfile::Core33);
    Gl33Renderer r;
    ASSERT_TRUE(r.ready()) << r.log();
    expect_depth_masks(r);
    r.clear_cache();
}

// Blending left on by the caller (the window's UI may) with a half-transparent material would mix
// the model with each clear colour; render_scored draws without it, and puts it back.
TEST(LessonCoverage, BlendingLeftOnDoesNotChangeTheMask) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    Scene s = teapot();
    s.front.diffuse[3] = 0.5f;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const ScoredView v = render_scored(r, s, kSize, kSize);
    EXPECT_EQ(mismatches(v.covered, depth_coverage(kSize, kSize)), 0u);
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    glDisable(GL_BLEND);
    r.clear_cache();
}

// The equality above is not met by accident: three broken coverages each give another mask.
TEST(LessonCoverage, BrokenCoveragesDoNotGiveTheDepthMask) {
    OffscreenContext ctx(kSize, kSize);
    Renderer r;
    const Scene spot = dark_spotlight();

    // A renderer that clears with a colour of its own, whatever the scene says: both pictures
    // are equal everywhere, and everything reads as covered.
    const ScreenViewDraw deaf = [&r](const Scene& s, const Viewport& vp) {
        Scene t = s;
        t.clear_color = {0.2f, 0.2f, 0.2f, 1};
        r.draw_screen_view(t, vp);
    };
    const ScoredView deaf_view = render_scored(deaf, spot, kSize, kSize);
    const std::vector<uint8_t> depth = depth_coverage(kSize, kSize);
    EXPECT_GT(mismatches(deaf_view.covered, depth), depth.size() / 4);

    // Two clear colours less than 1/255 apart: equal after rounding, so the clear colour's
    // pixels read as covered too.
    r.draw_screen_view(spot, {0, 0, kSize, kSize});
    const Image first = read_gl_pixels(kSize, kSize);
    Scene near = spot;
    near.clear_color = {0.001f, 0.001f, 0.001f, 1};
    r.draw_screen_view(near, {0, 0, kSize, kSize});
    EXPECT_GT(mismatches(coverage_of_two_clears(first, read_gl_pixels(kSize, kSize)), depth), depth.size() / 4);

    // One render, covered where a pixel is not the clear colour: the spot's dark model is lost.
    std::vector<uint8_t> by_colour(depth.size());
    for (size_t i = 0; i < by_colour.size(); ++i)
        by_colour[i] = first.rgba[i * 4] || first.rgba[i * 4 + 1] || first.rgba[i * 4 + 2] ? 1 : 0;
    EXPECT_GT(mismatches(by_colour, depth), count(depth) / 2);
    r.clear_cache();
}

// The web page scores with the emulator, the desktop with fixed function: the same verdicts on
// every exercise of lecture11 at its start, the means within the emulator's rounding (at most
// 1/255 a channel, tests/test_gl33.cpp).
TEST(LessonCoverage, BothRenderersScoreTheExercisesAlike) {
    OffscreenContext fixed_ctx(kSize, kSize), core_ctx(kSize, kSize, GlProfile::Core33);
    Renderer ff;
    Gl33Renderer emu;
    int exercises = 0;
    for (const LessonStep& st : load_lesson("lecture11").steps) {
        if (!st.is_exercise()) continue;
        ++exercises;
        fixed_ctx.make_current();
        const StepScore a = score_step(ff, st, st.state, kSize, kSize);
        core_ctx.make_current();
        const StepScore b = score_step(emu, st, st.state, kSize, kSize);
        EXPECT_NEAR(a.mean, b.mean, 1.0) << st.title;
        EXPECT_EQ(a.passed, b.passed) << st.title;
        EXPECT_FALSE(b.passed) << st.title;
        EXPECT_EQ(a.diagnosis.term, b.diagnosis.term) << st.title << ": " << a.diagnosis.advice << " / " << b.diagnosis.advice;
    }
    EXPECT_EQ(exercises, 17);
    core_ctx.make_current();
    emu.clear_cache();
    fixed_ctx.make_current();
    ff.clear_cache();
}
