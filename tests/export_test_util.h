// export_test_util.h: what the code export tests share: the states they export (presets,
// spotlights, several lights, random states), the mesh file the snippet harness reads,
// compiling C, and comparing pictures.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/code/export.h"
#include "core/image/image.h"
#include "core/models/mesh.h"
#include "core/state/params.h"
#include "core/state/scene.h"
#include "test_helpers.h"

namespace gt::test {

struct NamedScene {
    std::string name;
    Scene scene;
    int width = 256, height = 256;
};

inline float uniform(std::mt19937& rng, float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
}
inline bool coin(std::mt19937& rng, double p = 0.5) { return std::bernoulli_distribution(p)(rng); }
inline Vec4 colour(std::mt19937& rng, float alpha_lo = 1) {
    return {uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, alpha_lo, 1)};
}

// A random but sensible state: every lighting parameter random within its legal range, the
// camera looking roughly at the model (so there is a picture to compare), all features of the
// command list (light spaces, polygon modes, Phong and split shading when `shaders`).
inline Scene random_scene(std::mt19937& rng, bool shaders) {
    Scene s = default_scene(coin(rng) ? Tutor::LightMaterial : Tutor::LightPosition);
    const int lights = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int i = 0; i < kMaxLights; ++i) {
        Light& l = s.lights[static_cast<size_t>(i)];
        l.enabled = i < lights ? (i == 0 || coin(rng, 0.8)) : coin(rng, 0.05);
        l.position = {uniform(rng, -4, 4), uniform(rng, -4, 4), uniform(rng, -4, 4), coin(rng) ? 1.0f : 0.0f};
        l.ambient = colour(rng);
        l.diffuse = colour(rng);
        l.specular = colour(rng);
        l.spot_direction = {uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        l.spot_exponent = uniform(rng, 0, 128);
        l.spot_cutoff = coin(rng, 0.4) ? uniform(rng, 5, 90) : 180.0f;
        l.constant_attenuation = uniform(rng, 0.2f, 2);
        l.linear_attenuation = coin(rng) ? uniform(rng, 0, 0.5f) : 0.0f;
        l.quadratic_attenuation = coin(rng) ? uniform(rng, 0, 0.3f) : 0.0f;
    }
    for (Material* m : {&s.front, &s.back}) {
        m->ambient = colour(rng);
        m->diffuse = colour(rng, 0.5f);
        m->specular = colour(rng);
        m->emission = coin(rng, 0.3) ? colour(rng) : Vec4{0, 0, 0, 1};
        m->shininess = uniform(rng, 0, 128);
    }
    s.light_model.ambient = colour(rng);
    s.light_model.local_viewer = coin(rng);
    s.light_model.two_side = coin(rng);
    s.shade_model = coin(rng, 0.25) ? ShadeModel::Flat : ShadeModel::Smooth;
    s.light_space = static_cast<LightSpace>(std::uniform_int_distribution<int>(0, 2)(rng));
    s.rotation = {uniform(rng, -180, 180), uniform(rng, -180, 180), uniform(rng, -180, 180)};
    const float dist = uniform(rng, 2.2f, 4), th = uniform(rng, -3.1f, 3.1f), ph = uniform(rng, -1.2f, 1.2f);
    s.camera.eye = {dist * std::cos(ph) * std::sin(th), dist * std::sin(ph), dist * std::cos(ph) * std::cos(th)};
    s.camera.center = {uniform(rng, -0.3f, 0.3f), uniform(rng, -0.3f, 0.3f), uniform(rng, -0.3f, 0.3f)};
    s.camera.up = {uniform(rng, -0.3f, 0.3f), 1, uniform(rng, -0.3f, 0.3f)};
    s.camera.fovy = uniform(rng, 30, 90);
    s.camera.znear = uniform(rng, 0.2f, 1);
    s.camera.zfar = uniform(rng, 6, 20);
    s.clear_color = colour(rng);
    const auto& names = builtin_model_names();
    s.model.name = names[std::uniform_int_distribution<size_t>(0, names.size() - 1)(rng)];
    s.model.tessellation = std::uniform_int_distribution<int>(3, 14)(rng);
    s.polygon_mode = coin(rng, 0.8) ? PolygonMode::Fill : (coin(rng) ? PolygonMode::Line : PolygonMode::FillAndLine);
    if (shaders && coin(rng, 0.35)) s.shading = coin(rng) ? Shading::Phong : Shading::Split;
    s.terms = {coin(rng, 0.85), coin(rng, 0.85), coin(rng, 0.85), coin(rng, 0.85)};
    s.normalize = coin(rng);
    if (coin(rng, 0.3)) s.model_scale = {uniform(rng, 0.6f, 1.3f), uniform(rng, 0.6f, 1.3f), uniform(rng, 0.6f, 1.3f)};
    clamp_scene(s);
    return s;
}

