// lecture11_shaders.cpp: lecture11's shader exercises, the steps after "Shaders": the student
// edits the lecture's Phong shader (core/shader/shader_starts.h) until their picture matches a
// model answer drawn by the same renderer. Written here as GLSL rather than inside the lesson's
// JSON text, so that a lecturer reads each program as a program; `lesson show lecture11
// --format source` prints them inside the lesson, where they are plain strings.
//   1. the fragment shader without its specular term: add it;
//   2. reflect() against GL's half vector: make the highlight GL's (per pixel);
//   3. the two-light teapot: light both lights in a loop, per pixel (no jerky blue highlight).
#include <string>

#include <nlohmann/json.hpp>

#include "core/lessons/builtin_lessons.h"
#include "core/shader/shader_starts.h"

namespace gt {

namespace {

using json = nlohmann::json;

const char* no_specular_fragment() {
    return R"(// Phong shading, fragment stage: light 0 at every pixel.
// The specular term is missing: add it.
varying vec3 eye_point;
varying vec3 eye_normal;

void main()
{
    vec3 n = normalize(eye_normal);
    vec3 to_light = normalize(gl_LightSource[0].position.xyz - eye_point);
    vec3 to_eye = normalize(-eye_point);

    vec4 ambient = gl_FrontLightProduct[0].ambient;
    vec4 diffuse = gl_FrontLightProduct[0].diffuse * max(dot(n, to_light), 0.0);

    gl_FragColor = gl_FrontLightModelProduct.sceneColor + ambient + diffuse;
}
)";
}

const char* half_vector_fragment() {
    return R"(// Phong shading with GL's own highlight: Blinn's half vector.
varying vec3 eye_point;
varying vec3 eye_normal;

void main()
{
    vec3 n = normalize(eye_normal);
    vec3 to_light = normalize(gl_LightSource[0].position.xyz - eye_point);
    vec3 to_eye = normalize(-eye_point);
    vec3 halfway = normalize(to_light + to_eye);

    vec4 ambient = gl_FrontLightProduct[0].ambient;
    vec4 diffuse = gl_FrontLightProduct[0].diffuse * max(dot(n, to_light), 0.0);
    vec4 specular = gl_FrontLightProduct[0].specular
                  * pow(max(dot(n, halfway), 0.0), gl_FrontMaterial.shininess);

    gl_FragColor = gl_FrontLightModelProduct.sceneColor + ambient + diffuse + specular;
}
)";
}

const char* two_lights_fragment() {
    return R"(// Phong shading, fragment stage: both lights at every pixel.
varying vec3 eye_point;
varying vec3 eye_normal;

void main()
{
    vec3 n = normalize(eye_normal);
    vec3 to_eye = normalize(-eye_point);
    vec4 color = gl_FrontLightModelProduct.sceneColor;
    for (int i = 0; i < 2; ++i) {
        vec3 to_light = normalize(gl_LightSource[i].position.xyz - eye_point);
        vec3 mirrored = reflect(-to_light, n);
        color += gl_FrontLightProduct[i].ambient;
        color += gl_FrontLightProduct[i].diffuse * max(dot(n, to_light), 0.0);
        color += gl_FrontLightProduct[i].specular
               * pow(max(dot(mirrored, to_eye), 0.0), gl_FrontMaterial.shininess);
    }
    gl_FragColor = color;
}
)";
}

// The scene of the first two exercises: the "Shaders" step's teapot, finer, one point light.
json one_light_state(const StudentShader& shader, bool local_viewer) {
    return json{{"model", {{"name", "teapot"}, {"tessellation", 16}}},
                {"rotation", {15, -25, 0}},
                {"lights", {{{"position", {1, 1.5, 3, 1}}}}},
                {"light_model", {{"local_viewer", local_viewer}}},
                {"material", {{"front", {{"ambient", {0.1, 0.1, 0.2, 1}}, {"diffuse", {0.3, 0.3, 0.6, 1}},
                                         {"specular", {1, 1, 1, 1}}, {"shininess", 20}}}}},
                {"shader", {{"vertex", shader.vertex}, {"fragment", shader.fragment}}}};
}

