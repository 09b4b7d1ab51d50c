// report_html.h: the lecturer's class report (`gltutor grade --report FILE.html`) as one
// self-contained HTML page: inline CSS, the pictures as data: URIs, no script and no URL outside
// the page (it opens from the file, with no server and no network). Per exercise the pass rate,
// the median difference, the terms named most often, the target beside the most common wrong
// picture; then a row per answers file. Every text that comes from a file (names, titles,
// advice, errors) is HTML-escaped. Writes no file and draws nothing (app/grade_report.cpp draws
// the pictures). No GL.
#pragma once

#include <string>
#include <vector>

#include "core/lessons/class_summary.h"
#include "core/lessons/grade.h"
#include "core/lessons/lesson.h"

namespace gt {

// &, <, >, " and ' as character references.
std::string html_escape(const std::string& text);
// RFC 4648 base64, with padding.
std::string base64(const std::string& bytes);

// One exercise's pictures: PNG files' bytes; empty, with `why`, when one was not drawn.
struct ExercisePictures {
    std::string target_png, wrong_png;
    std::string wrong_why;  // why the wrong picture is missing ("" when drawn or when none failed)
};

struct ClassReport {
    const Lesson* lesson = nullptr;
    const std::vector<FileGrade>* grades = nullptr;
    std::vector<ExerciseSummary> exercises;
    std::vector<ExercisePictures> pictures;  // by exercise, as `exercises`
    std::string graded_size;                 // "256x256": the size the means were measured at
    int picture_size = 128;
};

std::string class_report_html(const ClassReport& r);

}  // namespace gt
