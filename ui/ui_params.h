// ui_params.h: the parameter table's rows the UI names in code ("rotation", "lights[2].diffuse").
// A row that is missing is a programming error, caught by the assertion in every test run.
#pragma once

#include <imgui.h>

#include <string>

#include "core/state/params.h"

namespace gt::ui {

inline const ParamDesc& param(const std::string& path) {
    const ParamDesc* p = find_param(path);
    IM_ASSERT(p && "a parameter the UI needs is missing from the table");
    return *p;
}

inline std::string light_param(int light, const char* field) {
    return "lights[" + std::to_string(light) + "]." + field;
}

// The terms of the lighting equation that term isolation switches, and their labels.
struct TermRow {
    const char* path;
    const char* label;
};
inline constexpr TermRow kTerms[] = {{"terms.emission", "emission"},
                                     {"terms.ambient", "ambient"},
                                     {"terms.diffuse", "diffuse"},
                                     {"terms.specular", "specular"}};

}  // namespace gt::ui
