// test_compare_view.cpp: the lesson's compare view (ui/lessons/compare_view.h) drawn with a real
// GL (OSMesa), each mode's pixels held against what a program computes on the CPU from the two
// pictures rendered alone: the difference byte for byte (per channel min(255, |a - b| * gain)),
// over the whole view and inside a scissor (a drag draws only part of the view); side by side
// and the slider texel for pixel; the onion skin within one level of the blend; a matching
// answer black everywhere.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/image/image.h"
#include "core/render/offscreen.h"
#include "ui/lessons/compare_view.h"

using namespace gt;

namespace {

constexpr int kWidth = 360, kHeight = 260;
const Viewport kView{20, 10, 300, 220};  // not at the origin: the copies' offsets count

Scene with_diffuse(float r, float g, float b) {
    Scene s = default_scene(Tutor::LightMaterial);
    s.front.diffuse = {r, g, b, 1};
    return s;
}

// The framebuffer cleared to magenta, the colour no view draws.
void clear_magenta() {
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, kWidth, kHeight);
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Image picture(ui::ViewRenderer& r, const Scene& s, const Viewport& vp) {
    clear_magenta();
    r.set_scissor(std::nullopt);
    r.draw_screen_view(s, vp);
    return read_gl_pixels(vp.x, vp.y, vp.width, vp.height);
}

// A picture as the compare view renders the target (and, for the difference, the student's):
// into a texture of its own behind a framebuffer object (whose depth buffer is not the
// window's: a pixel where two triangles tie in depth may differ from a rendering on screen),
// read back.
Image texture_picture(ui::ViewRenderer& r, const Scene& s, const Viewport& vp) {
    ui::PictureTexture t;
    t.bind(vp.width, vp.height);
    r.set_scissor(std::nullopt);
    r.draw_screen_view(s, {0, 0, vp.width, vp.height});
    Image img = read_gl_pixels(0, 0, vp.width, vp.height);
    t.unbind();
    return img;
}

Image compared(ui::ViewRenderer& r, ui::CompareView& cv, const Scene& student, const ui::CompareKey& key,
               const std::optional<Viewport>& scissor = std::nullopt) {
    clear_magenta();
    cv.draw(r, student, key, kView, scissor);
    return read_gl_pixels(kView.x, kView.y, kView.width, kView.height);
}

struct Fixture {
    OffscreenContext ctx{kWidth, kHeight};
    ui::ViewRenderer renderer;
    ui::CompareView view;
    Scene student = with_diffuse(0.1f, 0.2f, 0.9f), target = with_diffuse(0.9f, 0.5f, 0.1f);
    ui::CompareKey key(ui::CompareMode mode) const {
        ui::CompareKey k;
        k.mode = mode;
        k.target = target;
        return k;
    }
};

uint8_t amplified(uint8_t a, uint8_t b) {
    const int d = std::abs(static_cast<int>(a) - static_cast<int>(b));
    return static_cast<uint8_t>(std::min(255.0f, static_cast<float>(d) * ui::kDifferenceGain));
}

// Pixels of `got` whose colour differs from |a - b| * gain; `inside(x, y)` (top-first image
// coordinates) says which pixels the view drew, the others must be left magenta.
template <class Inside>
int difference_mismatches(const Image& got, const Image& a, const Image& b, Inside inside) {
    int bad = 0;
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x) {
            const uint8_t* g = got.at(x, y);
            bool ok = true;
            for (int c = 0; c < 3; ++c) {
                const uint8_t want = inside(x, y) ? amplified(a.at(x, y)[c], b.at(x, y)[c]) : (c == 1 ? 0 : 255);
                ok = ok && g[c] == want;
            }
            bad += !ok;
        }
    return bad;
}

}  // namespace

