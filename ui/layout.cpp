// layout.cpp: the three-part split.
#include "layout.h"

#include <algorithm>
#include <cmath>

namespace gt::ui {

namespace {

struct Candidate {
    Layout layout;
    float score = 0;  // the side of the largest square that fits in the smaller view
};

Candidate below(const LayoutInput& in, float top, float content_h, float scale) {
    Candidate c;
    Layout& l = c.layout;
    l.command_below = true;
    l.code_scale = scale;
    const float cmd_h = std::min(std::round(in.code_height * scale + in.chrome_height), content_h);
    const float views_h = content_h - cmd_h;
    const float half = std::floor(in.width / 2);
    // World on the left, screen on the right, as the classic tutors have them.
    l.world = {0, top, half, views_h};
    l.screen = {half, top, in.width - half, views_h};
    l.command = {0, top + views_h, in.width, cmd_h};
    c.score = std::min(half, views_h);
    return c;
}

Candidate beside(const LayoutInput& in, float top, float content_h, float scale) {
    Candidate c;
    Layout& l = c.layout;
    l.command_below = false;
    l.code_scale = scale;
    const float cmd_w = std::min(std::round(in.code_width * scale + in.chrome_width), in.width);
    const float views_w = in.width - cmd_w;
    const float half = std::floor(content_h / 2);
    // The screen view on top: it is the picture the code makes.
    l.screen = {0, top, views_w, half};
    l.world = {0, top + half, views_w, content_h - half};
    l.command = {views_w, top, cmd_w, content_h};
    c.score = std::min(views_w, half);
    return c;
}

// Portrait (a phone, a tablet held upright): the screen view, the world view below it and the
// code below both, each as wide as the window, so that none of them (nor the lesson panel over
// the world view) is a narrow strip.
Candidate stacked(const LayoutInput& in, float top, float content_h, float scale) {
    Candidate c = below(in, top, content_h, scale);
    Layout& l = c.layout;
    l.stacked = true;
    const float views_h = l.world.h;
    const float half = std::floor(views_h / 2);
    l.screen = {0, top, in.width, half};
    l.world = {0, top + half, in.width, views_h - half};
    c.score = std::min(in.width, half);
    return c;
}

Candidate best_at(const LayoutInput& in, float top, float content_h, float scale) {
    Candidate b = below(in, top, content_h, scale), s = beside(in, top, content_h, scale);
    // Prefer the classic arrangement unless beside is clearly better.
    // Portrait: stacked, even where the views side by side would be a little larger (tall
    // strips, and a lesson panel too narrow for its words over one of them).
    if (content_h > 1.2f * in.width) return stacked(in, top, content_h, scale);
    return b.score >= 0.85f * s.score ? b : s;
}

// Below the views (or stacked), the code is as wide as the window: it must fit across it too.
bool fits_across(const Candidate& c, const LayoutInput& in) {
    return !c.layout.command_below || in.code_width * c.layout.code_scale + in.chrome_width <= in.width;
}

}  // namespace

Layout compute_layout(const LayoutInput& in) {
    const float top = std::min(in.menu_height, in.height);
    const float content_h = std::max(in.height - top, 0.0f);
    // Views smaller than this (a share of the window) are not worth having: shrink the code.
    const float min_view = 0.25f * std::min(in.width, content_h);
    Candidate c = best_at(in, top, content_h, 1.0f);
    for (float scale = 0.95f; (c.score < min_view || (c.layout.stacked && !fits_across(c, in))) && scale >= 0.5f;
         scale -= 0.05f)
        c = best_at(in, top, content_h, scale);
    c.layout.menu = {0, 0, in.width, top};
    return c.layout;
}

}  // namespace gt::ui
