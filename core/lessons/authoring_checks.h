// authoring_checks.h: what gltutor tells a lecturer as they write a lesson (ui/authoring/):
// a target that no free parameter can reach, an exercise whose target is still its start, a
// start that already passes, a `pass` so loose that the start passes or so tight that a change
// a student cannot see fails; and a `pass` suggested from measurements: the start's score, and
// the score of a small change to each free parameter (a four-pixel drag: four of its drag steps,
// docs/lessons.md). The checks and the advice are functions of the draft and of measured
// numbers, GL-free (authoring_checks.cpp); measure_step renders through any renderer's
// ScreenViewDraw (core/lessons/score.h) into the current GL context (authoring_measure.cpp).
#pragma once

#include <string>
#include <vector>

#include "core/lessons/lesson.h"
#include "core/lessons/score.h"
#include "core/state/lesson_draft.h"

namespace gt {

enum class ProblemLevel { Error, Warning };  // Error: the lesson cannot be saved as it is

struct AuthoringProblem {
    int step = 0;  // 1-based; 0: the lesson as a whole
    ProblemLevel level = ProblemLevel::Error;
    std::string what;  // one line: what is wrong, and what to do
};

// The checks that need no picture, for the whole draft: the lesson's and each step's title, a
// free path that is no parameter (or may not be free), an exercise without free parameters, a
// target still equal to its start, and a target that differs from the start in a locked
// parameter ("no free parameter can reach it"). Steps in order.
std::vector<AuthoringProblem> check_draft(const LessonDraft& d);
// The same for one step (1-based `step` in the problems).
std::vector<AuthoringProblem> check_step(const DraftStep& s, int step);

// A free parameter changed a little, and how much that scores against the target.
struct Nudge {
    std::string path;    // the free entry ("material.front.diffuse", "lights[0].position[0]")
    std::string change;  // "-0.02 each of [0..2]"
    double score = 0;    // mean difference, /255
};

// What measure_step found for an exercise.
struct StepMeasurements {
    double start_score = 0;     // the start against the target
    std::vector<Nudge> nudges;  // a four-pixel drag of each free number, from the target
    int size = 0;               // the pictures' side, pixels
};

// The nudge of one free entry: four drag steps of each free component (colours and positions:
// not the 4th component, alpha or w, unless that alone is free), toward the middle of the range.
// None for a switch, a choice, a whole number or text.
std::optional<Scene> nudged(const Scene& target, const FreeParam& f, std::string* change);

// Renders the step's target, its start and each nudge at size x size (an exercise; the GL
// context current, the framebuffer bound at least that large, with depth).
StepMeasurements measure_step(const ScreenViewDraw& draw, const LessonStep& step, int size = kScoreSize);

// The pass suggested from the measurements: just above what a change a student cannot see
// scores (the largest nudge, times 1.25, rounded up to 0.5, at least 1), and what that makes of
// the step's own `pass`: the start already passes (the target is too close to the start to see),
// a pass so loose that the start passes, or so tight that an unseen change fails.
struct PassAdvice {
    float suggested = kDefaultPass;
    std::string why;  // "the start scores 41.2; a four-pixel drag of ... scores at most 2.3 (...)"
    std::vector<AuthoringProblem> problems;
};
PassAdvice advise_pass(const StepMeasurements& m, float pass, int step);

}  // namespace gt
