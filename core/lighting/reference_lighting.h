// reference_lighting.h: a CPU implementation of the OpenGL 2.1 fixed-function lighting
// equation (section 2.14.1 of the GL 2.1 specification). It is the oracle Mesa's output is
// tested against, and it explains a pixel to the student in the lighting inspector.
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/state/scene.h"

namespace gt {

// Everything in eye coordinates, as GL evaluates it.
struct EyeLight {
    bool enabled = false;
    glm::vec4 position{0, 0, 1, 0};  // already multiplied by the modelview at glLightfv time
    glm::vec3 spot_direction{0, 0, -1};  // already multiplied by the upper 3x3 of the modelview
    Light params;                    // colours, exponent, cutoff, attenuation
};

struct LightTerms {
    float attenuation = 1;
    float spot = 1;
    glm::vec3 ambient{0}, diffuse{0}, specular{0};
    glm::vec3 sum{0};  // attenuation * spot * (ambient + diffuse + specular)
};

struct LightingResult {
    glm::vec3 emission{0};
    glm::vec3 global_ambient{0};  // light model ambient * material ambient
    std::array<LightTerms, kMaxLights> lights{};
    glm::vec4 color{0};           // the clamped sum, alpha = material diffuse alpha
    bool back_face = false;       // two-sided lighting chose the back material
};

// Evaluates the equation at an eye-space point with an eye-space unit normal.
// `front_facing` matters only with two-sided lighting (then the back material and -n are used).
LightingResult evaluate_lighting(const std::array<EyeLight, kMaxLights>& lights,
                                 const Material& front, const Material& back,
                                 const LightModel& model, const glm::vec3& eye_point,
                                 const glm::vec3& eye_normal, bool front_facing = true);

// The scene's lights in eye space, as GL holds them after the scene's command list ran
// (trace_gl_state of lower(s)): enabled lights carry the values the list gives them, the others
// GL's defaults.
std::array<EyeLight, kMaxLights> eye_lights(const Scene& s);

}  // namespace gt
