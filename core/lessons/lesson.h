// lesson.h: a lesson, a file or a built-in of steps. Each step has a title, a few lines of text,
// a starting state and optionally a target: then it is an exercise, where the student may change
// only the step's free parameters, and it passes when their picture is within `pass` of the
// target's (core/lessons/score.h). Reading checks every field with the state file's own rules
// and limits (core/state/state_json.h). No GL, no UI.
//
// The format (JSON):
//   { "gltutor_lesson": 1, "title": "Lecture 11: OpenGL lighting",
//     "steps": [ { "title": "Make it gold", "text": "...",
//                  "state": { a state as `gltutor state` prints it; omitted fields: the defaults },
//                  "target": { the same form; omitted fields: the step's state },
//                  "free": ["material.front.diffuse", "lights[0].position[3]"],
//                  "pass": 3.0, "hints": ["..."] } ] }
//
// A panel opening step N (1-based) of a lesson:
//   editor.set_lock(std::nullopt); editor.replace(step.state, "lesson step N");
//   editor.set_lock(step.lock());          // only the free components change from now on
//   ... is_free(p, c) / editor.locked_reason(p, c) to dim a number and say why ...
//   score_step(renderer, step, editor.scene(), w, h)   // core/lessons/score.h, after each edit
// and Save answers writes an answers file (core/lessons/answers.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/state/lesson_draft.h"
#include "core/state/param_lock.h"
#include "core/state/params.h"
#include "core/state/scene.h"
#include "core/state/state_json.h"

namespace gt {

// A lesson or answers file that does not read: one line, "FILE:LINE: field PATH: what; legal: ...".
struct LessonError : StateError {
    using StateError::StateError;
};

// Limits beyond the state file's size and nesting (kMaxStateFileBytes, kMaxStateNesting), and
// the default `pass`: kMaxLessonSteps, kMaxLessonTextChars, kMaxLessonLineChars, kMaxLessonHints
// and kDefaultPass, in core/state/lesson_draft.h (a lesson being written has them too).

// One free parameter: a whole row of the table or one component of it.
struct FreeParam {
    const ParamDesc* param = nullptr;
    int component = -1;  // -1: every component
    std::string path;    // as written: "material.front.diffuse", "lights[0].position[3]"
    bool covers(const ParamDesc& p, int c) const { return param == &p && (component < 0 || component == c); }
};

struct LessonStep {
    std::string title;
    std::string text;
    Scene state;                 // where the step starts (and what Reset step returns to)
    std::optional<Scene> target; // set: the step is an exercise
    std::vector<FreeParam> free; // an exercise's free parameters; without a target, optional
    float pass = kDefaultPass;
    std::vector<std::string> hints;

    bool is_exercise() const { return target.has_value(); }
    // Whether (p, component) may change in this step. A step with no target and no `free`
    // locks nothing.
    bool is_free(const ParamDesc& p, int component) const;
    bool locks_anything() const { return !free.empty(); }
    // The Editor's lock for this step (nullopt when it locks nothing); its reason names the free
    // parameters ("locked in this exercise: only the material may change").
    std::optional<ParamLock> lock() const;
    // The free components of `student` over the step's start: what grading renders, so that a
    // hand-edited answer cannot change anything locked.
    Scene apply_free(const Scene& student) const;
};

struct Lesson {
    std::string title;
    std::string source;  // the built-in's name or the file's path, as errors name it
    std::vector<LessonStep> steps;

    int exercises() const;
};

// A lesson opened at a step (1-based, as the panel counts): `gltutor --lesson LESSON --step N`.
struct LessonOpen {
    Lesson lesson;
    int step = 1;
};

// Parses a lesson; `source` names it in errors. Throws LessonError. `folder`: a lesson file's
// folder (lesson_folder), where the OBJ models it names by path are: each a path relative to it,
// never above it, and read as that folder joined to it. Empty (a built-in, a test's text):
// models are taken as written.
Lesson parse_lesson(const std::string& text, const std::string& source, const std::string& folder = "");
// The folder of a lesson file ("." for a file in the current directory).
std::string lesson_folder(const std::string& path);

// The built-in lessons, by name ("lecture11").
const std::vector<std::string>& builtin_lesson_names();
// A built-in lesson's JSON text (a lecturer's template), or nullopt.
std::optional<std::string> builtin_lesson_text(const std::string& name);

// A built-in's name or a lesson file's path. Throws LessonError (an unreadable file too).
Lesson load_lesson(const std::string& name_or_path);

// "material.front.diffuse" or "lights[0].position[3]" as a FreeParam; nullopt when the path is
// no row of the table (or the component is out of range).
std::optional<FreeParam> parse_free_path(const std::string& path);

}  // namespace gt
