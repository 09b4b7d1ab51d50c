// params.cpp: the rows of the parameter table and the material presets.
#include "core/state/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gt {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::string fmt_num(float v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
    return buf;
}

ParamDesc floats(std::string path, int count, float lo, float hi, float step, std::string gl,
                 std::string help, std::function<float*(Scene&)> acc) {
    ParamDesc p;
    p.path = std::move(path);
    p.kind = ParamKind::Float;
    p.count = count;
    p.min = lo;
    p.max = hi;
    p.step = step;
    p.gl_name = std::move(gl);
    p.help = std::move(help);
    p.floats = std::move(acc);
    return p;
}

ParamDesc flag(std::string path, std::string gl, std::string help,
               std::function<bool*(Scene&)> acc) {
    ParamDesc p;
    p.path = std::move(path);
    p.kind = ParamKind::Bool;
    p.min = 0;
    p.max = 1;
    p.step = 1;
    p.gl_name = std::move(gl);
    p.help = std::move(help);
    p.flag = std::move(acc);
    return p;
}

ParamDesc choice(std::string path, std::vector<std::string> names, std::string gl,
                 std::string help, std::function<int(const Scene&)> get,
                 std::function<void(Scene&, int)> set) {
    ParamDesc p;
    p.path = std::move(path);
    p.kind = ParamKind::Choice;
    p.min = 0;
    p.max = static_cast<float>(names.size() - 1);
    p.step = 1;
    p.choices = std::move(names);
    p.gl_name = std::move(gl);
    p.help = std::move(help);
    p.get_int = std::move(get);
    p.set_int = std::move(set);
    return p;
}

void add_material_rows(std::vector<ParamDesc>& t, const std::string& face, Material Scene::*m) {
    const std::string base = "material." + face + ".";
    const std::string side = face == "front" ? "front" : "back";
    t.push_back(floats(base + "ambient", 4, 0, 1, 0.005f, "GL_AMBIENT",
                       "Specifies the ambient RGBA reflectance of the " + side + " material.",
                       [m](Scene& s) { return (s.*m).ambient.data(); }));
    t.push_back(floats(base + "diffuse", 4, 0, 1, 0.005f, "GL_DIFFUSE",
                       "Specifies the diffuse RGBA reflectance of the " + side + " material.",
                       [m](Scene& s) { return (s.*m).diffuse.data(); }));
    t.push_back(floats(base + "specular", 4, 0, 1, 0.005f, "GL_SPECULAR",
                       "Specifies the specular RGBA reflectance of the " + side + " material.",
                       [m](Scene& s) { return (s.*m).specular.data(); }));
    t.push_back(floats(base + "emission", 4, 0, 1, 0.005f, "GL_EMISSION",
                       "Specifies the RGBA emitted light intensity of the " + side + " material.",
                       [m](Scene& s) { return (s.*m).emission.data(); }));
    t.push_back(floats(base + "shininess", 1, 0, 128, 0.25f, "GL_SHININESS",
                       "Specifies the specular exponent of the " + side + " material.",
                       [m](Scene& s) { return &(s.*m).shininess; }));
}

