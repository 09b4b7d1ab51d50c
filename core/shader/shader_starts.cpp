// shader_starts.cpp: the starting programs of a student's shader (shader_starts.h).
#include "core/shader/shader_starts.h"

#include "core/render/gl33.h"
#include "core/render/phong.h"
#include "core/shader/glsl_source.h"

namespace gt {

namespace {

// Written for gltutor after the lecture's structure (eye space, reflect, one light's products).
const char* lecture_vertex() {
    return R"(// Phong shading, vertex stage: hand the fragment stage what it needs in
// eye space, where the eye sits at the origin.
varying vec3 eye_point;
varying vec3 eye_normal;

void main()
{
    eye_point = vec3(gl_ModelViewMatrix * gl_Vertex);
    eye_normal = normalize(gl_NormalMatrix * gl_Normal);
    gl_Position = ftransform();
}
)";
}

const char* lecture_fragment() {
    return R"(// Phong shading, fragment stage: light 0 at every pixel.
varying vec3 eye_point;
varying vec3 eye_normal;

void main()
{
    vec3 n = normalize(eye_normal);
    vec3 to_light = normalize(gl_LightSource[0].position.xyz - eye_point);
    vec3 to_eye = normalize(-eye_point);
    vec3 mirrored = reflect(-to_light, n);

    vec4 ambient = gl_FrontLightProduct[0].ambient;
    vec4 diffuse = gl_FrontLightProduct[0].diffuse * max(dot(n, to_light), 0.0);
    vec4 specular = gl_FrontLightProduct[0].specular
                  * pow(max(dot(mirrored, to_eye), 0.0), gl_FrontMaterial.shininess);

    gl_FragColor = gl_FrontLightModelProduct.sceneColor + ambient + diffuse + specular;
}
)";
}

}  // namespace

const std::vector<ShaderStartInfo>& shader_starts() {
    static const std::vector<ShaderStartInfo> starts = {
        {ShaderStart::LecturePhong, "lecture-phong", "The lecture's Phong"},
        {ShaderStart::GlEquation, "gl-equation", "GL's equation per pixel"},
        {ShaderStart::ShaderVersion, "shader-version", "The Shader version (GLSL 3.30)"},
    };
    return starts;
}

StudentShader shader_start(ShaderStart start) {
    switch (start) {
    case ShaderStart::LecturePhong: return {lecture_vertex(), lecture_fragment()};
    case ShaderStart::GlEquation: return {phong_vertex_source(), phong_fragment_source()};
    case ShaderStart::ShaderVersion: return {gl33_vertex_source(), gl33_fragment_source()};
    }
    return {};
}

void complete_student_shader(StudentShader& s) {
    if (s.vertex.empty() == s.fragment.empty()) return;
    const std::string& given = s.vertex.empty() ? s.fragment : s.vertex;
    const StudentShader start = shader_start(glsl_dialect(given) == GlslDialect::Core330
                                                 ? ShaderStart::ShaderVersion
                                                 : ShaderStart::LecturePhong);
    if (s.vertex.empty()) s.vertex = start.vertex;
    else s.fragment = start.fragment;
}

}  // namespace gt
