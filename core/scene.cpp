// scene.cpp: the classic tutors' default states.
#include "scene.h"

#include "params.h"

namespace gt {

const char* tutor_name(Tutor t) {
    return t == Tutor::LightMaterial ? "lightmaterial" : "lightposition";
}

bool parse_tutor(const std::string& s, Tutor& out) {
    if (s == "lightmaterial") {
        out = Tutor::LightMaterial;
        return true;
    }
    if (s == "lightposition") {
        out = Tutor::LightPosition;
        return true;
    }
    return false;
}

Scene default_scene(Tutor t) {
    Scene s;
    s.tutor = t;
    // GL's own defaults for lights 1..7 (disabled, black); light 0 as the tutors set it.
    for (auto& l : s.lights) l = Light{};
    Light& l0 = s.lights[0];
    l0.enabled = true;
    l0.ambient = {0, 0, 0, 1};
    l0.diffuse = {1, 1, 1, 1};
    l0.specular = {1, 1, 1, 1};
    l0.spot_direction = {1, -1, -1};
    l0.spot_exponent = 30;
    l0.spot_cutoff = 180;
    l0.constant_attenuation = 1;
    l0.linear_attenuation = 0;
    l0.quadratic_attenuation = 0;
    s.light_model = LightModel{{0.2f, 0.2f, 0.2f, 1}, false, false};
    s.front = *find_preset("Pewter");
    s.back = s.front;
    s.shade_model = ShadeModel::Smooth;
    s.light_space = LightSpace::World;
    s.clear_color = {0.2f, 0.2f, 0.2f, 1};
    s.rotation = {0, 0, 0};

    if (t == Tutor::LightMaterial) {
        l0.position = {-2, 2, 2, 1};
        s.camera = Camera{{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 60, 0.5f, 8};
        s.model = ModelChoice{"torus", 28};
    } else {
        l0.position = {1.5f, 1, 1, 0};
        s.camera = Camera{{0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 60, 0.5f, 8};
        s.model = ModelChoice{"teapot", 10};
    }
    return s;
}

}  // namespace gt
