// state_json_parts.h: what the state file's reader (state_json.cpp) lends the session file's
// (session_json.cpp): the located document, so a session's errors name the line of each field
// as a state file's do. Internal to core/state.
#pragma once

#include <algorithm>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/state/scene.h"
#include "core/state/state_json.h"

namespace gt::state_json_parts {

using json = nlohmann::json;

// A scene's place in a document: errors say "SOURCE:LINE: field PREFIX+PATH: what".
struct Located {
    const std::string& text;
    const std::string& source;
    const std::map<std::string, size_t>& where;
    std::string prefix;  // where the scene sits in the document ("lightmaterial.state.")

    int line_at(size_t pos) const {
        pos = std::min(pos, text.size());
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
    }
    [[noreturn]] void fail(const std::string& rel, const std::string& what) const {
        std::string path = prefix + rel;
        if (!path.empty() && path.back() == '.') path.pop_back();
        std::string loc = source;
        if (auto it = where.find(path); it != where.end())
            loc += ":" + std::to_string(line_at(it->second > 0 ? it->second - 1 : 0));
        throw StateError(loc + ": " + (path.empty() ? "" : "field " + path + ": ") + what);
    }
};

// A short rendering of a value for an error message.
std::string describe_value(const json& v);
// The state file's layout (two-space indent, numbers as people write them); no final newline.
std::string write_json(const json& v);
// scene_diff_json's tree: the fields of `s` that differ from `base`.
json scene_diff(const Scene& base, const Scene& s);
// Parses within the state file's limits, noting where each field is.
json parse_with_lines(const std::string& text, const std::string& source, std::map<std::string, size_t>& where);
// The state in `node` (an object); omitted fields take the defaults of its tutor. Throws StateError.
Scene scene_at(const json& node, const Located& loc, Tutor fallback_tutor);

}  // namespace gt::state_json_parts
