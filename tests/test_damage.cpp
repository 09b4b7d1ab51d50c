// test_damage.cpp: the rectangle arithmetic behind drawing only what changed (ui/frame/damage.h).
// Each result is checked pixel by pixel against the rectangles it stands for.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "ui/frame/damage.h"

using gt::ui::PixelRect;

namespace {

constexpr int kW = 97, kH = 61;  // a small "framebuffer", not a multiple of the tile

std::vector<int> coverage(const std::vector<PixelRect>& rects) {
    std::vector<int> n(kW * kH, 0);
    for (const PixelRect& r : rects)
        for (int y = std::max(r.y0, 0); y < std::min(r.y1, kH); ++y)
            for (int x = std::max(r.x0, 0); x < std::min(r.x1, kW); ++x) ++n[y * kW + x];
    return n;
}

PixelRect random_rect(std::mt19937& rng) {
    const int x0 = static_cast<int>(rng() % kW), y0 = static_cast<int>(rng() % kH);
    return {x0, y0, x0 + 1 + static_cast<int>(rng() % 30), y0 + 1 + static_cast<int>(rng() % 20)};
}

}  // namespace

TEST(Damage, SimplifiedRectanglesCoverEveryPixelOnceAndAreFew) {
    std::mt19937 rng(7);
    for (int round = 0; round < 300; ++round) {
        std::vector<PixelRect> rects(1 + rng() % 12);
        for (PixelRect& r : rects) r = random_rect(rng);
        const std::vector<int> before = coverage(rects);
        std::vector<PixelRect> simple = rects;
        const size_t max = 1 + rng() % 6;
        gt::ui::simplify_rects(simple, max);
        ASSERT_LE(simple.size(), max);
        const std::vector<int> after = coverage(simple);
        for (int i = 0; i < kW * kH; ++i) {
            ASSERT_LE(after[i], 1) << "round " << round << ": a pixel is covered twice";
            if (before[i] > 0) {
                ASSERT_EQ(after[i], 1) << "round " << round << ": a changed pixel is left out";
            }
        }
    }
}

// A copy that costs as much per rectangle as join_below pixels: two rectangles whose union adds
// fewer are joined, whatever the count allows; two farther apart are not.
TEST(Damage, RectanglesJoinWhileAUnionAddsFewerPixelsThanAsked) {
    // A drag of a colour: the number and its swatch on one line of code, the model far away.
    std::vector<PixelRect> rects = {{1024, 224, 1056, 256}, {1216, 224, 1280, 256}, {271, 89, 523, 342}};
    std::vector<PixelRect> kept = rects;
    gt::ui::simplify_rects(kept, 8);
    EXPECT_EQ(kept.size(), 3u) << "without join_below only the count joins";
    gt::ui::simplify_rects(rects, 8, 32768);  // the line's union adds 256 x 32 less both: 5120 pixels
    ASSERT_EQ(rects.size(), 2u);
    EXPECT_EQ(rects[0], (PixelRect{1024, 224, 1280, 256}));
    EXPECT_EQ(rects[1], (PixelRect{271, 89, 523, 342}));
    std::vector<PixelRect> two = {{0, 0, 10, 10}, {0, 20, 10, 30}};  // the union adds 100 pixels
    gt::ui::simplify_rects(two, 8, 100);
    EXPECT_EQ(two.size(), 2u) << "fewer than join_below, not as many";
    gt::ui::simplify_rects(two, 8, 101);
    EXPECT_EQ(two.size(), 1u);
}

TEST(Damage, SubtractLeavesExactlyThePixelsOutsideTheOther) {
    std::mt19937 rng(8);
    for (int round = 0; round < 300; ++round) {
        const PixelRect a = random_rect(rng), b = random_rect(rng);
        const std::vector<int> rest = coverage(gt::ui::subtract(a, b));
        const std::vector<int> in_a = coverage({a}), in_b = coverage({b});
        for (int i = 0; i < kW * kH; ++i) ASSERT_EQ(rest[i], in_a[i] && !in_b[i] ? 1 : 0) << "round " << round;
    }
}

TEST(Damage, TilesBecomeRectanglesThatCoverExactlyThem) {
    std::mt19937 rng(9);
    const int tile = 8, cols = (kW + tile - 1) / tile, rows = (kH + tile - 1) / tile;
    for (int round = 0; round < 100; ++round) {
        std::vector<uint8_t> dirty(static_cast<size_t>(cols * rows));
        for (uint8_t& d : dirty) d = rng() % 3 == 0;
        const std::vector<int> got = coverage(gt::ui::tiles_to_rects(dirty, cols, rows, tile, kW, kH));
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                ASSERT_EQ(got[y * kW + x], dirty[static_cast<size_t>((y / tile) * cols + x / tile)] ? 1 : 0)
                    << "round " << round << " at " << x << "," << y;
    }
}
