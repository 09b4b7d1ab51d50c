// grade_csv.h: `gltutor grade --format csv`: a class's grades as a spreadsheet's CSV (RFC 4180:
// CRLF line ends, a field with a comma, a quote, CR or LF quoted and its quotes doubled; UTF-8,
// no byte-order mark). A header, then one row per answers file: file, student, one column per
// exercise ("3 Smooth the teapot": its mean difference, as the json output prints it), passed,
// exercises, error (empty, or why the file did not grade: then the exercise columns are empty).
// A text field a spreadsheet would take for a formula (starting with = + - @, a tab or a CR, and
// not a number) is neutralised as OWASP advises: a ' before it, inside the quoted field. No GL.
#pragma once

#include <string>
#include <vector>

#include "core/lessons/grade.h"
#include "core/lessons/lesson.h"

namespace gt {

// One field, quoted and neutralised as above (without a separator).
std::string csv_field(const std::string& text);

// The mean difference as `grade --format json` prints it (rounded to 1/1000).
std::string grade_mean_text(double mean);

// The whole file, header first.
std::string grade_csv(const Lesson& lesson, const std::vector<FileGrade>& grades);

}  // namespace gt
