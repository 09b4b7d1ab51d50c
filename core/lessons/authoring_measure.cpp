// authoring_measure.cpp: measure_step (authoring_checks.h): the pictures the pass advice is
// computed from, rendered through any renderer into the current GL context.
#include "core/lessons/authoring_checks.h"

namespace gt {

StepMeasurements measure_step(const ScreenViewDraw& draw, const LessonStep& step, int size) {
    StepMeasurements m;
    m.size = size;
    if (!step.target) return m;
    const ScoredView target = render_scored(draw, *step.target, size, size);
    m.start_score = mean_difference(render_scored(draw, step.state, size, size), target);
    for (const FreeParam& f : step.free) {
        Nudge n;
        n.path = f.path;
        const std::optional<Scene> s = nudged(*step.target, f, &n.change);
        if (!s) continue;
        n.score = mean_difference(render_scored(draw, *s, size, size), target);
        m.nudges.push_back(std::move(n));
    }
    return m;
}

}  // namespace gt
