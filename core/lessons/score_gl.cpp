// score_gl.cpp: rendering the pictures that are scored, with the fixed-function Renderer in the
// current GL context (OSMesa or the window's); the web page, without fixed function, leaves it out.
#include <GL/gl.h>

#include "core/lessons/score.h"
#include "core/render/render.h"

namespace gt {

ScoredView render_scored(Renderer& r, const Scene& s, int width, int height) {
    r.draw_screen_view(s, {0, 0, width, height});
    ScoredView v;
    v.image = read_gl_pixels(width, height);
    std::vector<float> depth(static_cast<size_t>(width) * height);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    v.covered.resize(depth.size());
    for (int y = 0; y < height; ++y) {  // GL's bottom row first; the image's top row first
        const float* row = &depth[static_cast<size_t>(height - 1 - y) * width];
        for (int x = 0; x < width; ++x) v.covered[static_cast<size_t>(y) * width + x] = row[x] < 1.0f ? 1 : 0;
    }
    return v;
}

RenderedScene render_with_terms(Renderer& r, const Scene& s, int width, int height) {
    RenderedScene out;
    out.whole = render_scored(r, s, width, height);
    for (size_t i = 0; i < 4; ++i) out.terms[i] = render_scored(r, term_alone(s, kAllTerms[i]), width, height);
    return out;
}

namespace {

// Whether term t alone draws the same picture for both scenes, without drawing either: the
// scenes that are lowered are equal once what cannot show is set aside (with the specular term
// off, the shininess).
bool same_term_picture(const Scene& a, const Scene& b, Term t) {
    Scene x = isolate_terms(term_alone(a, t)), y = isolate_terms(term_alone(b, t));
    if (t != Term::Specular) {
        x.front.shininess = y.front.shininess = 0;
        x.back.shininess = y.back.shininess = 0;
    }
    return x == y;
}

}  // namespace

StepScore score_step(Renderer& r, const LessonStep& step, const Scene& student, int width, int height,
                     const RenderedScene* target) {
    StepScore sc;
    if (!step.target) return sc;
    const Scene graded = step.apply_free(student);
    if (graded == *step.target) {  // the very target: no need to draw anything
        sc.passed = true;
        return sc;
    }
    RenderedScene own_target;
    if (!target) {
        own_target = render_with_terms(r, *step.target, width, height);
        target = &own_target;
    }
    const ScoredView whole = render_scored(r, graded, width, height);
    sc.mean = mean_difference(whole, target->whole);
    sc.passed = sc.mean <= step.pass;
    if (sc.passed || sc.mean == 0) return sc;
    // Which term: each alone, drawn only where the free parameters can change it.
    std::array<ScoredView, 4> terms;
    for (size_t i = 0; i < 4; ++i)
        terms[i] = same_term_picture(graded, *step.target, kAllTerms[i])
                       ? target->terms[i]
                       : render_scored(r, term_alone(graded, kAllTerms[i]), width, height);
    sc.diagnosis = diagnose(terms, target->terms);
    return sc;
}

}  // namespace gt
