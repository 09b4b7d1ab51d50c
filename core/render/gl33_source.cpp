// gl33_source.cpp: the GLSL 3.30 source of the fixed-function emulator (core/render/gl33.h): the
// lighting function the vertex and fragment shaders share, their main()s, and the world view's
// overlay program. The uniforms are
// named after the C arrays of the fixed-function program (light_pos, material_Kd, ...).
#include <string>

#include "core/render/gl33.h"

namespace gt {

const char* gl33_lighting_source() {
    return R"(// The OpenGL 2.1 fixed-function lighting equation (its section 2.14.1) in GLSL.
// Each uniform holds what a fixed-function call used to set, and is named after the C array
// the classic program passes to that call. light_...[i] is GL_LIGHTi;
// material_...[0] is GL_FRONT and material_...[1] is GL_BACK.
uniform bool  lighting;                // glEnable(GL_LIGHTING)
uniform vec4  color;                   // glColor3f: every vertex's colour when lighting is off
uniform bool  light_enabled[8];        // glEnable(GL_LIGHTi)
uniform vec4  light_pos[8];            // GL_POSITION, in eye space: the modelview in effect at
                                       //   glLightfv times light_pos
uniform vec4  light_Ka[8];             // GL_AMBIENT
uniform vec4  light_Kd[8];             // GL_DIFFUSE
uniform vec4  light_Ks[8];             // GL_SPECULAR
uniform vec3  light_spot_direction[8]; // GL_SPOT_DIRECTION, in eye space (the modelview's 3x3)
uniform float light_spot_exponent[8];  // GL_SPOT_EXPONENT
uniform float light_spot_cutoff[8];    // GL_SPOT_CUTOFF in degrees; 180: not a spotlight
uniform float light_Kc[8];             // GL_CONSTANT_ATTENUATION
uniform float light_Kl[8];             // GL_LINEAR_ATTENUATION
uniform float light_Kq[8];             // GL_QUADRATIC_ATTENUATION
uniform vec4  material_Ka[2];          // GL_AMBIENT
uniform vec4  material_Kd[2];          // GL_DIFFUSE
uniform vec4  material_Ks[2];          // GL_SPECULAR
uniform vec4  material_Ke[2];          // GL_EMISSION
uniform float material_Se[2];          // GL_SHININESS
uniform vec4  lmodel_Ka;               // GL_LIGHT_MODEL_AMBIENT
uniform bool  local_viewer;            // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform bool  two_side;                // GL_LIGHT_MODEL_TWO_SIDE

uniform bool  per_pixel;               // Phong: the fragment stage lights every pixel

// The highlight's strength, (n.H) to the power shininess, and none on the side facing away
// from the light (n.L <= 0). GL defines 0 to the power 0 as 1. This program is held to Mesa's
// fixed function pixel for pixel, and Mesa differs when the shininess is 0: it gives 0 where
// n.H <= 0, and when no side in use has a shininess above 0 it gives (n.L)^(n.L) for a spot or
// attenuated light and 1 for any other. Those corners are Mesa's, kept so the pictures agree.
float highlight(float n_dot_L, float n_dot_H, float shininess, bool attenuated_or_spot) {
    if (n_dot_L <= 0.0) return 0.0;
    if (!per_pixel && material_Se[0] == 0.0 && (!two_side || material_Se[1] == 0.0))
        return attenuated_or_spot ? pow(n_dot_L, n_dot_L) : 1.0;
    return n_dot_H > 0.0 ? pow(n_dot_H, shininess) : 0.0;
}

// The colour of the surface at P with normal n (both in eye space) in material `side`.
vec4 lit_color(vec3 P, vec3 n, int side) {
    if (!lighting) return color;
    vec3 sum = material_Ke[side].rgb + material_Ka[side].rgb * lmodel_Ka.rgb;
    // Towards the eye: from P with a local viewer, else straight along +z.
    vec3 V = local_viewer ? normalize(-P) : vec3(0.0, 0.0, 1.0);
    for (int i = 0; i < 8; ++i) {
        if (!light_enabled[i]) continue;
        vec3 L;                    // towards the light
        float attenuation = 1.0;   // a directional light (w = 0) is not attenuated
        if (light_pos[i].w != 0.0) {
            vec3 d = light_pos[i].xyz / light_pos[i].w - P;
            float dist = length(d);
            L = d / dist;
            attenuation = 1.0 / (light_Kc[i] + light_Kl[i] * dist + light_Kq[i] * dist * dist);
        } else {
            L = normalize(light_pos[i].xyz);
        }
        float spot = 1.0;
        if (light_spot_cutoff[i] != 180.0) {
            float c = dot(-L, normalize(light_spot_direction[i]));
            spot = c >= cos(radians(light_spot_cutoff[i])) ? pow(c, light_spot_exponent[i]) : 0.0;
        }
        float n_dot_L = dot(n, L);
        float n_dot_H = dot(n, normalize(L + V));
        bool attenuated_or_spot = (light_pos[i].w != 0.0 && (light_Kc[i] != 1.0 || light_Kl[i] != 0.0 ||
                                   light_Kq[i] != 0.0)) || light_spot_cutoff[i] != 180.0;
        float specular = highlight(n_dot_L, n_dot_H, material_Se[side], attenuated_or_spot);
        sum += attenuation * spot * (light_Ka[i].rgb * material_Ka[side].rgb +
                                     max(n_dot_L, 0.0) * light_Kd[i].rgb * material_Kd[side].rgb +
                                     specular * light_Ks[i].rgb * material_Ks[side].rgb);
    }
    return vec4(clamp(sum, 0.0, 1.0), clamp(material_Kd[side].a, 0.0, 1.0));
}
)";
}

