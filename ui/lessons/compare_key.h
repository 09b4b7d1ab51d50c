// compare_key.h: what an exercise's screen view shows besides the student's own picture: the
// target, and how the two are compared (side by side, a slider, onion skin, the difference).
// Part of the screen view's ViewKey (ui/frame/view_cache.h), so the compositor re-renders the view
// when the mode, the slider or the target changes. Plain data: no GL, no ImGui.
#pragma once

#include "core/render/views.h"
#include "core/state/scene.h"

namespace gt::ui {

enum class CompareMode { SideBySide, Slider, Onion, Difference };
constexpr int kCompareModes = 4;
const char* compare_mode_name(CompareMode m);  // "side by side", "slider", "onion skin", "difference"

// The difference mode multiplies |student - target| by this, so small errors show.
constexpr float kDifferenceGain = 4;

struct CompareKey {
    CompareMode mode = CompareMode::SideBySide;
    float slider = 0.5f;  // Slider: the fraction of the view, from the left, that is the student's
    float blend = 0.5f;   // Onion: how much of the target shows over the student's picture
    Scene target;
    bool operator==(const CompareKey&) const = default;
};

// The rectangles of a view of `vp` holding the student's picture and the target's (side by
// side: the two halves; else both the whole view). GL window coordinates.
Viewport compare_student_part(const CompareKey& key, const Viewport& vp);
Viewport compare_target_part(const CompareKey& key, const Viewport& vp);

}  // namespace gt::ui