std::vector<ParamDesc> build_table() {
    std::vector<ParamDesc> t;
    for (int i = 0; i < kMaxLights; ++i) {
        const std::string b = "lights[" + std::to_string(i) + "].";
        const std::string n = "GL_LIGHT" + std::to_string(i);
        auto row = [&](ParamDesc p) {
            p.light = i;
            t.push_back(std::move(p));
        };
        row(flag(b + "enabled", n, "Enables light " + std::to_string(i) + " (glEnable(" + n + ")).",
                 [i](Scene& s) { return &s.lights[i].enabled; }));
        row(floats(b + "position", 4, -100, 100, 0.01f, "GL_POSITION",
                   "Specifies the position of the light in homogeneous object coordinates "
                   "(w = 0: a directional light).",
                   [i](Scene& s) { return s.lights[i].position.data(); }));
        row(floats(b + "ambient", 4, 0, 1, 0.005f, "GL_AMBIENT",
                   "Specifies the ambient RGBA intensity of the light.",
                   [i](Scene& s) { return s.lights[i].ambient.data(); }));
        row(floats(b + "diffuse", 4, 0, 1, 0.005f, "GL_DIFFUSE",
                   "Specifies the diffuse RGBA intensity of the light.",
                   [i](Scene& s) { return s.lights[i].diffuse.data(); }));
        row(floats(b + "specular", 4, 0, 1, 0.005f, "GL_SPECULAR",
                   "Specifies the specular RGBA intensity of the light.",
                   [i](Scene& s) { return s.lights[i].specular.data(); }));
        row(floats(b + "spot_direction", 3, -100, 100, 0.01f, "GL_SPOT_DIRECTION",
                   "Specifies the direction of the light in homogeneous object coordinates.",
                   [i](Scene& s) { return s.lights[i].spot_direction.data(); }));
        row(floats(b + "spot_exponent", 1, 0, 128, 0.25f, "GL_SPOT_EXPONENT",
                   "Specifies the intensity distribution of the light.",
                   [i](Scene& s) { return &s.lights[i].spot_exponent; }));
        {
            ParamDesc p = floats(b + "spot_cutoff", 1, 0, 180, 0.25f, "GL_SPOT_CUTOFF",
                                 "Specifies the maximum spread angle of the light "
                                 "(180 = not a spotlight).",
                                 [i](Scene& s) { return &s.lights[i].spot_cutoff; });
            p.cutoff_special = true;
            row(std::move(p));
        }
        row(floats(b + "constant_attenuation", 1, 0, kInf, 0.01f, "GL_CONSTANT_ATTENUATION",
                   "Specifies the constant attenuation factor.",
                   [i](Scene& s) { return &s.lights[i].constant_attenuation; }));
        row(floats(b + "linear_attenuation", 1, 0, kInf, 0.01f, "GL_LINEAR_ATTENUATION",
                   "Specifies the linear attenuation factor.",
                   [i](Scene& s) { return &s.lights[i].linear_attenuation; }));
        row(floats(b + "quadratic_attenuation", 1, 0, kInf, 0.01f, "GL_QUADRATIC_ATTENUATION",
                   "Specifies the quadratic attenuation factor.",
                   [i](Scene& s) { return &s.lights[i].quadratic_attenuation; }));
    }
    add_material_rows(t, "front", &Scene::front);
    add_material_rows(t, "back", &Scene::back);
    t.push_back(floats("light_model.ambient", 4, 0, 1, 0.005f, "GL_LIGHT_MODEL_AMBIENT",
                       "Specifies the ambient RGBA intensity of the entire scene.",
                       [](Scene& s) { return s.light_model.ambient.data(); }));
    t.push_back(flag("light_model.local_viewer", "GL_LIGHT_MODEL_LOCAL_VIEWER",
                     "Specifies how specular reflection angles are computed (local or infinite "
                     "viewer).",
                     [](Scene& s) { return &s.light_model.local_viewer; }));
    t.push_back(flag("light_model.two_side", "GL_LIGHT_MODEL_TWO_SIDE",
                     "Specifies whether one- or two-sided lighting calculations are done.",
                     [](Scene& s) { return &s.light_model.two_side; }));
    t.push_back(floats("camera.eye", 3, -20, 20, 0.01f, "",
                       "Specifies the position of the eye point.",
                       [](Scene& s) { return s.camera.eye.data(); }));
    t.push_back(floats("camera.center", 3, -20, 20, 0.01f, "",
                       "Specifies the position of the reference point.",
                       [](Scene& s) { return s.camera.center.data(); }));
    t.push_back(floats("camera.up", 3, -1, 1, 0.005f, "",
                       "Specifies the direction of the up vector.",
                       [](Scene& s) { return s.camera.up.data(); }));
    t.push_back(floats("camera.fovy", 1, 1, 179, 0.25f, "",
                       "Specifies the field of view angle, in degrees, in the y direction.",
                       [](Scene& s) { return &s.camera.fovy; }));
    t.push_back(floats("camera.near", 1, 0.01f, 100, 0.01f, "",
                       "Specifies the distance from the viewer to the near clipping plane.",
                       [](Scene& s) { return &s.camera.znear; }));
    t.push_back(floats("camera.far", 1, 0.02f, 1000, 0.05f, "",
                       "Specifies the distance from the viewer to the far clipping plane.",
                       [](Scene& s) { return &s.camera.zfar; }));
    t.push_back(choice(
        "shade_model", {"smooth", "flat"}, "GL_SHADE_MODEL",
        "Specifies a symbolic value representing a shading technique (GL_SMOOTH or GL_FLAT).",
        [](const Scene& s) { return static_cast<int>(s.shade_model); },
        [](Scene& s, int v) { s.shade_model = static_cast<ShadeModel>(v); }));
    t.push_back(choice(
        "light_space", {"world", "eye", "object"}, "",
        "Where GL_POSITION is given: after gluLookAt (world: the light stays put), before it "
        "(eye: the light moves with the eye) or with the model's rotation (object).",
        [](const Scene& s) { return static_cast<int>(s.light_space); },
        [](Scene& s, int v) { s.light_space = static_cast<LightSpace>(v); }));
    t.push_back(choice(
        "tutor", {"lightmaterial", "lightposition"}, "", "Which tutor this state belongs to.",
        [](const Scene& s) { return static_cast<int>(s.tutor); },
        [](Scene& s, int v) { s.tutor = static_cast<Tutor>(v); }));
    t.push_back(choice(
        "polygon_mode", {"fill", "line", "fill_and_line"}, "GL_POLYGON_MODE",
        "Specifies how polygons are rasterized: filled, as lines, or filled with the wireframe "
        "on top (glPolygonOffset).",
        [](const Scene& s) { return static_cast<int>(s.polygon_mode); },
        [](Scene& s, int v) { s.polygon_mode = static_cast<PolygonMode>(v); }));
    t.push_back(choice(
        "shading", {"fixed", "phong", "split"}, "",
        "Who evaluates the lighting: fixed function per vertex (Gouraud), GLSL per pixel "
        "(Phong), or both side by side.",
        [](const Scene& s) { return static_cast<int>(s.shading); },
        [](Scene& s, int v) { s.shading = static_cast<Shading>(v); }));
    t.push_back(flag("terms.emission", "", "Shows the emission term (off: material emission zeroed).",
                     [](Scene& s) { return &s.terms.emission; }));
    t.push_back(flag("terms.ambient", "", "Shows the ambient terms (off: material ambient zeroed).",
                     [](Scene& s) { return &s.terms.ambient; }));
    t.push_back(flag("terms.diffuse", "", "Shows the diffuse terms (off: material diffuse zeroed).",
                     [](Scene& s) { return &s.terms.diffuse; }));
    t.push_back(flag("terms.specular", "", "Shows the specular terms (off: material specular zeroed).",
                     [](Scene& s) { return &s.terms.specular; }));
    t.push_back(flag("normalize", "GL_NORMALIZE",
                     "If enabled, normal vectors are scaled to unit length after transformation.",
                     [](Scene& s) { return &s.normalize; }));
    t.push_back(floats("model_scale", 3, 0.1f, 4, 0.01f, "",
                       "Scales the model (glScalef): the normals scale too, unless GL_NORMALIZE "
                       "is enabled.",
                       [](Scene& s) { return s.model_scale.data(); }));
    {
        ParamDesc p;
        p.path = "model.name";
        p.kind = ParamKind::String;
        p.help = "The model drawn: a model's name (gltutor models) or a path to a .obj file.";
        p.text = [](Scene& s) { return &s.model.name; };
        p.text_legal = "a model name or a path to a .obj file";
        t.push_back(std::move(p));
    }
    // A student's program (core/shader/): the whole source of one stage is one value, free or
    // locked as a whole in an exercise.
    for (const bool vertex : {true, false}) {
        ParamDesc p;
        p.path = vertex ? "shader.vertex" : "shader.fragment";
        p.kind = ParamKind::String;
        p.help = vertex ? "The student's vertex shader (GLSL): where each vertex goes and what it passes on."
                        : "The student's fragment shader (GLSL): the colour of each pixel.";
        p.text = vertex ? +[](Scene& s) { return &s.shader.vertex; } : +[](Scene& s) { return &s.shader.fragment; };
        p.text_legal = "GLSL source of at most 65536 bytes: no #version (GLSL 1.10), #version 110, 120 or 330";
        p.optional_text = true;
        t.push_back(std::move(p));
    }
    {
        ParamDesc p;
        p.path = "model.tessellation";
        p.kind = ParamKind::Int;
        p.min = 1;
        p.max = 64;
        p.step = 0.1f;
        p.help = "Subdivisions per patch side or per ring of the built-in model.";
        p.get_int = [](const Scene& s) { return s.model.tessellation; };
        p.set_int = [](Scene& s, int v) { s.model.tessellation = v; };
        t.push_back(std::move(p));
    }
    t.push_back(floats("rotation", 3, -360, 360, 0.5f, "",
                       "Object rotation in degrees about x, y and z (glRotatef).",
                       [](Scene& s) { return s.rotation.data(); }));
    t.push_back(floats("clear_color", 4, 0, 1, 0.005f, "",
                       "Specifies the red, green, blue and alpha values used by glClear.",
                       [](Scene& s) { return s.clear_color.data(); }));
    return t;
}

}  // namespace

