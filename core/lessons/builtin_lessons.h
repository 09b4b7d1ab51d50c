// builtin_lessons.h: the lessons compiled into the executables, as JSON text in the lesson
// format (core/lessons/lesson.h reads them like any file). Internal to core/lessons.
#pragma once

#include <vector>

namespace gt {

struct BuiltinLesson {
    const char* name;  // "lecture11"
    const char* json;
};

const std::vector<BuiltinLesson>& builtin_lessons();

// Each built-in's text, one file each.
const char* lecture11_json();

}  // namespace gt