TEST(CompareView, DifferenceEqualsTheCpuDifferenceOfTheTwoPictures) {
    Fixture f;
    // A small difference too, where the gain's rounding shows (the large one saturates).
    for (const Scene& target : {with_diffuse(0.9f, 0.5f, 0.1f), with_diffuse(0.13f, 0.21f, 0.86f)}) {
        f.target = target;
        const Image a = texture_picture(f.renderer, f.student, kView), b = texture_picture(f.renderer, f.target, kView);
        const Image got = compared(f.renderer, f.view, f.student, f.key(ui::CompareMode::Difference));
        EXPECT_EQ(difference_mismatches(got, a, b, [](int, int) { return true; }), 0);
        // The test means something: the pictures differ somewhere, by less than saturates.
        int lit = 0, unsaturated = 0;
        for (int y = 0; y < got.height; ++y)
            for (int x = 0; x < got.width; ++x)
                for (int c = 0; c < 3; ++c) {
                    lit += got.at(x, y)[c] > 0;
                    unsaturated += got.at(x, y)[c] > 0 && got.at(x, y)[c] < 255;
                }
        EXPECT_GT(lit, 1000);
        EXPECT_GT(unsaturated, 100);
    }
}

TEST(CompareView, DifferenceInsideAScissorDrawsOnlyThereAndTheSame) {
    Fixture f;
    const Image a = texture_picture(f.renderer, f.student, kView), b = texture_picture(f.renderer, f.target, kView);
    const Viewport part{kView.x + 90, kView.y + 60, 120, 90};
    const Image got = compared(f.renderer, f.view, f.student, f.key(ui::CompareMode::Difference), part);
    // Image rows are top first: GL row y is image row height - 1 - y.
    const auto inside = [&](int x, int y) {
        const int gx = x + kView.x, gy = kView.y + kView.height - 1 - y;
        return gx >= part.x && gx < part.x + part.width && gy >= part.y && gy < part.y + part.height;
    };
    EXPECT_EQ(difference_mismatches(got, a, b, inside), 0);
}

TEST(CompareView, SideBySideAndSliderShowTheTwoPicturesTexelForPixel) {
    Fixture f;
    ui::CompareKey key = f.key(ui::CompareMode::SideBySide);
    const Viewport own = ui::compare_student_part(key, kView), theirs = ui::compare_target_part(key, kView);
    const Image a = picture(f.renderer, f.student, own), b = texture_picture(f.renderer, f.target, theirs);
    Image got = compared(f.renderer, f.view, f.student, key);
    int bad = 0;
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x) {
            const uint8_t* want = x < own.width ? a.at(x, y) : b.at(x - own.width, y);
            bad += !std::equal(want, want + 3, got.at(x, y));
        }
    EXPECT_EQ(bad, 0);

    key = f.key(ui::CompareMode::Slider);
    key.slider = 0.4f;
    const Image whole_a = picture(f.renderer, f.student, kView), whole_b = texture_picture(f.renderer, f.target, kView);
    got = compared(f.renderer, f.view, f.student, key);
    const int split = static_cast<int>(std::lround(0.4 * kView.width));
    bad = 0;
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x) {
            const uint8_t* want = x < split ? whole_a.at(x, y) : whole_b.at(x, y);
            bad += !std::equal(want, want + 3, got.at(x, y));
        }
    EXPECT_EQ(bad, 0);
}

TEST(CompareView, OnionSkinBlendsTheTargetOverTheStudent) {
    Fixture f;
    ui::CompareKey key = f.key(ui::CompareMode::Onion);
    key.blend = 0.25f;
    const Image a = picture(f.renderer, f.student, kView), b = texture_picture(f.renderer, f.target, kView);
    const Image got = compared(f.renderer, f.view, f.student, key);
    int bad = 0;
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double want = 0.25 * b.at(x, y)[c] + 0.75 * a.at(x, y)[c];
                bad += std::abs(got.at(x, y)[c] - want) > 1.0;
            }
    EXPECT_EQ(bad, 0);
}

// The student's picture and the target's are drawn the same way (each into a texture of its
// own), so an answer that matches shows black everywhere, not a pixel off.
TEST(CompareView, AMatchingAnswerIsBlackEverywhere) {
    Fixture f;
    f.target = f.student;
    const Image got = compared(f.renderer, f.view, f.student, f.key(ui::CompareMode::Difference));
    int lit = 0;
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x) lit += got.at(x, y)[0] || got.at(x, y)[1] || got.at(x, y)[2];
    EXPECT_EQ(lit, 0);
}
