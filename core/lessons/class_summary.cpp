// class_summary.cpp: the per-exercise figures of class_summary.h.
#include "core/lessons/class_summary.h"

#include <algorithm>
#include <map>

namespace gt {

std::vector<ExerciseSummary> summarize_class(const Lesson& lesson, const std::vector<FileGrade>& grades) {
    std::vector<ExerciseSummary> out;
    for (size_t i = 0; i < lesson.steps.size(); ++i) {
        if (!lesson.steps[i].is_exercise()) continue;
        ExerciseSummary s;
        s.step = static_cast<int>(i) + 1;
        s.title = lesson.steps[i].title;
        s.pass = lesson.steps[i].pass;
        out.push_back(std::move(s));
    }
    const size_t ne = out.size();
    for (size_t e = 0; e < ne; ++e) {
        ExerciseSummary& s = out[e];
        std::vector<double> means;
        std::map<Term, int> terms;
        std::map<std::string, int> advice_count;
        // The failed answers' distinct scenes: (the first file's row, how many), in file order.
        std::vector<std::pair<size_t, int>> groups;
        for (size_t f = 0; f < grades.size(); ++f) {
            const FileGrade& fg = grades[f];
            if (!fg.error.empty() || fg.steps.size() != ne || fg.graded.size() != ne) continue;
            const StepGrade& g = fg.steps[e];
            ++s.graded;
            means.push_back(g.mean);
            if (g.passed) {
                ++s.passed;
                continue;
            }
            ++s.failed;
            if (g.term) ++terms[*g.term];
            ++advice_count[g.advice];
            const auto same = std::find_if(groups.begin(), groups.end(),
                                           [&](const auto& gr) { return grades[gr.first].graded[e] == fg.graded[e]; });
            if (same != groups.end())
                ++same->second;
            else
                groups.emplace_back(f, 1);
        }
        if (!means.empty()) {
            std::sort(means.begin(), means.end());
            const size_t n = means.size();
            s.median = n % 2 ? means[n / 2] : (means[n / 2 - 1] + means[n / 2]) / 2;
        }
        for (Term t : kAllTerms)
            if (terms.count(t)) s.terms.emplace_back(t, terms[t]);
        std::stable_sort(s.terms.begin(), s.terms.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
        const std::pair<size_t, int>* best = nullptr;
        for (const auto& gr : groups) {
            const std::string& advice = grades[gr.first].steps[e].advice;
            if (!best || gr.second > best->second ||
                (gr.second == best->second && advice_count[advice] > advice_count[grades[best->first].steps[e].advice]))
                best = &gr;
        }
        if (best) {
            const StepGrade& g = grades[best->first].steps[e];
            s.wrong = grades[best->first].graded[e];
            s.wrong_count = best->second;
            s.wrong_advice = g.advice;
            s.wrong_mean = g.mean;
        }
    }
    return out;
}

}  // namespace gt
