// phong_source.cpp: the GLSL 1.20 per-pixel version of the GL 2.1 lighting equation, as text
// (phong.h). No GL here, so that what only needs the text (the student's starts, the state file)
// links without a GL library.
#include "core/render/phong.h"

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

}  // namespace gt
