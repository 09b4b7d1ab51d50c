// scene.cpp: the classic tutors' default states.
#include "core/state/scene.h"

#include "core/state/params.h"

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

namespace gt {

Material isolate_material(const Material& in, const Terms& t) {
    Material m = in;
    auto zero_rgb = [](Vec4& c) { c[0] = c[1] = c[2] = 0; };
    if (!t.emission) zero_rgb(m.emission);
    if (!t.ambient) zero_rgb(m.ambient);
    if (!t.diffuse) zero_rgb(m.diffuse);  // alpha stays: GL takes alpha from diffuse
    if (!t.specular) zero_rgb(m.specular);
    return m;
}

Scene isolate_terms(const Scene& in) {
    Scene s = in;
    s.front = isolate_material(s.front, s.terms);
    s.back = isolate_material(s.back, s.terms);
    return s;
}

const std::vector<std::string>& scene_preset_names() {
    static const std::vector<std::string> names = {"two-lights-teapot", "light-with-camera",
                                                   "light-with-object", "spotlight-on-plane"};
    return names;
}

bool apply_scene_preset(Scene& s, const std::string& name) {
    if (name == "two-lights-teapot") {
        // The lecture's demo: an orange and a blue highlight, one of them jerky at coarse
        // tessellation even with smooth shading. The positions are the lecture's eye
        // coordinates (given before the viewing transform): lamps just right of and below the
        // eye. Given after gluLookAt they would sit inside the unit-sized teapot.
        for (auto& l : s.lights) l = Light{};
        s.light_space = LightSpace::Eye;
        Light& l0 = s.lights[0];
        l0.enabled = true;
        l0.position = {0.5f, 0, 0, 1};
        l0.specular = {1, 0.5f, 0, 1};
        l0.diffuse = {0.2f, 0.2f, 0.2f, 1};
        Light& l1 = s.lights[1];
        l1.enabled = true;
        l1.position = {0, -0.5f, 0, 1};
        l1.specular = {0, 0.5f, 1, 1};
        l1.diffuse = {0.5f, 0.5f, 0.5f, 1};
        s.front.ambient = {1, 1, 1, 1};
        s.front.specular = {1, 1, 1, 1};
        s.front.diffuse = {0.5f, 0.5f, 0.5f, 1};
        s.front.emission = {0, 0, 0, 1};
        s.front.shininess = 100;
        s.model = ModelChoice{"teapot", 10};
        // Material ambient 1 under the global 0.2 is exactly the default grey clear colour:
        // on black the teapot stands out.
        s.clear_color = {0, 0, 0, 1};
        return true;
    }
    if (name == "light-with-camera") {
        // A miner's lamp: identity modelview, the light at the eye.
        s.light_space = LightSpace::Eye;
        s.lights[0].position = {0, 0, 0, 1};
        return true;
    }
    if (name == "light-with-object") {
        s.light_space = LightSpace::Object;
        return true;
    }
    if (name == "spotlight-on-plane") {
        s.model = ModelChoice{"plane", 16};
        s.lights[0].position = {0, 0, 1.5f, 1};
        s.lights[0].spot_direction = {0, 0, -1};
        s.lights[0].spot_cutoff = 30;
        s.lights[0].spot_exponent = 10;
        return true;
    }
    return false;
}

}  // namespace gt
