// authoring_checks.cpp: the checks and the pass advice of authoring_checks.h, as functions of
// the draft and of measured numbers. No GL.
#include "core/lessons/authoring_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/lessons/authoring.h"
#include "core/lessons/lesson_writer.h"
#include "core/state/param_lock.h"

namespace gt {

namespace {

std::string fixed(double v, int digits = 1) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

}  // namespace

std::vector<AuthoringProblem> check_step(const DraftStep& s, int step) {
    std::vector<AuthoringProblem> out;
    const auto error = [&](std::string w) { out.push_back({step, ProblemLevel::Error, std::move(w)}); };
    if (s.title.empty()) error("the step has no title; legal: 1.." + std::to_string(kMaxLessonLineChars) + " characters");
    for (const std::string& f : s.free) {
        const auto fp = parse_free_path(f);
        if (!fp) error(f + " is not a parameter; legal: a field of the state file or one component of it");
        else if (!may_be_free(*fp->param)) error(f + " cannot be free (an answer could name any file or tutor)");
    }
    if (!s.target) return out;
    if (s.free.empty()) error("the exercise has no free parameters: click the numbers a student may change");
    if (*s.target == s.state) {
        error("the target is still the start: change the picture, then Set target here");
        return out;
    }
    const LessonStep ls = lesson_step_of(s);
    const std::string locked =
        first_locked_difference(s.state, *s.target, [&ls](const ParamDesc& p, int c) { return ls.is_free(p, c); });
    if (!locked.empty())
        error("no free parameter can reach the target: " + locked +
              " differs from the start but is locked; free it, or set the target again");
    return out;
}

std::vector<AuthoringProblem> check_draft(const LessonDraft& d) {
    std::vector<AuthoringProblem> out;
    if (d.title.empty()) out.push_back({0, ProblemLevel::Error, "the lesson has no title"});
    if (d.steps.empty()) out.push_back({0, ProblemLevel::Error, "the lesson has no steps: Add step or Add exercise here"});
    for (size_t i = 0; i < d.steps.size(); ++i) {
        std::vector<AuthoringProblem> p = check_step(d.steps[i], static_cast<int>(i) + 1);
        out.insert(out.end(), p.begin(), p.end());
    }
    return out;
}

std::optional<Scene> nudged(const Scene& target, const FreeParam& f, std::string* change) {
    const ParamDesc& p = *f.param;
    if (p.kind != ParamKind::Float) return std::nullopt;
    Scene s = target;
    std::vector<int> comps;
    if (f.component >= 0) comps.push_back(f.component);
    else
        for (int c = 0; c < p.count; ++c)
            if (p.count < 4 || c < 3) comps.push_back(c);  // not alpha, not w
    const float delta = 4 * p.step;
    bool any = false;
    float signed_delta = 0;
    for (int c : comps) {
        const float v = p.floats_of(s)[c];
        const bool up = !std::isfinite(p.max) || v < (p.min + p.max) / 2;  // toward the middle
        const float d = up ? delta : -delta;
        const float stored = set_param(s, p, c, v + d);
        any = any || stored != v;
        signed_delta = d;
    }
    if (!any) return std::nullopt;
    if (change) {
        char b[64];
        std::snprintf(b, sizeof b, "%+g", static_cast<double>(signed_delta));
        *change = std::string(b) + (comps.size() > 1 ? " each" : "");
    }
    return s;
}

PassAdvice advise_pass(const StepMeasurements& m, float pass, int step) {
    PassAdvice a;
    double unseen = 0;
    std::string by;
    for (const Nudge& n : m.nudges)
        if (n.score > unseen) {
            unseen = n.score;
            by = n.path + " " + n.change;
        }
    a.suggested = std::max(1.0f, static_cast<float>(std::ceil(unseen * 1.25 * 2) / 2));
    a.why = "the start scores " + fixed(m.start_score) + "; a four-pixel drag of a free number scores " +
            (by.empty() ? std::string("nothing measurable") : "at most " + fixed(unseen) + " (" + by + ")");
    const auto add = [&](ProblemLevel l, std::string w) { a.problems.push_back({step, l, std::move(w)}); };
    const std::string p = fixed(pass), start = fixed(m.start_score);
    if (m.start_score <= std::max(static_cast<double>(a.suggested), unseen)) {
        add(ProblemLevel::Error, "the start already passes: it scores " + start + ", as little as a change a student cannot "
                                 "see; make the target differ more from the start");
    } else if (m.start_score <= pass) {
        add(ProblemLevel::Error, "pass " + p + " is so loose that the start passes (it scores " + start +
                                     "); suggested: " + fixed(a.suggested));
    } else if (a.suggested * 2 > m.start_score) {
        add(ProblemLevel::Warning, "the target is close to the start (it scores " + start +
                                       "): a student may not see what to change");
    }
    if (unseen > pass)
        add(ProblemLevel::Warning, "pass " + p + " is so tight that a change a student cannot see fails: " + by +
                                       " scores " + fixed(unseen) + "; suggested: " + fixed(a.suggested));
    return a;
}

}  // namespace gt