// The lecture's two-light teapot (the preset two-lights-teapot), written out.
json two_lights_state(const StudentShader& shader) {
    return json{{"model", {{"name", "teapot"}, {"tessellation", 10}}},
                {"light_space", "eye"},
                {"clear_color", {0, 0, 0, 1}},
                {"lights", {{{"position", {0.5, 0, 0, 1}}, {"diffuse", {0.2, 0.2, 0.2, 1}}, {"specular", {1, 0.5, 0, 1}}},
                            {{"enabled", true}, {"position", {0, -0.5, 0, 1}}, {"diffuse", {0.5, 0.5, 0.5, 1}},
                             {"specular", {0, 0.5, 1, 1}}}}},
                {"material", {{"front", {{"ambient", {1, 1, 1, 1}}, {"diffuse", {0.5, 0.5, 0.5, 1}},
                                         {"specular", {1, 1, 1, 1}}, {"emission", {0, 0, 0, 1}}, {"shininess", 100}}}}},
                {"shader", {{"vertex", shader.vertex}, {"fragment", shader.fragment}}}};
}

json exercise(const char* title, const char* text, json state, const std::string& answer, double pass,
              std::initializer_list<const char*> hints) {
    json step{{"title", title}, {"text", text}, {"state", std::move(state)},
              {"target", {{"shader", {{"fragment", answer}}}}}, {"free", {"shader.fragment"}}, {"pass", pass},
              {"hints", json::array()}};
    for (const char* h : hints) step["hints"].push_back(h);
    return step;
}

}  // namespace

std::string lecture11_shader_steps() {
    const StudentShader lecture = shader_start(ShaderStart::LecturePhong);
    json steps = json::array();
    steps.push_back(exercise(
        "Write the highlight",
        "Now you write the shader. The Shader page (press h) shows a per-pixel Phong program in the "
        "lecture's own form: the vertex shader hands the eye-space position and normal on, the "
        "fragment shader lights light 0 at every pixel from gl_LightSource[0] and "
        "gl_FrontLightProduct[0], which hold what glLightfv and glMaterialfv set. Drag light_pos in "
        "the code and the light still moves.\n\nThis fragment shader has lost its specular term. "
        "Add it, until your highlight matches the target's.",
        one_light_state({lecture.vertex, no_specular_fragment()}, false), lecture.fragment, 3.0,
        {"The specular term is gl_FrontLightProduct[0].specular times a power of a cosine.",
         "reflect(-to_light, n) mirrors the direction to the light about the normal.",
         "pow(max(dot(mirrored, to_eye), 0.0), gl_FrontMaterial.shininess), times the specular product."}));
    steps.push_back(exercise(
        "GL's highlight: the half vector",
        "The lecture's shader measures the highlight with reflect(): the angle between the mirrored "
        "light and the eye. OpenGL's own equation uses the half vector instead, halfway between the "
        "directions to the light and to the eye, and the cosine of its angle with the normal. The "
        "two give highlights of different sizes at the same shininess.\n\nThe target is GL's "
        "equation per pixel (with a local viewer, as your shader has one). Change the highlight to "
        "use the half vector.",
        one_light_state(lecture, true), half_vector_fragment(), 3.0,
        {"The half vector is normalize(to_light + to_eye).",
         "Replace dot(mirrored, to_eye) by dot(n, halfway); the shininess stays."}));
    steps.push_back(exercise(
        "Two lights, per pixel",
        "The two-light teapot again, now drawn by the lecture's shader, which lights only light 0: the "
        "blue highlight of light 1 is gone. Light both lights, in a loop over i, with "
        "gl_LightSource[i] and gl_FrontLightProduct[i]. Lit per pixel, the blue highlight no longer "
        "jumps from vertex to vertex as the teapot turns.",
        two_lights_state(lecture), two_lights_fragment(), 3.0,
        {"Start the colour at gl_FrontLightModelProduct.sceneColor and add each light's terms to it.",
         "for (int i = 0; i < 2; ++i) { ... gl_LightSource[i] ... gl_FrontLightProduct[i] ... }"}));
    std::string out;
    for (const json& st : steps) {
        // Indented as the lesson's other steps are.
        std::string text = st.dump(2);
        std::string indented = "    ";
        for (char c : text) {
            indented += c;
            if (c == '\n') indented += "    ";
        }
        out += ",\n" + indented;
    }
    return out;
}

}  // namespace gt
