// state_json.h: the state file. Every field is a row of the parameter table, so the JSON, the
// widgets and the code printer can never disagree about names or ranges.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/state/lesson_draft.h"
#include "core/state/scene.h"

namespace gt {

// One line: "FILE:LINE: field lights[0].spot_cutoff: 95 is out of range; legal: [0, 90] or exactly 180".
struct StateError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What a state or session file may be, checked before anything is built from it. A real state
// is about 4 KB and 4 levels deep (a session 8 KB, 6 levels), so these are far above any real
// file, and a hostile one is rejected in one pass over at most this many bytes.
constexpr size_t kMaxStateFileBytes = 256u << 10;
constexpr int kMaxStateNesting = 32;  // arrays and objects inside one another

// The scene as JSON text (two-space indent, arrays on one line, floats exact and short).
std::string scene_to_json(const Scene& s);
// Only the fields of `s` that differ from `base`, as a state over it (a lesson's step over its
// tutor's defaults, its target over its start): read over `base` it gives `s` back, and a
// student shader's stage that `base` has and `s` has not is written as "". "{}" when equal.
// The tutor is not compared: the caller writes it where the reader needs it.
std::string scene_diff_json(const Scene& base, const Scene& s);

// Parses a state (within kMaxStateFileBytes and kMaxStateNesting). Fields absent from the text
// keep the tutor's defaults: the tutor named in the text, else `fallback_tutor`. `source` names
// the file in error messages. Throws StateError.
Scene scene_from_json(const std::string& text, const std::string& source, Tutor fallback_tutor);

// A whole session: both tutors' states, the page each shows, the lecture setting.
// A lesson open in the window (ui/lessons/lesson_panel.h): which one (a built-in's name or a
// lesson file's path), the step shown, the steps passed and each step's last state.
struct LessonProgress {
    std::string lesson;
    int step = 1;                  // 1-based
    std::vector<int> passed;       // 1-based, ascending
    std::map<int, Scene> states;   // step -> its last state
    bool operator==(const LessonProgress&) const = default;
};

struct Session {
    Tutor active = Tutor::LightMaterial;
    bool lecture = false;
    std::array<Scene, 2> scenes{default_scene(Tutor::LightMaterial), default_scene(Tutor::LightPosition)};
    std::array<std::string, 2> pages{"material", "position"};
    std::array<int, 2> selected_lights{0, 0};  // the light each tutor's pages show, 0..7
    bool lecture_panel = false;                // the lecture controls panel (F6) open
    std::optional<LessonProgress> lesson;      // a lesson open (older sessions have none)
    // The name Save answers writes in answers files, once asked ("": asked, left empty: no name
    // written); none: not asked yet. UTF-8, checked as answers files check it.
    std::optional<std::string> student;
    std::optional<LessonDraft> authoring;      // a lesson being written (ui/authoring/)
    bool operator==(const Session&) const = default;
};
std::string session_to_json(const Session& s);
Session session_from_json(const std::string& text, const std::string& source);  // throws StateError
Session load_session_file(const std::string& path);

// Where the last session is kept: $XDG_CONFIG_HOME/gltutor/session.json, else
// ~/.config/gltutor/session.json. Empty when neither variable is set.
std::string default_session_path();

// Writes the session atomically (temporary file, fsync, rename), creating the directory.
// Throws std::runtime_error with one line naming the file.
void save_session_file(const std::string& path, const Session& s);

// Reads and parses a file; an unreadable file is a StateError too.
Scene load_scene_file(const std::string& path, Tutor fallback_tutor);

// Reads a whole file, or throws std::runtime_error naming it ("FILE: No such file or directory").
// Never reads more than max_bytes + 1, so a device or a pipe that does not end is refused too.
std::string read_text_file(const std::string& path, size_t max_bytes = kMaxStateFileBytes);

}  // namespace gt
