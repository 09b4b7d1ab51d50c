// lesson_scorer.cpp: see lesson_scorer.h. The same on the desktop and the page: the coverage of
// render_scored needs only colour readbacks (core/lessons/score.h), which WebGL 2 has.
#include "ui/lessons/lesson_scorer.h"

namespace gt::ui {

void LessonScorer::release() {
    fbo_.release();
    live_for_.reset();
    check_for_.reset();
}

std::optional<double> LessonScorer::live_mean(ViewRenderer& r, const LessonStep& step, const Scene& student) {
    if (!step.target) return std::nullopt;
    constexpr int n = kLiveSize;
    fbo_.bind(n, n);
    r.set_scissor(std::nullopt);
    if (!live_for_ || *live_for_ != *step.target) {
        live_target_ = render_scored(r, *step.target, n, n);
        live_for_ = *step.target;
    }
    const Scene graded = step.apply_free(student);
    const double mean = graded == *step.target ? 0.0 : mean_difference(render_scored(r, graded, n, n), live_target_);
    fbo_.unbind();
    return mean;
}

std::optional<StepScore> LessonScorer::check(ViewRenderer& r, const LessonStep& step, const Scene& student) {
    if (!step.target) return std::nullopt;
    fbo_.bind(kScoreSize, kScoreSize);
    r.set_scissor(std::nullopt);
    if (!check_for_ || *check_for_ != *step.target) {
        check_target_ = render_with_terms(r, *step.target, kScoreSize, kScoreSize);
        check_for_ = *step.target;
    }
    StepScore sc = score_step(r, step, student, kScoreSize, kScoreSize, &check_target_);
    fbo_.unbind();
    return sc;
}

}  // namespace gt::ui
