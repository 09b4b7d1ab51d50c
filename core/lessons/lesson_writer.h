// lesson_writer.h: a lesson being written (core/state/lesson_draft.h) and the lesson format,
// both ways. Writing gives the format `gltutor lesson show` reads (core/lessons/lesson.h): each
// step's state over its tutor's defaults and its target over its state, only what differs, and
// an OBJ model as a path relative to the lesson file, never above its folder. Saving checks the
// text with the reader itself before a byte is written, so a saved lesson always opens, and it
// reads back to the same lesson. No GL, no UI.
#pragma once

#include <string>

#include "core/lessons/lesson.h"
#include "core/state/lesson_draft.h"

namespace gt {

// The lesson file's text for a file at `lesson_path` (its folder is where OBJ models are named
// from). Throws LessonError naming the step when a model is an OBJ file outside that folder.
std::string lesson_text(const LessonDraft& d, const std::string& lesson_path);

// Writes the draft to `path` atomically, after reading the text back as `lesson show` would
// (every check of the format, the models beside the file); returns the lesson read back.
// Throws LessonError (the reader's one line, or a model outside the folder) or
// std::runtime_error (the file cannot be written); nothing is written then.
Lesson save_lesson(const LessonDraft& d, const std::string& path);

// A lesson as a draft to edit (its file's path, or "" for a built-in: a copy, saved elsewhere).
LessonDraft draft_of(const Lesson& l, const std::string& path);
// A draft as a lesson, as far as it is one (Try it, the checks): free paths that are no
// parameter are left out; the source is the draft's path or "lesson being written".
Lesson lesson_of(const LessonDraft& d);
// One draft step as a lesson step (free paths parsed, unknown ones left out).
LessonStep lesson_step_of(const DraftStep& s);

}  // namespace gt
