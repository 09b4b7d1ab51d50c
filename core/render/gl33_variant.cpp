// gl33_variant.cpp: see gl33_variant.h.
#include "core/render/gl33_variant.h"

namespace gt {
namespace {

// `from` replaced by `to` once in `s`; false when `s` does not hold it.
bool replace_once(std::string& s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    if (at == std::string::npos) return false;
    s.replace(at, from.size(), to);
    return true;
}

std::string constant(bool b) { return b ? "true" : "false"; }

// What the lights that are on have in common, each a branch on a uniform in the equation.
struct LightBranches {
    int first = 0, end = 0;  // the lights from the first on to the last on
    bool spot = false;        // one of them is a spotlight
    bool attenuated = false;  // one of them is positional and attenuated
    bool positional = true;   // all of them are positional
    bool directional = true;  // all of them are directional
};
LightBranches light_branches(const TracedGlState& st) {
    LightBranches b;
    for (int i = 0; i < kMaxLights; ++i) {
        const EyeLight& l = st.lights[static_cast<size_t>(i)];
        if (!l.enabled) continue;
        if (b.end == 0) b.first = i;
        b.end = i + 1;
        b.spot = b.spot || l.params.spot_cutoff != 180.0f;
        const bool at = l.position.w != 0.0f;
        (at ? b.directional : b.positional) = false;
        b.attenuated = b.attenuated || (at && (l.params.constant_attenuation != 1.0f ||
                                               l.params.linear_attenuation != 0.0f ||
                                               l.params.quadratic_attenuation != 0.0f));
    }
    return b;
}

// The branches of the lighting function (gl33_lighting_source) this state takes one way for
// every light that is on, made constant; a branch one of them could take either way stays.
void fold_light_branches(std::string& src, const LightBranches& b, const TracedGlState& st) {
    replace_once(src, "uniform bool  lighting;", "const bool    lighting = " + constant(st.lighting) + ";");
    replace_once(src, "uniform bool  local_viewer;",
                 "const bool    local_viewer = " + constant(st.light_model.local_viewer) + ";");
    replace_once(src, "uniform bool normalize_normals;", "const bool normalize_normals = " + constant(st.normalize) + ";");
    if (b.positional != b.directional)
        replace_once(src, "if (light_pos[i].w != 0.0) {", "if (" + constant(b.positional) + ") {");
    if (!b.spot) replace_once(src, "if (light_spot_cutoff[i] != 180.0) {", "if (false) {");
    if (!b.attenuated)
        replace_once(src, "attenuation = 1.0 / (light_Kc[i] + light_Kl[i] * dist + light_Kq[i] * dist * dist);",
                     "attenuation = 1.0;");
    if (!b.spot && !b.attenuated)
        replace_once(src,
                     "bool attenuated_or_spot = (light_pos[i].w != 0.0 && (light_Kc[i] != 1.0 || light_Kl[i] != 0.0 ||\n"
                     "                                   light_Kq[i] != 0.0)) || light_spot_cutoff[i] != 180.0;",
                     "bool attenuated_or_spot = false;");
}

// The per-vertex fragment stage reads one colour (or, lit on both sides, two): the
// interpolants it does not read (the eye-space position and normal the per-pixel equation
// takes, the other shading model's colours) become plain variables of each stage, written and
// never read, so that they are neither set up per triangle nor interpolated per pixel
// (SwiftShader does both for every output the vertex stage declares). The colours read are
// interpolated as before.
bool drop_unread_varyings(std::string& vs, std::string& fs, bool two_side, bool flat) {
    struct Varying {
        const char *out, *in, *global, *global_in;
        bool read;
    };
    const Varying varyings[] = {
        {"out vec3 eye_position;", "in vec3 eye_position;", "vec3 eye_position;", "vec3 eye_position = vec3(0.0);", false},
        {"out vec3 eye_normal;", "in vec3 eye_normal;", "vec3 eye_normal;", "vec3 eye_normal = vec3(0.0);", false},
        {"smooth out vec4 front_color;", "smooth in vec4 front_color;", "vec4 front_color;",
         "vec4 front_color = vec4(0.0);", !flat},
        {"smooth out vec4 back_color;", "smooth in vec4 back_color;", "vec4 back_color;", "vec4 back_color = vec4(0.0);",
         !flat && two_side},
        {"flat out vec4 front_color_flat;", "flat in vec4 front_color_flat;", "vec4 front_color_flat;",
         "vec4 front_color_flat = vec4(0.0);", flat},
        {"flat out vec4 back_color_flat;", "flat in vec4 back_color_flat;", "vec4 back_color_flat;",
         "vec4 back_color_flat = vec4(0.0);", flat && two_side},
    };
    for (const Varying& v : varyings)
        if (!v.read && !(replace_once(vs, v.out, v.global) && replace_once(fs, v.in, v.global_in))) return false;
    return true;
}

}  // namespace

int gl33_variant_key(const TracedGlState& st) {
    const LightBranches b = light_branches(st);
    const bool two_side = st.light_model.two_side, flat = st.shade_model == ShadeModel::Flat;
    const int common = (b.spot ? 1 : 0) | (b.attenuated ? 2 : 0) | (b.positional ? 4 : 0) | (b.directional ? 8 : 0) |
                       (st.light_model.local_viewer ? 16 : 0) | (st.normalize ? 32 : 0) | (st.lighting ? 64 : 0);
    return ((b.first * 16 + b.end) * 2 + (two_side ? 1 : 0)) * 2 + (flat ? 1 : 0) + (common << 12);
}

std::optional<Gl33VariantSources> gl33_variant_sources(std::string vs, std::string fs, const TracedGlState& st) {
    const LightBranches b = light_branches(st);
    const bool two_side = st.light_model.two_side, flat = st.shade_model == ShadeModel::Flat;
    const std::string loop = "for (int i = 0; i < 8; ++i) {";
    const std::string loop_now = "for (int i = " + std::to_string(b.first) + "; i < " + std::to_string(b.end) + "; ++i) {";
    const std::string decl = "uniform bool  two_side;", two_side_now = "const bool    two_side = " + constant(two_side) + ";";
    const std::string flat_decl = "uniform bool flat_shading;";  // the fragment shader's only
    const std::string flat_now = "const bool flat_shading = " + constant(flat) + ";";
    if (!(replace_once(vs, loop, loop_now) && replace_once(fs, loop, loop_now) && replace_once(vs, decl, two_side_now) &&
          replace_once(fs, decl, two_side_now) && replace_once(fs, flat_decl, flat_now)))
        return std::nullopt;
    fold_light_branches(vs, b, st);
    fold_light_branches(fs, b, st);
    if (!drop_unread_varyings(vs, fs, two_side, flat)) return std::nullopt;
    return Gl33VariantSources{std::move(vs), std::move(fs)};
}

}  // namespace gt
