// grade_report.h: `gltutor grade --report FILE.html`: the class report (core/lessons/
// report_html.h) with its pictures drawn headless: each exercise's target and its most common
// wrong picture, small, by the fixed-function renderer in an OSMesa context of their own, after
// grading. A wrong picture that draws the student's own shader is drawn by a child
// gltutor-headless `render` (its limits: app/shader_commands.h) under a wall-clock limit, so
// that a student's code never runs in this process. gltutor-headless only (GLTUTOR_HEADLESS).
#pragma once

#include <string>
#include <vector>

#include "core/lessons/grade.h"
#include "core/lessons/lesson.h"

namespace gt {

// The side of each picture, in pixels.
constexpr int kReportPictureSize = 128;

// Throws std::runtime_error naming the path when the report could not be written there (its
// folder missing): checked before grading, so that a class is not graded for nothing.
void check_report_path(const std::string& path);

// Draws the pictures and writes the page atomically. `grades` must have kept their scenes
// (GradeRequest::keep_scenes); `graded_size` is grade's --size. Throws std::runtime_error (one
// line naming the path) when the file cannot be written; a picture that cannot be drawn is a
// note in the page instead.
void write_grade_report(const std::string& path, const Lesson& lesson, const std::vector<FileGrade>& grades,
                        const std::string& graded_size);

}  // namespace gt
