// score_render.cpp: rendering the pictures that are scored, with any renderer's screen view in
// the current GL context (OSMesa, the window's, the web page's WebGL 2). Its only GL is the
// colour readback (read_gl_pixels) and the blending switch, so the page compiles it too.
#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <GL/gl.h>
#endif

#include "core/lessons/score.h"

namespace gt {

Vec4 coverage_clear_color(const Vec4& clear_color) {
    Vec4 c = clear_color;
    for (int i = 0; i < 3; ++i) c[i] = c[i] < 0.5f ? 1.0f : 0.0f;
    return c;
}

std::vector<uint8_t> coverage_of_two_clears(const Image& first, const Image& second) {
    const size_t n = static_cast<size_t>(first.width) * first.height;
    std::vector<uint8_t> covered(n, 0);
    if (second.width != first.width || second.height != first.height) return covered;
    const uint8_t* a = first.rgba.data();
    const uint8_t* b = second.rgba.data();
    for (size_t i = 0; i < n; ++i)
        covered[i] = a[i * 4] == b[i * 4] && a[i * 4 + 1] == b[i * 4 + 1] && a[i * 4 + 2] == b[i * 4 + 2] ? 1 : 0;
    return covered;
}

ScoredView render_scored(const ScreenViewDraw& draw, const Scene& s, int width, int height) {
    const Viewport vp{0, 0, width, height};
    // The model drawn over the clear colour, not blended with it (the window's UI may leave
    // blending on, and a material's alpha below 1 would then mix the two clear colours in).
    const bool blending = glIsEnabled(GL_BLEND);
    glDisable(GL_BLEND);
    ScoredView v;
    draw(s, vp);
    v.image = read_gl_pixels(width, height);
    Scene other = s;  // the same picture over another clear colour (score.h says why)
    other.clear_color = coverage_clear_color(s.clear_color);
    draw(other, vp);
    v.covered = coverage_of_two_clears(v.image, read_gl_pixels(width, height));
    if (blending) glEnable(GL_BLEND);
    return v;
}

RenderedScene render_with_terms(const ScreenViewDraw& draw, const Scene& s, int width, int height) {
    RenderedScene out;
    out.whole = render_scored(draw, s, width, height);
    for (size_t i = 0; i < 4; ++i) out.terms[i] = render_scored(draw, term_alone(s, kAllTerms[i]), width, height);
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

StepScore score_step(const ScreenViewDraw& draw, const LessonStep& step, const Scene& student, int width,
                     int height, const RenderedScene* target) {
    StepScore sc;
    if (!step.target) return sc;
    const Scene graded = step.apply_free(student);
    if (graded == *step.target) {  // the very target: no need to draw anything
        sc.passed = true;
        return sc;
    }
    RenderedScene own_target;
    if (!target) {
        own_target = render_with_terms(draw, *step.target, width, height);
        target = &own_target;
    }
    const ScoredView whole = render_scored(draw, graded, width, height);
    sc.mean = mean_difference(whole, target->whole);
    sc.passed = sc.mean <= step.pass;
    if (sc.passed || sc.mean == 0) return sc;
    // Which term: each alone, drawn only where the free parameters can change it.
    std::array<ScoredView, 4> terms;
    for (size_t i = 0; i < 4; ++i)
        terms[i] = same_term_picture(graded, *step.target, kAllTerms[i])
                       ? target->terms[i]
                       : render_scored(draw, term_alone(graded, kAllTerms[i]), width, height);
    sc.diagnosis = diagnose(terms, target->terms);
    return sc;
}

}  // namespace gt
