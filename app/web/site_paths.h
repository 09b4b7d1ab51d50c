// site_paths.h: what the page's address may name on the course site it is served from
// (app/web/lesson_site.h), checked before anything is fetched: `?lesson=PATH` as a file under
// the page's own folder, and the key a lesson's progress is kept under in the browser. Plain
// C++ (no emscripten), so the desktop's tests check every rule. Touches nothing.
#pragma once

#include <string>

namespace gt::web {

// The longest ?lesson= the page takes, in bytes (a course's paths are far shorter).
constexpr size_t kMaxSiteLessonChars = 200;

// What ?lesson=ASKED names (ASKED as the address's query gives it, decoded once).
struct SiteLessonPath {
    std::string path;      // "lessons/week3.json": relative to the page's folder; empty when refused
    std::string builtin;   // a built-in lesson to open when that file is not on the site, or ""
    std::string refusal;   // why ASKED is refused (one line, naming it and what is legal), or ""
};

// "week3" -> lessons/week3.json; "lecture11" -> lessons/lecture11.json, else the built-in;
// "lessons/week3.json", "course/a/b.json" as they are. Refused: another site's address
// (https://..., //host/...), an absolute path, a path with "..", "." or an empty part (percent-
// encoded ones too: %2e%2e), a backslash, a character beyond letters, digits, '-', '_' and '.',
// a file not ending in .json, more than kMaxSiteLessonChars.
SiteLessonPath site_lesson_path(const std::string& asked);

// The browser storage key of a lesson's progress: by its path (or built-in name) and title, so
// that a lesson edited into another under the same path starts afresh.
std::string progress_key(const std::string& source, const std::string& title);

}  // namespace gt::web
