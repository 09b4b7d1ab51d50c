// answers.h: a student's answers file, written by the lesson panel's Save answers and read by
// `gltutor grade`. One state per step (step counts from 1, as the panel shows it):
//   { "gltutor_answers": 1, "lesson": "Lecture 11: OpenGL lighting", "student": "Ada Lovelace",
//     "answers": [ { "step": 3, "state": { a state; omitted fields: the step's start } } ] }
// Read with the state file's limits and errors (core/state/state_json.h). No GL.
#pragma once

#include <map>
#include <string>

#include "core/lessons/lesson.h"
#include "core/state/scene.h"

namespace gt {

// The longest student name an answers file holds, in characters (UTF-8 code points).
constexpr size_t kMaxStudentNameChars = 200;

// Why `name` cannot be a student's name (not UTF-8, a control character, too long), or "".
std::string student_name_problem(const std::string& name);

struct Answers {
    std::string lesson;                 // the lesson's title
    std::string student;                // who answered, as they typed it (UTF-8, at most
                                        // kMaxStudentNameChars characters); empty: not written
    std::map<int, Scene> states;        // step (1-based) -> the student's state
};

// The file's text (every state printed whole, as `gltutor state` does).
std::string answers_to_json(const Answers& a);

// Parses an answers file for `lesson`: each step must be 1..N, each once; each state is read over
// that step's start. An answers file for another lesson (its title differs) is refused, naming
// both titles. Throws LessonError.
Answers parse_answers(const std::string& text, const std::string& source, const Lesson& lesson);
// Reads the file (within kMaxStateFileBytes); an unreadable file is a LessonError too.
Answers load_answers(const std::string& path, const Lesson& lesson);

// Writes atomically (temporary file, rename). Throws std::runtime_error naming the file.
void save_answers(const std::string& path, const Answers& a);

}  // namespace gt
