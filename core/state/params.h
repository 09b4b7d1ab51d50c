// params.h: the one table of parameters, as the classic tutors' cell table but typed.
//
// Each row describes one editable value of a Scene: its path (the JSON field name), its GL
// name, its legal range, drag step, print format and one-line help. The same rows drive the
// UI widgets, clamping, the help line, JSON load/save validation and the code printer's
// number spans. Adding a parameter is adding one row in params.cpp.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/state/scene.h"

namespace gt {

enum class ParamKind {
    Float,   // 1..4 floats
    Bool,    // a GL boolean (glLightModeli GL_TRUE/GL_FALSE, glEnable)
    Int,     // an integer (tessellation)
    Choice,  // one of a few names (shade model, light space, tutor)
    String,  // free text (model name or OBJ path)
};

struct ParamDesc {
    std::string path;          // "lights[0].spot_cutoff", "material.front.shininess"
    ParamKind kind = ParamKind::Float;
    int count = 1;             // components for Float
    float min = 0, max = 1;    // legal range for each component (Float, Int)
    float step = 0.01f;        // drag step per pixel
    std::string gl_name;       // "GL_SPOT_CUTOFF"; empty when not a GL parameter
    std::string help;          // one line, shown at the bottom of the command window
    bool cutoff_special = false;           // spot cutoff: [0, 90] or exactly 180
    std::vector<std::string> choices;      // Choice: legal names, index = stored value
    int light = -1;                        // which light this belongs to, or -1
    // String rows: what is legal, in words; optional_text: may be empty (a student shader's
    // stage), and is then left out of the state file.
    std::string text_legal;
    bool optional_text = false;

    // Accessors: exactly one is set, matching kind.
    std::function<float*(Scene&)> floats;
    std::function<bool*(Scene&)> flag;
    std::function<int(const Scene&)> get_int;     // Int and Choice (choice index)
    std::function<void(Scene&, int)> set_int;
    std::function<std::string*(Scene&)> text;

    const float* floats_of(const Scene& s) const { return floats(const_cast<Scene&>(s)); }

    // "[0, 128]", "[0, 90] or 180", ">= 0", "one of smooth, flat"
    std::string range_text() const;
    // Clamp one component to the legal range (spot cutoff snaps above 90 to 180).
    float clamp(float v) const;
    bool in_range(float v) const;
};

const std::vector<ParamDesc>& param_table();
const ParamDesc* find_param(std::string_view path);

// Set one float component through the table, clamped. Returns the value stored.
float set_param(Scene& s, const ParamDesc& p, int component, float value);

// Clamp every value of a scene into its legal range; returns how many were changed.
int clamp_scene(Scene& s);

// The 19 classic material presets (McReynolds and Blythe's published table).
struct MaterialPreset {
    const char* name;
    Material material;
};
const std::vector<MaterialPreset>& material_presets();
std::optional<Material> find_preset(std::string_view name);

}  // namespace gt
