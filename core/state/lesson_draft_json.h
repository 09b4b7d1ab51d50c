// lesson_draft_json.h: a lesson being written (core/state/lesson_draft.h) as JSON, in the lesson
// format's own fields: a step's state over its tutor's defaults, its target over its start
// (scene_diff_json), so that a draft of many steps stays far below the file limit. The session
// keeps a draft this way ("authoring"), and the lesson writer (core/lessons/lesson_writer.h)
// writes each step of a lesson file with draft_step_json. Reading is lenient where a draft may
// be unfinished (an empty title, a target equal to its start) and strict where a lesson file
// is (sizes, types, states). No GL.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/state/json_document.h"
#include "core/state/lesson_draft.h"

namespace gt {

// {"title", "text", "state", "target", "free", "pass", "hints"}; empty text, free and hints and
// the pass of a step without a target are left out.
nlohmann::json draft_step_json(const DraftStep& s);
// {"title", "path", "selected", "steps": [...]}.
nlohmann::json draft_json(const LessonDraft& d);
// The draft at `path` in the document. Throws StateError naming the field and its line.
LessonDraft draft_from_json(const JsonDocument& doc, const nlohmann::json& node, const std::string& path);

}  // namespace gt
