// lecture11.cpp: the built-in lesson "lecture11", the seed lecture on OpenGL lighting, as JSON
// in the lesson format (core/lessons/lesson.h).
#include "core/lessons/builtin_lessons.h"

namespace gt {

const char* lecture11_json() {
    return R"json({
  "gltutor_lesson": 1,
  "title": "Lecture 11: OpenGL lighting",
  "steps": [
    { "title": "Flat and smooth", "text": "x",
      "state": { "model": { "name": "teapot", "tessellation": 6 }, "shade_model": "flat" } },
    { "title": "Smooth it", "text": "y",
      "state": { "model": { "name": "teapot", "tessellation": 6 }, "shade_model": "flat" },
      "target": { "shade_model": "smooth" },
      "free": ["shade_model"] }
  ]
})json";
}

}  // namespace gt