const char* gl33_vertex_main() {
    return R"(// The vertex stage: what fixed function does per vertex.
layout(location = 0) in vec3 position;  // the model's vertices
layout(location = 1) in vec3 normal;    // and normals (glNormalPointer)
uniform mat4 modelview;                 // the modelview matrix in effect at the draw
uniform mat4 modelview_projection;      // projection * modelview
uniform mat3 normal_matrix;             // the inverse transpose of modelview's upper 3x3
uniform bool normalize_normals;         // glEnable(GL_NORMALIZE)
out vec3 eye_position;
out vec3 eye_normal;
smooth out vec4 front_color;            // glShadeModel(GL_SMOOTH): interpolated
smooth out vec4 back_color;
flat out vec4 front_color_flat;         // GL_FLAT: each triangle takes its last vertex's
flat out vec4 back_color_flat;          //   colour (the provoking vertex, as in GL)

void main() {
    vec3 P = vec3(modelview * vec4(position, 1.0));
    vec3 n = normal_matrix * normal;
    eye_position = P;
    eye_normal = n;                     // Phong normalizes it per pixel
    if (normalize_normals) n = normalize(n);
    vec4 front = vec4(0.0), back = vec4(0.0);
    if (!per_pixel) {
        front = lit_color(P, n, 0);
        // Two-sided lighting lights the back with the back material and the reversed normal.
        back = two_side ? lit_color(P, -n, 1) : front;
    }
    front_color = front;
    back_color = back;
    front_color_flat = front;
    back_color_flat = back;
    gl_Position = modelview_projection * vec4(position, 1.0);
}
)";
}

const char* gl33_fragment_main() {
    return R"(// The fragment stage: the vertices' colours, or the equation again per pixel.
uniform bool flat_shading;              // glShadeModel(GL_FLAT)
in vec3 eye_position;
in vec3 eye_normal;
smooth in vec4 front_color;
smooth in vec4 back_color;
flat in vec4 front_color_flat;
flat in vec4 back_color_flat;
out vec4 frag_color;

void main() {
    bool back = two_side && !gl_FrontFacing;
    if (per_pixel) {
        vec3 n = normalize(eye_normal);
        frag_color = back ? lit_color(eye_position, -n, 1) : lit_color(eye_position, n, 0);
    } else if (flat_shading) {
        frag_color = back ? back_color_flat : front_color_flat;
    } else {
        frag_color = back ? back_color : front_color;
    }
}
)";
}

// The world view's overlay: unlit lines and points of one colour per batch.
const char* gl33_overlay_vertex_main() {
    return R"(uniform mat4 view_projection;
uniform float point_size;
layout(location = 0) in vec3 position;
void main() {
    gl_Position = view_projection * vec4(position, 1.0);
    gl_PointSize = point_size;
}
)";
}

const char* gl33_overlay_fragment_main() {
    return R"(uniform vec4 color;
out vec4 frag_color;
void main() { frag_color = color; }
)";
}

std::string gl33_vertex_source(const std::string& version_line) {
    return version_line + "\n" + gl33_lighting_source() + "\n" + gl33_vertex_main();
}

std::string gl33_fragment_source(const std::string& version_line) {
    return version_line + "\n" + gl33_lighting_source() + "\n" + gl33_fragment_main();
}

}  // namespace gt