// The states every export is tested on: both tutors' defaults, each of the 19 material
// presets, spotlights on and off, several lights, every light space, then random states.
// lightmaterial's default with lights 1 to 3 on too: positional and directional, coloured,
// attenuated.
inline Scene four_lights_scene() {
    Scene s = default_scene(Tutor::LightMaterial);
    for (int i = 1; i < 4; ++i) {
        Light& l = s.lights[static_cast<size_t>(i)];
        l.enabled = true;
        l.position = {i - 2.0f, 1.5f - i, 1.0f + i, i == 2 ? 0.0f : 1.0f};
        l.diffuse = {0.3f * i, 0.2f, 1 - 0.25f * i, 1};
        l.specular = {0.5f, 0.5f * i / 3, 0.25f, 1};
        l.linear_attenuation = 0.1f * i;
    }
    return s;
}

inline std::vector<NamedScene> export_scenes(int random_count, bool shaders) {
    std::vector<NamedScene> out;
    out.push_back({"lightmaterial default", default_scene(Tutor::LightMaterial), 512, 512});
    out.push_back({"lightposition default", default_scene(Tutor::LightPosition), 512, 512});
    for (const auto& p : material_presets()) {
        Scene s = default_scene(Tutor::LightMaterial);
        s.front = p.material;
        out.push_back({std::string("preset ") + p.name, s, 160, 128});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.model = {"plane", 16};
        s.lights[0].position = {0, 0, 1.5f, 1};
        s.lights[0].spot_direction = {0.2f, 0.1f, -1};
        s.lights[0].spot_cutoff = 30;
        s.lights[0].spot_exponent = 10;
        out.push_back({"spotlight on", s, 200, 200});
        s.lights[0].spot_cutoff = 180;
        out.push_back({"spotlight off", s, 200, 200});
    }
    {
        Scene s = default_scene(Tutor::LightPosition);
        s.lights[0].spot_cutoff = 12.5f;
        s.lights[0].position = {0.3f, 1.2f, 1.6f, 1};
        s.lights[0].spot_direction = {-0.2f, -0.6f, -1};
        out.push_back({"lightposition spotlight", s, 240, 180});
    }
    {
        Scene s = four_lights_scene();
        s.light_model.two_side = true;
        s.light_model.local_viewer = true;
        s.back = *find_preset("Ruby");
        s.rotation = {35, -20, 10};
        out.push_back({"four lights, two-sided, local viewer", s, 300, 200});
        s.shade_model = ShadeModel::Flat;
        s.light_space = LightSpace::Eye;
        out.push_back({"four lights, flat, eye space", s, 200, 300});
    }
    {
        Scene s = default_scene(Tutor::LightMaterial);
        s.light_space = LightSpace::Object;
        s.rotation = {0, 60, 0};
        out.push_back({"light with the object", s, 128, 128});
    }
    std::mt19937 rng(20240605);
    static const int sizes[][2] = {{192, 144}, {160, 200}, {256, 256}, {221, 97}};
    for (int i = 0; i < random_count; ++i) {
        const auto& sz = sizes[i % 4];
        out.push_back({"random " + std::to_string(i), random_scene(rng, shaders), sz[0], sz[1]});
    }
    return out;
}

