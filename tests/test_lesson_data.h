// test_lesson_data.h: the small lesson the lesson panel's tests open, offscreen
// (test_lesson_panel.cpp) and in the real window (test_lesson_panel_window.cpp).
// Step 1 tells, step 2 asks for a diffuse colour (blue to orange, with two hints), step 3 for
// a tighter highlight.
#pragma once

namespace gt::test {

inline const char* kTestLesson = R"json({
  "gltutor_lesson": 1,
  "title": "Test lesson",
  "steps": [
    { "title": "Look", "text": "A lit torus.", "state": { "model": { "name": "torus" } } },
    { "title": "Make it orange", "text": "Drag the diffuse colour until your torus looks like the target.",
      "state":  { "model": { "name": "torus" }, "material": { "front": { "diffuse": [0.1, 0.2, 0.9, 1] } } },
      "target": { "material": { "front": { "diffuse": [0.9, 0.5, 0.1, 1] } } },
      "free": ["material.front.diffuse"],
      "hints": ["Orange is much red, some green, hardly any blue.", "Try 0.9, 0.5, 0.1."] },
    { "title": "A smaller highlight", "text": "Make the highlight as small as the target's.",
      "state":  { "model": { "name": "torus" }, "material": { "front": { "shininess": 5 } } },
      "target": { "material": { "front": { "shininess": 90 } } },
      "free": ["material.front.shininess"] }
  ]
})json";

}  // namespace gt::test
