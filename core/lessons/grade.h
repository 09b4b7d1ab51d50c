// grade.h: grading a class: every answers file of a lesson re-rendered headless, each exercise
// scored against its target (core/lessons/score.h) on as many threads as asked, each with its own
// OSMesa context. Only an answer's free parameters are taken over the step's start, and no score
// is ever read from a file. Needs OSMesa: gltutor-headless and the tests only.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/lessons/lesson.h"
#include "core/lessons/score.h"

namespace gt {

struct StepGrade {
    int step = 0;          // 1-based
    std::string title;
    bool answered = false; // the file has a state for this step (else its start is graded)
    double mean = 0;       // in /255 over the model
    float pass = 0;
    bool passed = false;
    std::optional<Term> term;  // the term that differs most (none when the pictures match)
    std::string advice;        // "the highlight is too wide: the specular term differs most"
};

struct FileGrade {
    std::string file;
    std::string error;  // set: the file did not read (one line); steps is empty
    std::vector<StepGrade> steps;  // one per exercise, in lesson order
    int passed = 0;
    int exercises = 0;
};

struct GradeRequest {
    std::vector<std::string> files;
    int width = kScoreSize, height = kScoreSize;
    int threads = 2;
    // Called after each file is graded (from any thread, one call at a time): files done, total.
    std::function<void(int done, int total)> progress;
};

// Grades every file; an unreadable one is an error row, the others are still graded. Throws
// only when no OSMesa context can be made (std::runtime_error).
std::vector<FileGrade> grade_answers(const Lesson& lesson, const GradeRequest& rq);

}  // namespace gt
