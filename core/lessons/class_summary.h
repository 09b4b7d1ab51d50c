// class_summary.h: what a class's grades say per exercise, for the lecturer's report
// (`gltutor grade --report`): the pass rate, the median difference, the terms named most often,
// and the most common wrong picture. Works on grades that kept their scenes
// (GradeRequest::keep_scenes); draws nothing. No GL.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "core/lessons/grade.h"
#include "core/lessons/lesson.h"

namespace gt {

struct ExerciseSummary {
    int step = 0;  // 1-based
    std::string title;
    float pass = 0;
    int graded = 0;  // files that graded (error rows are not counted)
    int passed = 0;
    double median = 0;  // of the means over the graded files (0 when none)
    // Each term named for a failed answer and how often, most often first (ties: equation order).
    std::vector<std::pair<Term, int>> terms;
    // The most common wrong picture: the failed answers grouped by what was graded (the same
    // state is the same picture); the largest group, ties broken by the most common advice, then
    // by the first file. None when no answer failed.
    std::optional<Scene> wrong;
    int wrong_count = 0;      // the files in that group
    int failed = 0;           // the failed answers in all
    std::string wrong_advice; // the advice grading gave that group
    double wrong_mean = 0;    // its mean difference
};

// One per exercise, in lesson order. The grades' rows without an error must have one StepGrade
// and one graded Scene per exercise (else that row is left out).
std::vector<ExerciseSummary> summarize_class(const Lesson& lesson, const std::vector<FileGrade>& grades);

}  // namespace gt
