// layout.h: splitting the window into the screen-space view, the world-space view and the
// command window. Pure arithmetic, so it is tested without a window.
//
// Demonstrates a layout that follows the window: the command window is measured from the code
// it shows, and goes below the two views (the classic tutors' arrangement) or beside them,
// whichever leaves the views bigger; when neither leaves room, the code is scaled down. A
// portrait window (a phone, a tablet upright) stacks the two views and the code instead, each
// as wide as the window, the code scaled to fit across it.
#pragma once

#include <string>

namespace gt::ui {

// A rectangle in window coordinates: logical pixels, origin top left (as ImGui has them).
struct Rect {
    float x = 0, y = 0, w = 0, h = 0;
    bool contains(float px, float py) const { return px >= x && py >= y && px < x + w && py < y + h; }
    bool operator==(const Rect&) const = default;
};

struct LayoutInput {
    float width = 1280, height = 800;  // the window, logical pixels
    float menu_height = 20;            // the menu bar across the top
    float code_width = 500;            // the command window's content at code scale 1
    float code_height = 400;
    float chrome_width = 0, chrome_height = 0;  // padding, tabs and help line: not scaled
};

struct Layout {
    Rect menu, world, screen, command;
    bool command_below = true;  // below the views (else at the right)
    bool stacked = false;       // portrait: screen view, world view and code one above the other
    float code_scale = 1;       // the code font's scale, <= 1 when the code did not fit
};

Layout compute_layout(const LayoutInput& in);

// The smallest window the layout is meant for; the window enforces it.
constexpr int kMinWindowWidth = 640, kMinWindowHeight = 480;

}  // namespace gt::ui
