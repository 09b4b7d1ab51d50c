// lesson_draft.h: a lesson being written in the window (ui/authoring/), as plain data: what the
// session keeps of it (core/state/state_json.h, "authoring"), so that nothing typed or set is
// lost on a crash. It may be unfinished: an exercise whose target is not set yet (its target
// equals its start), a step with no title yet. core/lessons/lesson_writer.h turns it into the
// lesson format, where the lesson reader's checks apply. No GL, no UI.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/state/scene.h"

namespace gt {

// A lesson's limits (the reader's, core/lessons/lesson.h, and a draft's).
constexpr int kMaxLessonSteps = 500;         // a whole course; 100 000 is a broken file
constexpr size_t kMaxLessonTextChars = 4000; // a step's text; a title or a hint: kMaxLessonLineChars
constexpr size_t kMaxLessonLineChars = 400;
constexpr int kMaxLessonHints = 16;

// The default `pass`: the largest mean difference, in /255 over the pixels the model covers in
// either picture, that still passes. Measured on the built-in exercises at 256x256 (docs/lessons.md,
// "Lessons"): a change a student barely sees (diffuse 0.02, shininess 10 -> 12) is about 1 to 3;
// a change they clearly see (diffuse 0.1, shininess 10 -> 20) is 7 or more.
constexpr float kDefaultPass = 3.0f;

struct DraftStep {
    std::string title;
    std::string text;
    Scene state;                     // where the step starts
    std::optional<Scene> target;     // set: an exercise (equal to `state` until Set target)
    std::vector<std::string> free;   // parameter paths, as a lesson file names them
    float pass = kDefaultPass;
    std::vector<std::string> hints;
    bool operator==(const DraftStep&) const = default;
};

struct LessonDraft {
    std::string title;
    std::string path;  // the file it was opened from or last saved to; "" until saved
    std::vector<DraftStep> steps;
    int selected = 0;  // the step the panel shows, 0-based (0 with no steps)
    bool operator==(const LessonDraft&) const = default;
};

}  // namespace gt
