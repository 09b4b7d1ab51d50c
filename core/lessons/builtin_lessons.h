// builtin_lessons.h: the lessons compiled into the executables, as JSON text in the lesson
// format (core/lessons/lesson.h reads them like any file). Internal to core/lessons.
#pragma once

#include <string>
#include <vector>

namespace gt {

struct BuiltinLesson {
    const char* name;  // "lecture11"
    const char* json;
};

const std::vector<BuiltinLesson>& builtin_lessons();

// Each built-in's text, one file each.
const char* lecture11_json();
// lecture11's shader exercises, as ",\n" and a step's JSON each (lecture11_shaders.cpp).
std::string lecture11_shader_steps();

}  // namespace gt
