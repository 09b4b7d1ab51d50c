// scene.h: the plain data every tutor edits. No GL, no windowing.
//
// Field names follow the OpenGL names (spot_cutoff, quadratic_attenuation, ...) so that the
// JSON state file, the parameter table and the printed C code all speak the same language.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace gt {

using Vec3 = std::array<float, 3>;
using Vec4 = std::array<float, 4>;

constexpr int kMaxLights = 8;

struct Light {
    bool enabled = false;
    Vec4 position{0, 0, 1, 0};
    Vec4 ambient{0, 0, 0, 1};
    Vec4 diffuse{0, 0, 0, 1};
    Vec4 specular{0, 0, 0, 1};
    Vec3 spot_direction{0, 0, -1};
    float spot_exponent = 0;
    float spot_cutoff = 180;
    float constant_attenuation = 1;
    float linear_attenuation = 0;
    float quadratic_attenuation = 0;

    bool is_spot() const { return spot_cutoff != 180.0f; }
    bool operator==(const Light&) const = default;
};

struct Material {
    Vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    Vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
    Vec4 specular{0, 0, 0, 1};
    Vec4 emission{0, 0, 0, 1};
    float shininess = 0;
    bool operator==(const Material&) const = default;
};

struct LightModel {
    Vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    bool local_viewer = false;
    bool two_side = false;
    bool operator==(const LightModel&) const = default;
};

struct Camera {
    Vec3 eye{0, 0, 3};
    Vec3 center{0, 0, 0};
    Vec3 up{0, 1, 0};
    float fovy = 60;   // degrees, gluPerspective
    float znear = 0.5f;
    float zfar = 8;
    bool operator==(const Camera&) const = default;
};

enum class ShadeModel { Smooth, Flat };

// Where the light position is specified relative to the viewing transform. This is the
// lesson of the lightposition tutor: the same numbers mean different places.
enum class LightSpace {
    World,   // glLightfv(GL_POSITION) after gluLookAt: the light stays put in the world
    Eye,     // glLightfv(GL_POSITION) before gluLookAt: the light moves with the eye
    Object,  // between glPushMatrix/glPopMatrix with the model's rotation: it moves with the model
};

// How the model's polygons are drawn (glPolygonMode), and the lecture's overlay of the lit
// surface with its wireframe on top, separated with glPolygonOffset so the lines do not z-fight.
enum class PolygonMode { Fill, Line, FillAndLine };

// Who evaluates the lighting equation: the fixed-function pipeline per vertex (Gouraud), a
// GLSL 1.20 program per pixel (Phong) reading the same gl_LightSource[] state, or both side by
// side (left half fixed function, right half Phong).
enum class Shading { FixedFunction, Phong, Split };

// Term isolation: a term switched off is zeroed in the scene that is lowered, so the echo
// shows the zeros that really run.
struct Terms {
    bool emission = true;
    bool ambient = true;
    bool diffuse = true;
    bool specular = true;
    bool operator==(const Terms&) const = default;
};

struct ModelChoice {
    std::string name = "torus";  // a built-in or classic model's name, or a path to a .obj file
    int tessellation = 28;       // per-model meaning (torus: sides and rings; teapot: per patch)
    bool operator==(const ModelChoice&) const = default;
};

// A student's GLSL program (docs/shaders.md). Empty: the model is drawn as `shading`
// says. Set: the screen view (and the world view's model) is drawn with this program, which in
// the lecture's dialect reads the very lighting state the command window shows. Checked, bounded
// and compiled by core/shader/; here it is only text.
struct StudentShader {
    std::string vertex;
    std::string fragment;
    bool active() const { return !vertex.empty() || !fragment.empty(); }
    bool operator==(const StudentShader&) const = default;
};

enum class Tutor { LightMaterial, LightPosition };

struct Scene {
    Tutor tutor = Tutor::LightMaterial;
    std::array<Light, kMaxLights> lights{};
    Material front{};
    Material back{};
    LightModel light_model{};
    Camera camera{};
    ShadeModel shade_model = ShadeModel::Smooth;
    LightSpace light_space = LightSpace::World;
    ModelChoice model{};
    Vec3 rotation{0, 0, 0};  // object rotation in degrees about x, y, z (applied x, then y, then z)
    Vec4 clear_color{0.2f, 0.2f, 0.2f, 1};
    PolygonMode polygon_mode = PolygonMode::Fill;
    Shading shading = Shading::FixedFunction;
    Terms terms{};
    bool normalize = false;        // glEnable(GL_NORMALIZE)
    Vec3 model_scale{1, 1, 1};     // glScalef on the model: non-unit normals without GL_NORMALIZE
    StudentShader shader{};        // a student's program; inactive by default
    bool operator==(const Scene&) const = default;
};

const char* tutor_name(Tutor t);
bool parse_tutor(const std::string& s, Tutor& out);

// The classic tutors' starting states.
Scene default_scene(Tutor t);

// The scene that is actually lowered: terms switched off are zeroed.
Scene isolate_terms(const Scene& s);
// One material with the terms switched off zeroed: the scene's (isolate_terms) and each of an
// OBJ model's own materials, which the renderers apply as they draw its groups.
Material isolate_material(const Material& m, const Terms& t);

// Named starting points for lecture demonstrations ("two-lights-teapot", ...).
const std::vector<std::string>& scene_preset_names();
// Applies a preset over `s`; false when the name is unknown.
bool apply_scene_preset(Scene& s, const std::string& name);

}  // namespace gt
