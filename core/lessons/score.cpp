// score.cpp: the mean difference of two pictures over the model, and the term that differs most.
// No GL (the rendering half is score_render.cpp).
#include "core/lessons/score.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>


namespace gt {

const char* term_name(Term t) {
    switch (t) {
    case Term::Emission: return "emission";
    case Term::Ambient: return "ambient";
    case Term::Diffuse: return "diffuse";
    case Term::Specular: return "specular";
    }
    return "";
}

Scene term_alone(const Scene& s, Term t) {
    Scene out = s;
    out.terms = Terms{t == Term::Emission, t == Term::Ambient, t == Term::Diffuse, t == Term::Specular};
    return out;
}

double mean_difference(const ScoredView& a, const ScoredView& b) {
    const size_t n = static_cast<size_t>(a.image.width) * a.image.height;
    if (b.image.width != a.image.width || b.image.height != a.image.height || a.covered.size() != n ||
        b.covered.size() != n)
        return 255;  // not comparable: as far apart as two pictures can be
    uint64_t sum = 0, count = 0;
    const uint8_t* pa = a.image.rgba.data();
    const uint8_t* pb = b.image.rgba.data();
    for (size_t i = 0; i < n; ++i) {
        if (!a.covered[i] && !b.covered[i]) continue;
        ++count;
        for (int c = 0; c < 3; ++c) sum += static_cast<uint64_t>(std::abs(pa[i * 4 + c] - pb[i * 4 + c]));
    }
    return count ? static_cast<double>(sum) / (3.0 * static_cast<double>(count)) : 0.0;
}

namespace {

// What a student sees of one term's picture, over the model.
struct TermLook {
    double mean_luminance = 0;  // 0..1 over the covered pixels
    double chroma[3] = {1 / 3.0, 1 / 3.0, 1 / 3.0};  // share of red, green and blue
    double cx = 0.5, cy = 0.5;  // where the light is, 0..1 across the picture
    double area = 0;            // share of the covered pixels brighter than 30% of the brightest
};

TermLook look_at(const ScoredView& v, const std::vector<uint8_t>& mask) {
    TermLook t;
    const int w = v.image.width, h = v.image.height;
    double rgb[3] = {0, 0, 0}, lum = 0, sx = 0, sy = 0, max_l = 0;
    size_t count = 0;
    std::vector<float> l(mask.size(), 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            if (!mask[i]) continue;
            ++count;
            const uint8_t* p = v.image.at(x, y);
            const double L = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
            l[i] = static_cast<float>(L);
            for (int c = 0; c < 3; ++c) rgb[c] += p[c] / 255.0;
            lum += L;
            sx += L * (x + 0.5) / w;
            sy += L * (y + 0.5) / h;
            max_l = std::max(max_l, L);
        }
    if (!count) return t;
    t.mean_luminance = lum / static_cast<double>(count);
    const double total = rgb[0] + rgb[1] + rgb[2];
    if (total > 0)
        for (int c = 0; c < 3; ++c) t.chroma[c] = rgb[c] / total;
    if (lum > 0) {
        t.cx = sx / lum;
        t.cy = sy / lum;
    }
    if (max_l > 0.02) {
        size_t bright = 0;
        for (size_t i = 0; i < l.size(); ++i) bright += (mask[i] && l[i] > 0.3 * max_l) ? 1 : 0;
        t.area = static_cast<double>(bright) / static_cast<double>(count);
    }
    return t;
}

struct TermWords {
    const char* subject;    // "the highlight"
    const char* missing;    // the student's is black where the target's is not
    const char* unwanted;   // the target's is black where the student's is not
    const char* moved;      // the light is elsewhere
};

TermWords words_for(Term t) {
    switch (t) {
    case Term::Emission: return {"the model's own glow", "the model should glow", "the target does not glow", "the glow differs"};
    case Term::Ambient: return {"the ambient light (the unlit side)", "the unlit side should not be black",
                                "the unlit side should be black", "the ambient light differs"};
    case Term::Diffuse: return {"the lit side", "the model should be lit", "the target is not lit",
                                "the light falls from another direction"};
    case Term::Specular: return {"the highlight", "the highlight is missing", "the target has no highlight",
                                 "the highlight is in the wrong place"};
    }
    return {"", "", "", ""};
}

std::string describe_difference(Term term, const TermLook& s, const TermLook& t) {
    const TermWords w = words_for(term);
    const std::string subject = w.subject;
    const double dark = 0.004;  // a mean of about 1/255: black to the eye
    if (s.mean_luminance < dark && t.mean_luminance >= dark) return w.missing;
    if (t.mean_luminance < dark && s.mean_luminance >= dark) return w.unwanted;
    static const char* channel[3] = {"red", "green", "blue"};
    int most = 0;
    double most_diff = 0;
    for (int c = 0; c < 3; ++c)
        if (std::abs(s.chroma[c] - t.chroma[c]) > std::abs(most_diff)) {
            most_diff = s.chroma[c] - t.chroma[c];
            most = c;
        }
    if (std::abs(most_diff) > 0.05)
        return subject + " has the wrong colour (" + (most_diff > 0 ? "too much " : "too little ") + channel[most] + ")";
    // A spotlight's pool, or a light that reaches too much of the model: the lit area, before where
    // the light is and how bright.
    if (term == Term::Diffuse && t.area > 0 && s.area > 1.6 * t.area) return "the lit area is too large";
    if (term == Term::Diffuse && t.area > 0 && s.area < 0.625 * t.area) return "the lit area is too small";
    if (std::hypot(s.cx - t.cx, s.cy - t.cy) > 0.04) return w.moved;
    if (term == Term::Specular && t.area > 0 && s.area > 1.25 * t.area) return subject + " is too wide";
    if (term == Term::Specular && t.area > 0 && s.area < 0.8 * t.area) return subject + " is too narrow";
    if (s.mean_luminance > 1.08 * t.mean_luminance) return subject + " is too bright";
    if (s.mean_luminance < 0.92 * t.mean_luminance) return subject + " is too dark";
    return subject + " differs in shape (look at the facets and the edges of the light)";
}

}  // namespace

Diagnosis diagnose(const std::array<ScoredView, 4>& student, const std::array<ScoredView, 4>& target) {
    Diagnosis d;
    size_t best = 0;
    for (size_t i = 0; i < 4; ++i) {
        d.term_means[i] = mean_difference(student[i], target[i]);
        if (d.term_means[i] > d.term_means[best]) best = i;
    }
    if (d.term_means[best] < 0.05) return d;  // no term differs visibly
    const Term t = kAllTerms[best];
    d.term = t;
    std::vector<uint8_t> mask(student[best].covered.size());
    for (size_t i = 0; i < mask.size(); ++i)
        mask[i] = student[best].covered[i] | (i < target[best].covered.size() ? target[best].covered[i] : 0);
    d.advice = describe_difference(t, look_at(student[best], mask), look_at(target[best], mask)) + ": the " +
               term_name(t) + " term differs most";
    return d;
}

StepScore score_views(const ScoredView& student, const ScoredView& target,
                      const std::array<ScoredView, 4>& student_terms,
                      const std::array<ScoredView, 4>& target_terms, float pass) {
    StepScore sc;
    sc.mean = mean_difference(student, target);
    sc.passed = sc.mean <= pass;
    if (!sc.passed) sc.diagnosis = diagnose(student_terms, target_terms);
    return sc;
}

}  // namespace gt
