// lesson_scorer.h: an exercise scored in the window, as `gltutor grade` scores it
// (core/lessons/score.h), rendered offscreen into a framebuffer object of the window's own GL
// context so that nothing on screen is touched. The live score is the whole picture at a small
// size (each edit); Check renders at the grading size with each term alone, to name the term
// that differs most. The target's renders are kept until the step changes. Touches GL. The
// desktop scores with the fixed-function Renderer, the web page with the emulator
// (ui/view_renderer.h): the same numbers up to the two renderers' rounding.
#pragma once

#include <optional>

#include "core/lessons/score.h"
#include "ui/lessons/compare_view.h"
#include "ui/view_renderer.h"

namespace gt::ui {

class LessonScorer {
public:
    static constexpr int kLiveSize = 128;

    // The mean difference in /255 of the student's picture (its free parameters over the
    // step's start) from the target's; nullopt outside an exercise.
    std::optional<double> live_mean(ViewRenderer& r, const LessonStep& step, const Scene& student);
    // The whole verdict at kScoreSize, as grading gives it; nullopt outside an exercise.
    std::optional<StepScore> check(ViewRenderer& r, const LessonStep& step, const Scene& student);
    void release();

private:
    PictureTexture fbo_;
    std::optional<Scene> live_for_, check_for_;  // the targets the kept renders are of
    ScoredView live_target_;
    RenderedScene check_target_;
};

}  // namespace gt::ui