std::string ParamDesc::range_text() const {
    switch (kind) {
    case ParamKind::Bool: return "true or false";
    case ParamKind::String: return text_legal;
    case ParamKind::Choice: {
        std::string r = "one of ";
        for (size_t i = 0; i < choices.size(); ++i) r += (i ? ", " : "") + choices[i];
        return r;
    }
    default: break;
    }
    if (cutoff_special) return "[0, 90] or exactly 180";
    if (std::isinf(max)) return ">= " + fmt_num(min);
    return "[" + fmt_num(min) + ", " + fmt_num(max) + "]";
}

float ParamDesc::clamp(float v) const {
    if (std::isnan(v)) return min;
    if (cutoff_special) {
        if (v > 90) return 180;  // past 90 the light stops being a spotlight
        return std::max(v, 0.0f);
    }
    return std::clamp(v, min, max);
}

bool ParamDesc::in_range(float v) const {
    if (std::isnan(v)) return false;
    if (cutoff_special) return (v >= 0 && v <= 90) || v == 180;
    return v >= min && v <= max;
}

const std::vector<ParamDesc>& param_table() {
    static const std::vector<ParamDesc> table = build_table();
    return table;
}

const ParamDesc* find_param(std::string_view path) {
    for (const auto& p : param_table())
        if (p.path == path) return &p;
    return nullptr;
}

