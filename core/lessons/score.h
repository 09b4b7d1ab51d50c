// score.h: how close a student's picture is to an exercise's target, and which term of the
// lighting equation differs most, in words a student understands ("the highlight is too wide:
// the specular term differs most"). Two layers: functions of rendered images and coverage
// masks, and functions that render the screen view with any renderer (the window's fixed-function
// Renderer, the page's Gl33Renderer) into the current GL context.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/lessons/lesson.h"
#include "core/render/views.h"
#include "core/state/scene.h"

namespace gt {

// A rendered screen view and which of its pixels the model covers.
struct ScoredView {
    Image image;                   // RGBA, top row first
    std::vector<uint8_t> covered;  // one per pixel, top row first: 1 where the model is drawn
};

// The mean absolute difference of R, G and B, in /255, over the pixels covered in either view
// (the clear colour around the model does not dilute it). 0 when neither covers a pixel.
// The views must have the same size.
double mean_difference(const ScoredView& a, const ScoredView& b);

enum class Term { Emission, Ambient, Diffuse, Specular };
constexpr std::array<Term, 4> kAllTerms{Term::Emission, Term::Ambient, Term::Diffuse, Term::Specular};
const char* term_name(Term t);  // "emission", "ambient", "diffuse", "specular"

// The scene with only term `t` of the equation on, as term isolation draws it.
Scene term_alone(const Scene& s, Term t);

// Which term differs most, and how.
struct Diagnosis {
    std::optional<Term> term;         // none when the pictures match
    std::array<double, 4> term_means{};  // mean_difference of each term alone, by Term
    // "the highlight is too wide: the specular term differs most"; "" when there is no term.
    std::string advice;
};

// From each term rendered alone for the student and for the target (index: Term).
Diagnosis diagnose(const std::array<ScoredView, 4>& student, const std::array<ScoredView, 4>& target);

struct StepScore {
    double mean = 0;      // mean_difference of the two whole pictures
    bool passed = false;  // mean <= the step's pass
    Diagnosis diagnosis;  // filled when the step fails (a passed step needs no advice)
};

// Scores from rendered views: the whole pictures and each term alone (the terms are looked at
// only when the step fails).
StepScore score_views(const ScoredView& student, const ScoredView& target,
                      const std::array<ScoredView, 4>& student_terms,
                      const std::array<ScoredView, 4>& target_terms, float pass);

// ---- rendering (a GL context must be current, the framebuffer to draw in bound) ------------

// What draws the screen view into the current framebuffer: any renderer's draw_screen_view (the
// fixed-function Renderer on the desktop, the emulator Gl33Renderer on the web page and in
// tests). Clearing with the scene's clear colour is part of it.
using ScreenViewDraw = std::function<void(const Scene&, const Viewport&)>;

template <class R>
concept DrawsScreenView = requires(R& r, const Scene& s, const Viewport& vp) { r.draw_screen_view(s, vp); };

template <DrawsScreenView R>
ScreenViewDraw screen_view_of(R& r) {
    return [&r](const Scene& s, const Viewport& vp) { r.draw_screen_view(s, vp); };
}

// Draws the screen view of `s` into the current framebuffer's bottom-left width x height
// pixels and reads back the colour and the coverage. The framebuffer must be at least that
// large and have a depth buffer (an OSMesa context, or an FBO); what was there is overwritten.
// Throws ModelError for a model that does not load.
//
// The coverage needs no depth readback (WebGL 2 has none): the view is drawn twice, with the
// scene's clear colour and with coverage_clear_color() of it. Every pixel the model covers is
// drawn over the clear colour the same way both times (the same command list; blending is
// switched off for the two draws, and back on after if it was on), so it is equal in both;
// every other pixel is one clear colour or the other, which differ. The image returned is the
// first, with the scene's own clear colour. tests/test_lessons_coverage.cpp proves the mask
// equal to the depth buffer's (depth < 1) on scenes with dark parts.
ScoredView render_scored(const ScreenViewDraw& draw, const Scene& s, int width, int height);

// The second clear colour: each of R, G and B as far from the scene's as it can be (0 or 1),
// so that after rounding to 8 bits every channel differs; alpha kept.
Vec4 coverage_clear_color(const Vec4& clear_color);
// 1 where the two pictures (drawn over the two clear colours) have the same R, G and B.
std::vector<uint8_t> coverage_of_two_clears(const Image& first, const Image& second);

// The whole picture and the four terms alone.
struct RenderedScene {
    ScoredView whole;
    std::array<ScoredView, 4> terms;
};
RenderedScene render_with_terms(const ScreenViewDraw& draw, const Scene& s, int width, int height);

// Scores a student's scene for an exercise: only its free components are taken (apply_free),
// then it is rendered beside the target. `target` may be passed in when it was rendered before
// (grading renders each target once); else it is rendered here. Only a failed step has each term
// drawn alone, and only the terms its free parameters can change. The step must be an exercise.
StepScore score_step(const ScreenViewDraw& draw, const LessonStep& step, const Scene& student, int width,
                     int height, const RenderedScene* target = nullptr);

// The same with a renderer (Renderer, Gl33Renderer).
template <DrawsScreenView R>
ScoredView render_scored(R& r, const Scene& s, int width, int height) {
    return render_scored(screen_view_of(r), s, width, height);
}
template <DrawsScreenView R>
RenderedScene render_with_terms(R& r, const Scene& s, int width, int height) {
    return render_with_terms(screen_view_of(r), s, width, height);
}
template <DrawsScreenView R>
StepScore score_step(R& r, const LessonStep& step, const Scene& student, int width, int height,
                     const RenderedScene* target = nullptr) {
    return score_step(screen_view_of(r), step, student, width, height, target);
}

// The size the command line grades at (the mean hardly depends on it; the time does).
constexpr int kScoreSize = 256;

}  // namespace gt
