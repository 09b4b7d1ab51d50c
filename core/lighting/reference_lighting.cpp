// reference_lighting.cpp: the GL 2.1 fixed-function lighting equation (section 2.14.1) on the
// CPU, term by term, so that the inspector can show each term and the tests can hold Mesa to it.
//
//   c = e_cm + a_cm * a_cs
//     + sum_i att_i * spot_i * (a_cm * a_cli + (n (.) VP_pli) d_cm * d_cli
//                               + f_i (n (.) h_i)^s_rm s_cm * s_cli)
//
// where (.) is the dot product clamped at zero, VP_pli the unit vector from the vertex to the
// light, h_i = normalize(VP_pli + VP_e) (VP_e = (0,0,1) for an infinite viewer) and f_i = 1
// exactly when n (.) VP_pli > 0.
//
// Where Mesa (llvmpipe, 22.x) differs from the specification we follow the specification; the
// known case is documented at the specular term below and measured in tests/test_truth.cpp.
#include "core/lighting/reference_lighting.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include "core/render/execute.h"
#include "core/code/gl_calls.h"

namespace gt {

namespace {

glm::vec3 rgb(const Vec4& c) { return {c[0], c[1], c[2]}; }

// GL's "n (.) v": the dot product, clamped at zero.
float dot_clamped(const glm::vec3& a, const glm::vec3& b) { return std::max(glm::dot(a, b), 0.0f); }

// Normalises v, returning `fallback` for a zero vector (where GL's result is undefined) so that
// a degenerate input gives a finite, explainable number instead of NaN.
glm::vec3 normalize_or(const glm::vec3& v, const glm::vec3& fallback) {
    const float len = glm::length(v);
    return len > 0 ? v / len : fallback;
}

}  // namespace

LightingResult evaluate_lighting(const std::array<EyeLight, kMaxLights>& lights,
                                 const Material& front, const Material& back,
                                 const LightModel& model, const glm::vec3& eye_point,
                                 const glm::vec3& eye_normal, bool front_facing) {
    LightingResult r;
    // Two-sided lighting lights a back face with the back material and the reversed normal,
    // so the inside of an open model is lit as if it were its own surface.
    r.back_face = model.two_side && !front_facing;
    const Material& m = r.back_face ? back : front;
    const glm::vec3 n = r.back_face ? -eye_normal : eye_normal;

    r.emission = rgb(m.emission);
    r.global_ambient = rgb(m.ambient) * rgb(model.ambient);
    glm::vec3 sum = r.emission + r.global_ambient;

    // The viewer direction only matters for the half vector: an infinite viewer (the default)
    // looks along -z everywhere, which is cheaper and makes highlights independent of position.
    const glm::vec3 to_viewer =
        model.local_viewer ? normalize_or(-eye_point, glm::vec3(0, 0, 1)) : glm::vec3(0, 0, 1);

    for (int i = 0; i < kMaxLights; ++i) {
        const EyeLight& light = lights[static_cast<size_t>(i)];
        if (!light.enabled) continue;
        const Light& p = light.params;
        LightTerms& t = r.lights[static_cast<size_t>(i)];

        // VP_pli and attenuation. A w = 0 position is a direction "at infinity": no distance,
        // hence no attenuation. A positional light with w != 1 is divided through by w.
        glm::vec3 to_light;
        if (light.position.w == 0.0f) {
            to_light = normalize_or(glm::vec3(light.position), glm::vec3(0, 0, 1));
            t.attenuation = 1;
        } else {
            const glm::vec3 light_point = glm::vec3(light.position) / light.position.w;
            const glm::vec3 d = light_point - eye_point;
            const float dist = glm::length(d);
            to_light = normalize_or(d, glm::vec3(0, 0, 1));
            t.attenuation = 1.0f / (p.constant_attenuation + p.linear_attenuation * dist +
                                    p.quadratic_attenuation * dist * dist);
        }

        // Spotlight: the spec applies it to any light whose cutoff is not 180, directional ones
        // included (then P_pli V is minus the light's direction). Mesa's fixed-function vertex
        // program does the same. Outside the cone the light contributes nothing at all, not even
        // its ambient term.
        //
        // The cone test uses the unclamped cosine. Read literally, the spec compares the clamped
        // one, so with a cutoff of exactly 90 degrees every point behind the light would pass
        // (0 >= cos 90) and, with exponent 0, be fully lit: a "hemisphere" spot lighting the
        // whole sphere. Mesa tests the unclamped cosine (SLT cos_cutoff, dot), and so do we;
        // below 90 degrees the two readings agree.
        if (p.is_spot()) {
            const glm::vec3 axis = normalize_or(light.spot_direction, glm::vec3(0, 0, -1));
            const float cos_to_point = glm::dot(-to_light, axis);
            const float cos_cutoff = std::cos(glm::radians(p.spot_cutoff));
            t.spot = cos_to_point >= cos_cutoff
                         ? std::pow(std::max(cos_to_point, 0.0f), p.spot_exponent)
                         : 0.0f;
        } else {
            t.spot = 1;
        }

        const float n_dot_l = glm::dot(n, to_light);
        t.ambient = rgb(p.ambient) * rgb(m.ambient);
        t.diffuse = std::max(n_dot_l, 0.0f) * rgb(p.diffuse) * rgb(m.diffuse);

        // Specular, only on the lit side (f_i): without it a surface facing away from the light
        // could still show a highlight. The spec writes (n (.) h)^s with no exception for
        // 0^0; we take it as 1 (C's pow; ARB_vertex_program's LIT says the same), so shininess
        // 0 gives a flat specular over the whole lit side. Mesa 22 departs from this only with
        // shininess exactly 0, in two ways (measured in tests/test_truth.cpp):
        //  - if the shininess in use is 0 on every lit side, its shortcut program evaluates LIT
        //    with exponent n.L for an attenuated or spot light: (n.L)^(n.L) instead of 1;
        //  - otherwise (two-sided, the other side's shininess non-zero) its pow gives 0^0 = 0
        //    where n.h <= 0.
        t.specular = glm::vec3(0);
        if (n_dot_l > 0) {
            const glm::vec3 half = to_light + to_viewer;
            const float half_len = glm::length(half);
            const float n_dot_h = half_len > 0 ? dot_clamped(n, half / half_len) : 0.0f;
            t.specular = std::pow(n_dot_h, m.shininess) * rgb(p.specular) * rgb(m.specular);
        }

        t.sum = t.attenuation * t.spot * (t.ambient + t.diffuse + t.specular);
        sum += t.sum;
    }

    // GL clamps the lit colour to [0, 1] before it is interpolated; alpha is the diffuse alpha.
    r.color = glm::vec4(glm::clamp(sum, glm::vec3(0), glm::vec3(1)),
                        std::clamp(m.diffuse[3], 0.0f, 1.0f));
    return r;
}

std::array<EyeLight, kMaxLights> eye_lights(const Scene& s) {
    // Not recomputed from light_space: the lowered list says where each glLightfv runs (before
    // gluLookAt, after it, or under the model's rotation), and tracing it applies the modelview
    // in effect there, exactly as the executor's GL does.
    return trace_gl_state(lower(s)).lights;
}

}  // namespace gt
