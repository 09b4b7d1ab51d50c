// phong.cpp: the GLSL 1.20 per-pixel version of the GL 2.1 lighting equation.
#include "core/render/phong.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <vector>

namespace gt {

const char* phong_vertex_source() {
    return R"(#version 120
// Per-pixel Phong: pass the eye-space position and normal on; the fragment shader lights.
varying vec3 eye_position;
varying vec3 eye_normal;
void main() {
    eye_position = vec3(gl_ModelViewMatrix * gl_Vertex);
    eye_normal = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
)";
}

const char* phong_fragment_source() {
    return R"(#version 120
// The GL 2.1 fixed-function lighting equation (section 2.14.1), evaluated per pixel, from the
// same state glLightfv, glMaterialfv and glLightModel set.
varying vec3 eye_position;
varying vec3 eye_normal;
uniform bool local_viewer;   // GL_LIGHT_MODEL_LOCAL_VIEWER: GLSL has no built-in for it
uniform bool two_side;       // GL_LIGHT_MODEL_TWO_SIDE
uniform int lights_enabled;  // bit i: glEnable(GL_LIGHTi)

vec4 shade(vec3 n, gl_MaterialParameters m) {
    vec3 color = m.emission.rgb + m.ambient.rgb * gl_LightModel.ambient.rgb;
    vec3 v = local_viewer ? normalize(-eye_position) : vec3(0.0, 0.0, 1.0);
    for (int i = 0; i < 8; ++i) {
        if (mod(floor(float(lights_enabled) / exp2(float(i))), 2.0) < 0.5) continue;
        gl_LightSourceParameters light = gl_LightSource[i];
        vec3 l;
        float attenuation = 1.0;
        if (light.position.w != 0.0) {
            vec3 d = light.position.xyz / light.position.w - eye_position;
            float dist = length(d);
            l = d / dist;
            attenuation = 1.0 / (light.constantAttenuation + light.linearAttenuation * dist +
                                 light.quadraticAttenuation * dist * dist);
        } else {
            l = normalize(light.position.xyz);
        }
        float spot = 1.0;
        if (light.spotCutoff != 180.0) {
            float c = dot(-l, normalize(light.spotDirection));
            spot = c < light.spotCosCutoff ? 0.0 : pow(max(c, 0.0), light.spotExponent);
        }
        float n_dot_l = max(dot(n, l), 0.0);
        vec3 h = normalize(l + v);
        float specular = n_dot_l > 0.0 ? pow(max(dot(n, h), 0.0), m.shininess) : 0.0;
        color += attenuation * spot * (m.ambient.rgb * light.ambient.rgb +
                                       n_dot_l * m.diffuse.rgb * light.diffuse.rgb +
                                       specular * m.specular.rgb * light.specular.rgb);
    }
    return vec4(clamp(color, 0.0, 1.0), m.diffuse.a);
}

void main() {
    vec3 n = normalize(eye_normal);
    if (two_side && !gl_FrontFacing)
        gl_FragColor = shade(-n, gl_BackMaterial);
    else
        gl_FragColor = shade(n, gl_FrontMaterial);
}
)";
}

namespace {

std::string shader_log(GLuint shader) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> buf(static_cast<size_t>(len > 0 ? len : 1));
    glGetShaderInfoLog(shader, static_cast<GLsizei>(buf.size()), nullptr, buf.data());
    return buf.data();
}

}  // namespace

ShaderBuild build_program(const std::string& vertex_source, const std::string& fragment_source) {
    ShaderBuild out;
    GLuint shaders[2] = {glCreateShader(GL_VERTEX_SHADER), glCreateShader(GL_FRAGMENT_SHADER)};
    const std::string* sources[2] = {&vertex_source, &fragment_source};
    static const char* names[2] = {"vertex shader", "fragment shader"};
    bool ok = true;
    for (int i = 0; i < 2; ++i) {
        const char* src = sources[i]->c_str();
        glShaderSource(shaders[i], 1, &src, nullptr);
        glCompileShader(shaders[i]);
        GLint status = 0;
        glGetShaderiv(shaders[i], GL_COMPILE_STATUS, &status);
        if (!status) {
            ok = false;
            out.log += std::string(names[i]) + ": " + shader_log(shaders[i]);
        }
    }
    if (ok) {
        GLuint prog = glCreateProgram();
        glAttachShader(prog, shaders[0]);
        glAttachShader(prog, shaders[1]);
        glLinkProgram(prog);
        GLint status = 0;
        glGetProgramiv(prog, GL_LINK_STATUS, &status);
        if (status) {
            out.program = prog;
        } else {
            GLint len = 0;
            glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
            std::vector<char> buf(static_cast<size_t>(len > 0 ? len : 1));
            glGetProgramInfoLog(prog, static_cast<GLsizei>(buf.size()), nullptr, buf.data());
            out.log += std::string("link: ") + buf.data();
            glDeleteProgram(prog);
        }
    }
    glDeleteShader(shaders[0]);
    glDeleteShader(shaders[1]);
    return out;
}

}  // namespace gt
