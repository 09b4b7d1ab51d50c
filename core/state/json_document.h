// json_document.h: a JSON file that holds states (a lesson, an answers file), parsed under the
// state file's limits (kMaxStateFileBytes, kMaxStateNesting) with the line of every field, so
// that its errors read like a state file's: "FILE:LINE: field steps[2].pass: ...; legal: ...".
// The states inside are read by the state file's own code (state_json.cpp).
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/state/scene.h"
#include "core/state/state_json.h"

namespace gt {

struct JsonDocument {
    std::string text;
    std::string source;  // the file's name in errors
    nlohmann::json root;
    std::map<std::string, size_t> where;  // "steps[2].state.lights[0]" -> byte offset

    // The line a field was read on (1 when it is not in the file).
    int line_of(const std::string& path) const;
    // Throws StateError "SOURCE:LINE: field PATH: what" (no "field" part for an empty path).
    [[noreturn]] void fail(const std::string& path, const std::string& what) const;
};

// Parses within the limits, refusing duplicate fields. Throws StateError.
JsonDocument parse_json_document(std::string text, std::string source);

// The state at `path` in the document (an object). Fields it omits take `base`'s values. Errors name the full path
// ("steps[2].target.lights[0].spot_cutoff"). Throws StateError.
// Where `base` is a tutor's defaults (a lesson step's start), a "tutor" field naming another
// tutor starts from that tutor's defaults instead (OverTutorDefaults). Where `base` is a step's
// start (a target, an answer), the fields the node omits always come from it, whatever tutor
// the node names (OverStart): an answer cannot reach a locked field through another tutor's
// defaults.
enum class StateBase { OverTutorDefaults, OverStart };
Scene scene_from_document(const JsonDocument& doc, const nlohmann::json& node, const std::string& path,
                          const Scene& base, StateBase kind = StateBase::OverTutorDefaults);

// A short rendering of a JSON value for an error message ("[1,2,3]", "\"abc\"").
std::string describe_json(const nlohmann::json& v);

}  // namespace gt