// The mesh as snippet_harness.c reads it.
inline void write_mesh_file(const std::string& path, const Mesh& m, bool with_materials) {
    std::string b = "GTMESH1\n";
    auto u32 = [&](uint32_t v) { b.append(reinterpret_cast<const char*>(&v), 4); };
    auto f32 = [&](float v) { b.append(reinterpret_cast<const char*>(&v), 4); };
    u32(static_cast<uint32_t>(m.vertex_count()));
    u32(static_cast<uint32_t>(m.indices.size()));
    u32(static_cast<uint32_t>(m.groups.size()));
    u32(with_materials ? 1 : 0);
    for (float v : m.positions) f32(v);
    for (float v : m.normals) f32(v);
    for (uint32_t i : m.indices) u32(i);
    for (const MeshGroup& g : m.groups) {
        u32(g.first_index);
        u32(g.index_count);
        u32(g.material ? 1 : 0);
        const Material mt = g.material.value_or(Material{});
        for (const Vec4* v : {&mt.ambient, &mt.diffuse, &mt.specular, &mt.emission})
            for (float x : *v) f32(x);
        f32(mt.shininess);
    }
    write_text(path, b);
}

struct PixelDiff {
    int max = 0;        // largest difference of one channel, in 1/255
    long pixels = 0;    // pixels that differ at all
    bool same_size = true;
};

// Compares two top-row-first images; `channels` 3 ignores alpha (a window has none).
inline PixelDiff compare_images(const Image& a, const Image& b, int channels = 4) {
    PixelDiff d;
    if (a.width != b.width || a.height != b.height) {
        d.same_size = false;
        d.max = 255;
        return d;
    }
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool differs = false;
            for (int c = 0; c < channels; ++c) {
                const int delta = std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
                d.max = std::max(d.max, delta);
                differs |= delta != 0;
            }
            d.pixels += differs;
        }
    return d;
}

// Turns glReadPixels' bottom-row-first RGBA into an Image.
inline Image image_from_gl_rows(const std::string& bytes, int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.rgba.resize(static_cast<size_t>(width) * height * 4);
    if (bytes.size() != img.rgba.size()) return Image{};
    const size_t row = static_cast<size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
        std::memcpy(&img.rgba[static_cast<size_t>(y) * row], bytes.data() + static_cast<size_t>(height - 1 - y) * row, row);
    return img;
}

inline std::string c_compiler() { return GLTUTOR_C_COMPILER; }

// Shell lines (for a script run with DISPLAY set) that start ./PROGRAM, wait for its window
// titled `title`, and grab it into PROGRAM-grab.png once two grabs in a row agree and show more
// than one colour (the first frame has been drawn and swapped). A program that could not
// connect (the server busy under load) is started again, up to three times.
inline std::string run_and_grab_script(const std::string& p, const std::string& title) {
    return "wid=''; attempt=0\n"
           "while [ -z \"$wid\" ] && [ $attempt -lt 3 ]; do\n"
           "  attempt=$((attempt + 1))\n"
           "  ./" + p + " & pid=$!\n"
           "  wid=$(timeout 60 xdotool search --sync --onlyvisible --name '^" + title + "$' | head -1)\n"
           "  if [ -z \"$wid\" ]; then kill $pid 2>/dev/null; wait $pid 2>/dev/null; sleep 1; fi\n"
           "done\n"
           "if [ -n \"$wid\" ]; then\n"
           "  sleep 0.2; tries=0\n"
           "  while [ $tries -lt 150 ]; do\n"
           "    import -window \"$wid\" " + p + "-a.png 2>/dev/null\n"
           "    sleep 0.1\n"
           "    import -window \"$wid\" " + p + "-grab.png 2>/dev/null\n"
           "    if cmp -s " + p + "-a.png " + p + "-grab.png && [ \"$(identify -format %k " + p + "-grab.png)\" -gt 1 ]; then break; fi\n"
           "    tries=$((tries + 1))\n"
           "  done\n"
           "else echo '" + p + ": no window' >&2; fi\n"
           "kill $pid 2>/dev/null; wait $pid 2>/dev/null || true\n";
}

// The compile command the issue promises, for a student's GLUT program.
inline std::string student_compile(const std::string& src, const std::string& exe) {
    return c_compiler() + " -std=c99 -Wall -Wextra -Werror " + src + " -lglut -lGLU -lGL -lm -o " + exe;
}

}  // namespace gt::test