float set_param(Scene& s, const ParamDesc& p, int component, float value) {
    switch (p.kind) {
    case ParamKind::Float: {
        float* f = p.floats(s);
        f[component] = p.clamp(value);
        return f[component];
    }
    case ParamKind::Bool: *p.flag(s) = value >= 0.5f; return *p.flag(s) ? 1.0f : 0.0f;
    case ParamKind::Int:
    case ParamKind::Choice: {
        int v = static_cast<int>(std::lround(p.clamp(value)));
        p.set_int(s, v);
        return static_cast<float>(v);
    }
    case ParamKind::String: break;
    }
    return 0;
}

int clamp_scene(Scene& s) {
    int changed = 0;
    for (const auto& p : param_table()) {
        if (p.kind != ParamKind::Float) continue;
        float* f = p.floats(s);
        for (int c = 0; c < p.count; ++c) {
            float v = p.clamp(f[c]);
            if (v != f[c] || std::isnan(f[c])) {
                f[c] = v;
                ++changed;
            }
        }
    }
    return changed;
}

const std::vector<MaterialPreset>& material_presets() {
    // Ambient, diffuse, specular RGBA and shininess, as the classic lightmaterial tutor
    // lists them (after McReynolds and Blythe). Shininess is the table's value times 128.
    static const std::vector<MaterialPreset> presets = {
        {"Brass", {{0.329412f, 0.223529f, 0.027451f, 1}, {0.780392f, 0.568627f, 0.113725f, 1},
                   {0.992157f, 0.941176f, 0.807843f, 1}, {0, 0, 0, 1}, 27.8974f}},
        {"Bronze", {{0.2125f, 0.1275f, 0.054f, 1}, {0.714f, 0.4284f, 0.18144f, 1},
                    {0.393548f, 0.271906f, 0.166721f, 1}, {0, 0, 0, 1}, 25.6f}},
        {"Polished Bronze", {{0.25f, 0.148f, 0.06475f, 1}, {0.4f, 0.2368f, 0.1036f, 1},
                             {0.774597f, 0.458561f, 0.200621f, 1}, {0, 0, 0, 1}, 76.8f}},
        {"Chrome", {{0.25f, 0.25f, 0.25f, 1}, {0.4f, 0.4f, 0.4f, 1},
                    {0.774597f, 0.774597f, 0.774597f, 1}, {0, 0, 0, 1}, 76.8f}},
        {"Copper", {{0.19125f, 0.0735f, 0.0225f, 1}, {0.7038f, 0.27048f, 0.0828f, 1},
                    {0.256777f, 0.137622f, 0.086014f, 1}, {0, 0, 0, 1}, 12.8f}},
        {"Polished Copper", {{0.2295f, 0.08825f, 0.0275f, 1}, {0.5508f, 0.2118f, 0.066f, 1},
                             {0.580594f, 0.223257f, 0.0695701f, 1}, {0, 0, 0, 1}, 51.2f}},
        {"Gold", {{0.24725f, 0.1995f, 0.0745f, 1}, {0.75164f, 0.60648f, 0.22648f, 1},
                  {0.628281f, 0.555802f, 0.366065f, 1}, {0, 0, 0, 1}, 51.2f}},
        {"Polished Gold", {{0.24725f, 0.2245f, 0.0645f, 1}, {0.34615f, 0.3143f, 0.0903f, 1},
                           {0.797357f, 0.723991f, 0.208006f, 1}, {0, 0, 0, 1}, 83.2f}},
        {"Pewter", {{0.105882f, 0.058824f, 0.113725f, 1}, {0.427451f, 0.470588f, 0.541176f, 1},
                    {0.333333f, 0.333333f, 0.521569f, 1}, {0, 0, 0, 1}, 9.84615f}},
        {"Silver", {{0.19225f, 0.19225f, 0.19225f, 1}, {0.50754f, 0.50754f, 0.50754f, 1},
                    {0.508273f, 0.508273f, 0.508273f, 1}, {0, 0, 0, 1}, 51.2f}},
        {"Polished Silver", {{0.23125f, 0.23125f, 0.23125f, 1}, {0.2775f, 0.2775f, 0.2775f, 1},
                             {0.773911f, 0.773911f, 0.773911f, 1}, {0, 0, 0, 1}, 89.6f}},
        {"Emerald", {{0.0215f, 0.1745f, 0.0215f, 0.55f}, {0.07568f, 0.61424f, 0.07568f, 0.55f},
                     {0.633f, 0.727811f, 0.633f, 0.55f}, {0, 0, 0, 1}, 76.8f}},
        {"Jade", {{0.135f, 0.2225f, 0.1575f, 0.95f}, {0.54f, 0.89f, 0.63f, 0.95f},
                  {0.316228f, 0.316228f, 0.316228f, 0.95f}, {0, 0, 0, 1}, 12.8f}},
        {"Obsidian", {{0.05375f, 0.05f, 0.06625f, 0.82f}, {0.18275f, 0.17f, 0.22525f, 0.82f},
                      {0.332741f, 0.328634f, 0.346435f, 0.82f}, {0, 0, 0, 1}, 38.4f}},
        {"Pearl", {{0.25f, 0.20725f, 0.20725f, 0.922f}, {1.0f, 0.829f, 0.829f, 0.922f},
                   {0.296648f, 0.296648f, 0.296648f, 0.922f}, {0, 0, 0, 1}, 11.264f}},
        {"Ruby", {{0.1745f, 0.01175f, 0.01175f, 0.55f}, {0.61424f, 0.04136f, 0.04136f, 0.55f},
                  {0.727811f, 0.626959f, 0.626959f, 0.55f}, {0, 0, 0, 1}, 76.8f}},
        {"Turquoise", {{0.1f, 0.18725f, 0.1745f, 0.8f}, {0.396f, 0.74151f, 0.69102f, 0.8f},
                       {0.297254f, 0.30829f, 0.306678f, 0.8f}, {0, 0, 0, 1}, 12.8f}},
        {"Black Plastic", {{0.0f, 0.0f, 0.0f, 1}, {0.01f, 0.01f, 0.01f, 1},
                           {0.50f, 0.50f, 0.50f, 1}, {0, 0, 0, 1}, 32.0f}},
        {"Black Rubber", {{0.02f, 0.02f, 0.02f, 1}, {0.01f, 0.01f, 0.01f, 1},
                          {0.4f, 0.4f, 0.4f, 1}, {0, 0, 0, 1}, 10.0f}},
    };
    return presets;
}

std::optional<Material> find_preset(std::string_view name) {
    for (const auto& p : material_presets())
        if (name == p.name) return p.material;
    return std::nullopt;
}

}  // namespace gt
