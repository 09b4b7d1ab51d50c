// test_truth.cpp: holds Mesa's fixed-function lighting and core/lighting/reference_lighting.cpp to each
// other, pixel by pixel, on hundreds of random scenes; plus hand-computed cases of the reference.
//
// The truth test draws its own minimal GL, independent of the render core: identity modelview,
// direct glLightfv/glMaterialfv, and per pixel one sample at a known eye-space position and
// normal, so that every read-back pixel is exactly one evaluation of the lighting equation.
//   - front-facing samples are GL_POINTS of size 1 (GL always uses the front colour for points);
//   - two-sided samples are one-pixel triangles with flat shading: the pixel shows the colour of
//     the provoking (last) vertex, and the winding picks front or back, as in GL.
// Samples within a hair of a discontinuity (the edge of a spot cone, n.L = 0 where the specular
// term switches on) are not compared: there a rounding difference is a whole step in colour.
// Where Mesa knowingly departs from the spec (shininess 0, see classify()) the pixels are held to
// a model of Mesa's formula instead, so the deviation is explained rather than skipped.
// Each run also scores a few deliberately wrong references ("mutants") against the same pixels,
// which must all fail: proof that the comparison sees the features it claims to test.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/render/offscreen.h"
#include "core/lighting/reference_lighting.h"
#include "core/state/scene.h"

namespace {

using gt::EyeLight;
using gt::kMaxLights;
using gt::Light;
using gt::LightModel;
using gt::Material;
using Lights = std::array<EyeLight, kMaxLights>;

constexpr int kSize = 40;  // the framebuffer is kSize x kSize; one sample per pixel

// The pixel at GL window coordinates (x, y) of an image read back top row first.
const uint8_t* window_pixel(const gt::Image& img, int x, int y) { return img.at(x, kSize - 1 - y); }

// ---- deterministic random numbers ------------------------------------------------------------

// std::uniform_real_distribution is implementation-defined; mt19937's raw output is not, so the
// scenes are the same with every standard library.
class Rng {
public:
    explicit Rng(uint32_t seed) : gen_(seed) {}
    float uniform(float lo, float hi) {
        const float u = static_cast<float>(gen_() >> 8) * (1.0f / 16777216.0f);
        return lo + (hi - lo) * u;
    }
    bool chance(float p) { return uniform(0, 1) < p; }
    int integer(int lo, int hi) {
        return lo + static_cast<int>(gen_() % static_cast<uint32_t>(hi - lo + 1));
    }
    glm::vec3 unit_vector() {
        for (;;) {
            const glm::vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const float len = glm::length(v);
            if (len > 0.05f && len <= 1) return v / len;
        }
    }
    gt::Vec4 color(float lo, float hi, float alpha) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), alpha};
    }

private:
    std::mt19937 gen_;
};

// ---- the scene, as GL state ------------------------------------------------------------------

struct TruthScene {
    Lights lights{};
    Material front, back;
    LightModel model;
};

// The projection: glFrustum(-kHalf, kHalf, -kHalf, kHalf, kNear, kFar), viewport kSize x kSize.
constexpr float kNear = 1, kFar = 20, kHalf = 0.6f;

// The eye-space point at window position (wx, wy) and eye depth z (< 0).
glm::vec3 eye_at_window(float wx, float wy, float z) {
    const float x_ndc = 2 * wx / kSize - 1, y_ndc = 2 * wy / kSize - 1;
    return {x_ndc * kHalf * -z / kNear, y_ndc * kHalf * -z / kNear, z};
}

void load_gl_state(const TruthScene& s) {
    glViewport(0, 0, kSize, kSize);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-kHalf, kHalf, -kHalf, kHalf, kNear, kFar);
    // Identity modelview while lights are specified: the given positions are eye coordinates.
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glDisable(GL_NORMALIZE);  // the normals we send are unit length already

    for (int i = 0; i < kMaxLights; ++i) {
        const EyeLight& el = s.lights[static_cast<size_t>(i)];
        const GLenum id = static_cast<GLenum>(GL_LIGHT0 + i);
        if (!el.enabled) {
            glDisable(id);
            continue;
        }
        glEnable(id);
        const Light& l = el.params;
        glLightfv(id, GL_AMBIENT, l.ambient.data());
        glLightfv(id, GL_DIFFUSE, l.diffuse.data());
        glLightfv(id, GL_SPECULAR, l.specular.data());
        const float pos[4] = {el.position.x, el.position.y, el.position.z, el.position.w};
        glLightfv(id, GL_POSITION, pos);
        const float dir[3] = {el.spot_direction.x, el.spot_direction.y, el.spot_direction.z};
        glLightfv(id, GL_SPOT_DIRECTION, dir);
        glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
        glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
    }
    const std::pair<GLenum, const Material*> sides[] = {{GL_FRONT, &s.front}, {GL_BACK, &s.back}};
    for (const auto& [face, m] : sides) {
        glMaterialfv(face, GL_AMBIENT, m->ambient.data());
        glMaterialfv(face, GL_DIFFUSE, m->diffuse.data());
        glMaterialfv(face, GL_SPECULAR, m->specular.data());
        glMaterialfv(face, GL_EMISSION, m->emission.data());
        glMaterialf(face, GL_SHININESS, m->shininess);
    }
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s.model.ambient.data());
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s.model.local_viewer ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s.model.two_side ? 1 : 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

// ---- samples: one per pixel ------------------------------------------------------------------

struct Sample {
    int px = 0, py = 0;
    bool triangle = false;      // false: a point at the pixel centre
    bool front_facing = true;   // the triangle's winding (points are always front-facing)
    float depth = -2;           // eye z of all vertices
    glm::vec3 normal{0, 0, 1};

    // A triangle inside the pixel, covering its centre and no other pixel centre; listed so
    // that the winding in window space is counter-clockwise (front) or clockwise (back).
    std::array<glm::vec3, 3> triangle_vertices() const {
        const float x = static_cast<float>(px), y = static_cast<float>(py);
        const glm::vec3 a = eye_at_window(x + 0.1f, y + 0.1f, depth);
        const glm::vec3 b = eye_at_window(x + 0.95f, y + 0.1f, depth);
        const glm::vec3 c = eye_at_window(x + 0.1f, y + 0.95f, depth);
        if (front_facing) return {a, b, c};
        return {a, c, b};
    }
    // Where the lighting that colours the pixel is evaluated: the point itself, or the
    // triangle's provoking vertex (the last one, GL_FLAT with GL_TRIANGLES).
    glm::vec3 lit_point() const {
        if (triangle) return triangle_vertices()[2];
        return eye_at_window(static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f, depth);
    }
};

void draw_samples(const std::vector<Sample>& samples) {
    glBegin(GL_POINTS);
    for (const Sample& s : samples) {
        if (s.triangle) continue;
        const glm::vec3 p = s.lit_point();
        glNormal3f(s.normal.x, s.normal.y, s.normal.z);
        glVertex3f(p.x, p.y, p.z);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (const Sample& s : samples) {
        if (!s.triangle) continue;
        glNormal3f(s.normal.x, s.normal.y, s.normal.z);
        for (const glm::vec3& v : s.triangle_vertices()) glVertex3f(v.x, v.y, v.z);
    }
    glEnd();
}

std::vector<Sample> make_samples(Rng& rng, bool two_sided) {
    std::vector<Sample> out;
    out.reserve(static_cast<size_t>(kSize) * kSize);
    for (int py = 0; py < kSize; ++py) {
        for (int px = 0; px < kSize; ++px) {
            Sample s;
            s.px = px;
            s.py = py;
            s.depth = -rng.uniform(1.5f, 12.0f);
            s.triangle = two_sided && rng.chance(0.75f);
            s.front_facing = !s.triangle || rng.chance(0.5f);
            s.normal = rng.unit_vector();
            // Mostly towards the viewer, where surfaces are usually seen; the rest face away.
            if (!s.triangle && rng.chance(0.7f) && glm::dot(s.normal, -s.lit_point()) < 0)
                s.normal = -s.normal;
            out.push_back(s);
        }
    }
    return out;
}

// ---- random scenes ---------------------------------------------------------------------------

Light random_light(Rng& rng) {
    Light l;
    l.enabled = true;
    l.ambient = rng.color(0, 0.25f, 1);
    l.diffuse = rng.color(0, 0.7f, 1);
    l.specular = rng.color(0, 0.7f, 1);
    // Negative colours are legal GL and exercise the clamp at 0.
    if (rng.chance(0.1f)) l.ambient[static_cast<size_t>(rng.integer(0, 2))] = -0.2f;
    if (rng.chance(0.1f)) l.diffuse[static_cast<size_t>(rng.integer(0, 2))] = -0.3f;
    return l;
}

TruthScene random_scene(Rng& rng) {
    TruthScene s;
    const int n_lights = rng.chance(0.15f) ? kMaxLights : rng.integer(1, 3);
    for (int i = 0; i < n_lights; ++i) {
        // Not always the first lights: each of GL_LIGHT0..7 gets used.
        const int index = n_lights == kMaxLights ? i : rng.integer(0, kMaxLights - 1);
        EyeLight& el = s.lights[static_cast<size_t>(index)];
        el.enabled = true;
        el.params = random_light(rng);
        Light& l = el.params;
        // A point somewhere in the view volume, for spot lights to aim at.
        const glm::vec3 target(rng.uniform(-3, 3), rng.uniform(-3, 3), -rng.uniform(2, 10));
        const int kind = rng.integer(0, 3);  // directional, point, spot, directional spot
        if (kind == 0 || kind == 3) {
            el.position = glm::vec4(rng.unit_vector(), 0);
        } else {
            const glm::vec3 p(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-8, 6));
            // w != 1 now and then: GL divides the position through by w.
            const float w = rng.chance(0.2f) ? rng.uniform(0.5f, 2) : 1.0f;
            el.position = glm::vec4(p * w, w);
            if (rng.chance(0.6f)) {
                l.constant_attenuation = rng.uniform(0.3f, 1.5f);
                l.linear_attenuation = rng.uniform(0, 0.5f);
                l.quadratic_attenuation = rng.chance(0.5f) ? rng.uniform(0, 0.1f) : 0.0f;
            }
        }
        if (kind >= 2) {
            l.spot_cutoff = rng.chance(0.1f) ? 90.0f : rng.uniform(5, 89);
            l.spot_exponent = rng.chance(0.3f) ? 0.0f : rng.uniform(0, 128);
            glm::vec3 axis = kind == 2 ? target - glm::vec3(el.position) / el.position.w
                                       : -glm::vec3(el.position);
            axis = glm::normalize(axis) + 0.3f * rng.unit_vector();
            el.spot_direction = axis * rng.uniform(0.5f, 3);  // GL normalises it; we check that
        }
    }
    auto material = [&rng] {
        Material m;
        m.ambient = rng.color(0, 1, rng.uniform(0, 1));
        m.diffuse = rng.color(0, 1, rng.uniform(0, 1));
        m.specular = rng.color(0, 1, rng.uniform(0, 1));
        m.emission = rng.chance(0.3f) ? rng.color(0, 0.4f, 1) : gt::Vec4{0, 0, 0, 1};
        m.shininess = rng.chance(0.15f) ? 0.0f : rng.uniform(0, 128);
        return m;
    };
    s.front = material();
    s.back = material();
    s.model.ambient = rng.color(0, 0.4f, 1);
    s.model.local_viewer = rng.chance(0.5f);
    s.model.two_side = rng.chance(0.4f);
    return s;
}

// ---- comparison ------------------------------------------------------------------------------

uint8_t quantize(float c) {
    return static_cast<uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

bool any_rgb(const gt::Vec4& a, const gt::Vec4& b) {
    for (size_t k = 0; k < 3; ++k)
        if (a[k] * b[k] != 0) return true;
    return false;
}

enum class Verdict { Compare, NearDiscontinuity, KnownMesaDeviation };

struct Classification {
    Verdict verdict = Verdict::Compare;
    // For a known Mesa deviation: what Mesa multiplies each light's specular term by, where the
    // spec (and the reference) multiply by 1. Lets the test check Mesa's pixels there too.
    std::array<float, kMaxLights> mesa_specular_factor{1, 1, 1, 1, 1, 1, 1, 1};
};

// Decides whether a sample can be compared exactly. Both exclusions are narrow and counted.
Classification classify(const TruthScene& s, const Sample& smp) {
    const bool back = s.model.two_side && !smp.front_facing;
    const Material& m = back ? s.back : s.front;
    const glm::vec3 n = back ? -smp.normal : smp.normal;
    const glm::vec3 p = smp.lit_point();
    const glm::vec3 v = s.model.local_viewer ? glm::normalize(-p) : glm::vec3(0, 0, 1);
    // Mesa's fixed-function program takes a shortcut when the shininess is 0 on every side it
    // lights (front, and back too with two-sided lighting) ...
    const bool mesa_shortcut =
        s.front.shininess == 0 && (!s.model.two_side || s.back.shininess == 0);
    Classification c;
    for (size_t i = 0; i < s.lights.size(); ++i) {
        const EyeLight& el = s.lights[i];
        if (!el.enabled) continue;
        const Light& l = el.params;
        glm::vec3 to_light = glm::vec3(el.position);
        if (el.position.w != 0) to_light = to_light / el.position.w - p;
        if (glm::length(to_light) < 0.05f) return {Verdict::NearDiscontinuity, {}};
        to_light = glm::normalize(to_light);
        const float n_dot_l = glm::dot(n, to_light);
        if (std::abs(n_dot_l) < 2e-3f) return {Verdict::NearDiscontinuity, {}};  // f_i switches
        if (l.is_spot()) {
            const float sp = glm::dot(-to_light, glm::normalize(el.spot_direction));
            if (std::abs(sp - std::cos(glm::radians(l.spot_cutoff))) < 2e-3f)
                return {Verdict::NearDiscontinuity, {}};  // the cone's edge
        }
        if (n_dot_l <= 0 || !any_rgb(l.specular, m.specular)) continue;
        const bool attenuated = el.position.w != 0 &&
                                (l.constant_attenuation != 1 || l.linear_attenuation != 0 ||
                                 l.quadratic_attenuation != 0);
        // ... (1) which, for an attenuated or spot light, evaluates LIT with the exponent n.L:
        // (n.L)^(n.L) instead of the spec's (n.h)^0 = 1;
        if (mesa_shortcut && (attenuated || l.is_spot())) {
            c.verdict = Verdict::KnownMesaDeviation;
            c.mesa_specular_factor[i] = std::pow(n_dot_l, n_dot_l);
        }
        // (2) without the shortcut, an exponent of 0 on the side in use gives 0^0 = 0 where
        // n.h <= 0 (the spec's 0^0, like C's pow and ARB_vertex_program's LIT, is 1).
        const float n_dot_h = glm::dot(n, glm::normalize(to_light + v));
        if (!mesa_shortcut && m.shininess == 0) {
            if (std::abs(n_dot_h) < 2e-3f) return {Verdict::NearDiscontinuity, {}};
            if (n_dot_h < 0) {
                c.verdict = Verdict::KnownMesaDeviation;
                c.mesa_specular_factor[i] = 0;
            }
        }
    }
    return c;
}

// The colour Mesa computes at a known deviation: the reference's terms, with each specular
// term scaled as Mesa scales it.
glm::vec4 mesa_model_color(const gt::LightingResult& r, const Classification& c) {
    glm::vec3 sum = r.emission + r.global_ambient;
    for (size_t i = 0; i < r.lights.size(); ++i) {
        const gt::LightTerms& t = r.lights[i];
        sum += t.attenuation * t.spot *
               (t.ambient + t.diffuse + t.specular * c.mesa_specular_factor[i]);
    }
    return glm::vec4(glm::clamp(sum, glm::vec3(0), glm::vec3(1)), r.color.a);
}

struct Stats {
    long compared = 0, near_discontinuity = 0, known_deviation = 0;
    int worst_deviation_steps = 0;  // Mesa vs mesa_model_color() at the known deviations
    int worst_steps = 0;        // in 1/255 units, after quantising the reference
    float worst_raw = 0;        // |mesa/255 - reference| before quantising
    int worst_scene = -1;
};

// One mutant of the reference, to show that the comparison notices what it claims to test.
struct Mutant {
    const char* name;
    TruthScene (*mutate)(TruthScene);
    int worst_steps = 0;
};

TruthScene no_local_viewer(TruthScene s) {
    s.model.local_viewer = !s.model.local_viewer;
    return s;
}
TruthScene no_attenuation(TruthScene s) {
    for (auto& l : s.lights) l.params.constant_attenuation = 1, l.params.linear_attenuation = 0,
                             l.params.quadratic_attenuation = 0;
    return s;
}
TruthScene no_spot(TruthScene s) {
    for (auto& l : s.lights) l.params.spot_cutoff = 180;
    return s;
}
TruthScene no_two_side(TruthScene s) {
    s.model.two_side = false;
    return s;
}
TruthScene no_specular(TruthScene s) {
    s.front.specular = s.back.specular = {0, 0, 0, 1};
    return s;
}

int worst_channel_steps(const uint8_t* got, const glm::vec4& want) {
    int worst = 0;
    for (int k = 0; k < 4; ++k)
        worst = std::max(worst, std::abs(int(got[k]) - int(quantize(want[k]))));
    return worst;
}

TEST(MesaVsReference, SamplesCoverExactlyTheirPixel) {
    // The layout the truth test relies on: each point or triangle lands on its own pixel only.
    gt::OffscreenContext gl(kSize, kSize);
    Rng rng(7);
    const std::vector<Sample> samples = make_samples(rng, true);
    load_gl_state(TruthScene{});
    glDisable(GL_LIGHTING);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (const Sample& s : samples) {
        if (s.triangle) continue;
        const glm::vec3 p = s.lit_point();
        glColor4ub(static_cast<GLubyte>(s.px), static_cast<GLubyte>(s.py), 1, 255);
        glVertex3f(p.x, p.y, p.z);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (const Sample& s : samples) {
        if (!s.triangle) continue;
        glColor4ub(static_cast<GLubyte>(s.px), static_cast<GLubyte>(s.py), 2, 255);
        for (const glm::vec3& v : s.triangle_vertices()) glVertex3f(v.x, v.y, v.z);
    }
    glEnd();
    const gt::Image img = gl.read_pixels();
    for (const Sample& s : samples) {
        const uint8_t* px = window_pixel(img, s.px, s.py);
        ASSERT_EQ(px[0], s.px);
        ASSERT_EQ(px[1], s.py);
        ASSERT_EQ(px[2], s.triangle ? 2 : 1);
        ASSERT_EQ(px[3], 255);
    }
}

TEST(MesaVsReference, RandomScenesAgreeWithinOneStep) {
    gt::OffscreenContext gl(kSize, kSize);
    Rng rng(20240611);
    constexpr int kScenes = 256;
    Stats st;
    std::vector<Mutant> mutants = {{"local viewer flipped", no_local_viewer},
                                   {"attenuation ignored", no_attenuation},
                                   {"spotlights ignored", no_spot},
                                   {"two-sided ignored", no_two_side},
                                   {"specular ignored", no_specular}};
    int two_sided_scenes = 0, scenes_with_8_lights = 0, failures_shown = 0;

    for (int scene_index = 0; scene_index < kScenes; ++scene_index) {
        const TruthScene scene = random_scene(rng);
        const std::vector<Sample> samples = make_samples(rng, scene.model.two_side);
        two_sided_scenes += scene.model.two_side;
        scenes_with_8_lights += std::all_of(scene.lights.begin(), scene.lights.end(),
                                            [](const EyeLight& l) { return l.enabled; });

        load_gl_state(scene);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        draw_samples(samples);
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "scene " << scene_index;
        const gt::Image img = gl.read_pixels();

        std::vector<TruthScene> mutated;
        for (const Mutant& m : mutants) mutated.push_back(m.mutate(scene));

        for (const Sample& smp : samples) {
            const Classification c = classify(scene, smp);
            if (c.verdict == Verdict::NearDiscontinuity) {
                ++st.near_discontinuity;
                continue;
            }
            const uint8_t* got = window_pixel(img, smp.px, smp.py);
            const glm::vec3 p = smp.lit_point();
            const gt::LightingResult want =
                gt::evaluate_lighting(scene.lights, scene.front, scene.back, scene.model, p,
                                      smp.normal, smp.front_facing);
            if (c.verdict == Verdict::KnownMesaDeviation) {
                // Not held to the spec, but to our model of what Mesa does instead.
                ++st.known_deviation;
                st.worst_deviation_steps = std::max(
                    st.worst_deviation_steps, worst_channel_steps(got, mesa_model_color(want, c)));
                continue;
            }
            const int steps = worst_channel_steps(got, want.color);
            if (steps > st.worst_steps) {
                st.worst_steps = steps;
                st.worst_scene = scene_index;
            }
            for (int k = 0; k < 4; ++k)
                st.worst_raw = std::max(st.worst_raw, std::abs(got[k] / 255.0f - want.color[k]));
            if (steps > 1 && ++failures_shown <= 10)  // the first few are enough to go on
                ADD_FAILURE() << "scene " << scene_index << " pixel (" << smp.px << ", "
                              << smp.py << ") mesa " << int(got[0]) << ' ' << int(got[1]) << ' '
                              << int(got[2]) << ' ' << int(got[3]) << " reference "
                              << want.color.r * 255 << ' ' << want.color.g * 255 << ' '
                              << want.color.b * 255 << ' ' << want.color.a * 255;
            ++st.compared;
            for (size_t k = 0; k < mutants.size(); ++k) {
                const TruthScene& ms = mutated[k];
                const gt::LightingResult wrong = gt::evaluate_lighting(
                    ms.lights, ms.front, ms.back, ms.model, p, smp.normal, smp.front_facing);
                mutants[k].worst_steps =
                    std::max(mutants[k].worst_steps, worst_channel_steps(got, wrong.color));
            }
        }
    }

    std::cout << "[truth] " << kScenes << " scenes (" << two_sided_scenes << " two-sided, "
              << scenes_with_8_lights << " with all 8 lights), " << st.compared
              << " pixels compared, " << st.near_discontinuity
              << " skipped within 2e-3 of a discontinuity, " << st.known_deviation
              << " at Mesa's known shininess-0 deviations (which match Mesa's formula within "
              << st.worst_deviation_steps << "/255)\n"
              << "[truth] worst error " << st.worst_steps << "/255 per channel after quantising"
              << " (scene " << st.worst_scene << "); worst |mesa - reference| "
              << st.worst_raw * 255.0f << "/255 = " << st.worst_raw << '\n';
    for (const Mutant& m : mutants)
        std::cout << "[truth] a reference with " << m.name << " would be off by up to "
                  << m.worst_steps << "/255\n";

    EXPECT_LE(st.worst_steps, 1);
    EXPECT_LE(st.worst_deviation_steps, 1);  // the deviations are understood, not just skipped
    EXPECT_GT(st.compared, 200L * kSize * kSize * 9 / 10);
    // Each feature the scenes exercise must be visible in the comparison.
    for (const Mutant& m : mutants) EXPECT_GT(m.worst_steps, 8) << m.name;
}

// ---- Mesa's shininess-0 deviations, measured -------------------------------------------------

// Renders one point and returns its colour.
glm::vec4 mesa_point(const TruthScene& s, const glm::vec3& normal) {
    gt::OffscreenContext gl(kSize, kSize);
    load_gl_state(s);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    Sample smp;
    smp.px = kSize / 2;
    smp.py = kSize / 2;
    smp.depth = -4;
    smp.normal = normal;
    draw_samples({smp});
    const gt::Image img = gl.read_pixels();
    const uint8_t* px = window_pixel(img, smp.px, smp.py);
    return glm::vec4(px[0], px[1], px[2], px[3]) / 255.0f;
}

TEST(MesaVsReference, ShininessZeroDeviationsAreDocumented) {
    // A white specular light and material, nothing else, n.L = 0.5.
    TruthScene s;
    s.model.ambient = {0, 0, 0, 1};
    for (Material* m : {&s.front, &s.back}) {
        m->ambient = m->diffuse = m->emission = {0, 0, 0, 1};
        m->specular = {1, 1, 1, 1};
        m->shininess = 0;
    }
    EyeLight& el = s.lights[0];
    el.enabled = true;
    el.params.specular = {1, 1, 1, 1};
    el.params.ambient = el.params.diffuse = {0, 0, 0, 1};
    el.position = {0, 0, 0, 1};  // at the eye; the sample sits straight ahead, L ~ (0, 0, 1)
    const glm::vec3 n(std::sqrt(0.75f), 0, 0.5f);
    const glm::vec3 p = eye_at_window(kSize / 2 + 0.5f, kSize / 2 + 0.5f, -4);
    auto reference = [&] {
        return gt::evaluate_lighting(s.lights, s.front, s.back, s.model, p, n).color;
    };

    // The spec: (n.h)^0 = 1, so full specular. Mesa agrees without attenuation ...
    EXPECT_NEAR(reference().r, 1.0f, 1e-6f);
    EXPECT_NEAR(mesa_point(s, n).r, 1.0f, 1.5f / 255);
    // ... but with attenuation (here kc = 0.999, nearly none) it computes (n.L)^(n.L).
    el.params.constant_attenuation = 0.999f;
    EXPECT_NEAR(reference().r, 1.0f, 1e-6f);  // 1/0.999, clamped
    const float mesa_attenuated = mesa_point(s, n).r;
    std::cout << "[truth] shininess 0, attenuated light: reference " << reference().r
              << ", Mesa " << mesa_attenuated << " (Mesa's (n.L)^(n.L) = "
              << std::pow(glm::dot(n, glm::normalize(-p)), glm::dot(n, glm::normalize(-p)))
              << ")\n";

    // Two-sided lighting with a non-zero back shininess: Mesa's general path evaluates
    // 0^0 as 0 where n.h <= 0 (here n.L > 0 but the viewer is behind the surface).
    el.params.constant_attenuation = 1;
    el.position = {0, 1, 0.5f, 0};
    s.model.two_side = true;
    s.back.shininess = 10;
    const glm::vec3 n_away = glm::normalize(glm::vec3(0, 1, -1));
    const gt::LightingResult r =
        gt::evaluate_lighting(s.lights, s.front, s.back, s.model, p, n_away);
    EXPECT_NEAR(r.color.r, 1.0f, 1e-6f);  // 0^0 = 1
    const float mesa_zero_pow = mesa_point(s, n_away).r;
    std::cout << "[truth] shininess 0 with n.h <= 0 (two-sided, back shininess 10): reference "
              << r.color.r << ", Mesa " << mesa_zero_pow << '\n';
}

// ---- the reference alone, on cases computed by hand ------------------------------------------

struct HandCase {
    Lights lights{};
    Material front, back;
    LightModel model;
    HandCase() {
        model.ambient = {0, 0, 0, 1};
        for (Material* m : {&front, &back})
            m->ambient = m->diffuse = m->specular = m->emission = {0, 0, 0, 1};
    }
    EyeLight& light(int i, glm::vec4 position) {
        EyeLight& el = lights[static_cast<size_t>(i)];
        el.enabled = true;
        el.position = position;
        el.params.enabled = true;
        return el;
    }
    gt::LightingResult eval(glm::vec3 point, glm::vec3 normal, bool front_facing = true) const {
        return gt::evaluate_lighting(lights, front, back, model, point, normal, front_facing);
    }
};

void expect_color(const glm::vec4& got, const glm::vec4& want, float tol = 1e-6f) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], tol) << "channel " << k;
}

TEST(ReferenceLighting, DirectionalLightHeadOnGivesExactlyTheDiffuseColour) {
    HandCase c;
    c.light(0, {0, 0, 1, 0}).params.diffuse = {1, 1, 1, 1};
    c.front.diffuse = {0.3f, 0.5f, 0.7f, 0.9f};
    const gt::LightingResult r = c.eval({0.4f, -0.2f, -3}, {0, 0, 1});
    EXPECT_EQ(r.color, glm::vec4(0.3f, 0.5f, 0.7f, 0.9f));
    EXPECT_EQ(r.lights[0].attenuation, 1.0f);
    EXPECT_EQ(r.lights[0].spot, 1.0f);
    EXPECT_FALSE(r.back_face);
}

TEST(ReferenceLighting, DiffuseFollowsTheCosineOfTheAngle) {
    HandCase c;
    c.light(0, {0, 1, 1, 0}).params.diffuse = {1, 1, 1, 1};  // 45 degrees from the normal
    c.front.diffuse = {1, 1, 1, 1};
    expect_color(c.eval({0, 0, -3}, {0, 0, 1}).color, glm::vec4(glm::vec3(std::sqrt(0.5f)), 1));
    // From behind the surface: no diffuse at all.
    expect_color(c.eval({0, 0, -3}, {0, 0, -1}).color, {0, 0, 0, 1});
}

TEST(ReferenceLighting, LinearAttenuationIsOneOverOnePlusDistance) {
    HandCase c;
    EyeLight& l = c.light(0, {0, 0, 0, 1});  // at the eye
    l.params.diffuse = {1, 1, 1, 1};
    l.params.ambient = {0.5f, 0.5f, 0.5f, 1};
    l.params.linear_attenuation = 1;
    c.front.diffuse = {0.8f, 0.4f, 0.2f, 1};
    c.front.ambient = {0.2f, 0.2f, 0.2f, 1};
    const gt::LightingResult r = c.eval({0, 0, -3}, {0, 0, 1});  // distance 3
    EXPECT_NEAR(r.lights[0].attenuation, 0.25f, 1e-7f);
    // Attenuation scales the light's ambient term too.
    expect_color(r.color, {(0.8f + 0.1f) / 4, (0.4f + 0.1f) / 4, (0.2f + 0.1f) / 4, 1});
    // w = 2 names the same place as w = 1 with half the coordinates.
    c.lights[0].position = {0, 0, 2, 2};  // (0, 0, 1): distance 4
    EXPECT_NEAR(c.eval({0, 0, -3}, {0, 0, 1}).lights[0].attenuation, 0.2f, 1e-7f);
}

TEST(ReferenceLighting, QuadraticAttenuation) {
    HandCase c;
    EyeLight& l = c.light(0, {0, 0, 0, 1});
    l.params.constant_attenuation = 0.5f;
    l.params.linear_attenuation = 0.25f;
    l.params.quadratic_attenuation = 0.125f;
    EXPECT_NEAR(c.eval({0, 2, 0}, {0, 1, 0}).lights[0].attenuation, 1 / (0.5f + 0.5f + 0.5f),
                1e-7f);
}

TEST(ReferenceLighting, DirectionalLightsAreNeverAttenuated) {
    HandCase c;
    EyeLight& l = c.light(0, {0, 0, 5, 0});
    l.params.linear_attenuation = 3;
    EXPECT_EQ(c.eval({0, 0, -100}, {0, 0, 1}).lights[0].attenuation, 1.0f);
}

TEST(ReferenceLighting, OutsideTheSpotConeTheLightContributesNothing) {
    HandCase c;
    EyeLight& l = c.light(0, {0, 0, 0, 1});
    l.params.ambient = l.params.diffuse = l.params.specular = {1, 1, 1, 1};
    l.params.spot_cutoff = 10;
    l.params.spot_exponent = 2;
    l.spot_direction = {0, 0, -5};  // not unit length: GL normalises it
    c.front.ambient = c.front.diffuse = {1, 1, 1, 1};
    // 45 degrees off the axis: outside a 10 degree cone, so not even the ambient term remains.
    const gt::LightingResult outside = c.eval({3, 0, -3}, {0, 0, 1});
    EXPECT_EQ(outside.lights[0].spot, 0.0f);
    expect_color(outside.color, {0, 0, 0, 1});
    // On the axis: spot = 1^2.
    EXPECT_NEAR(c.eval({0, 0, -3}, {0, 0, 1}).lights[0].spot, 1.0f, 1e-6f);
    // 5 degrees off the axis: cos(5)^2.
    const float t = std::tan(glm::radians(5.0f)) * 3;
    EXPECT_NEAR(c.eval({t, 0, -3}, {0, 0, 1}).lights[0].spot,
                std::pow(std::cos(glm::radians(5.0f)), 2.0f), 1e-5f);
}

TEST(ReferenceLighting, DirectionalSpotUsesTheLightsDirection) {
    // The spec (and Mesa) apply the cone to w = 0 lights as well.
    HandCase c;
    EyeLight& l = c.light(0, {0, 0, 1, 0});
    l.params.spot_cutoff = 30;
    l.spot_direction = {0, 0, 1};  // pointing away from the scene
    EXPECT_EQ(c.eval({0, 0, -3}, {0, 0, 1}).lights[0].spot, 0.0f);
    l.spot_direction = {0, 0, -1};
    EXPECT_EQ(c.eval({0, 0, -3}, {0, 0, 1}).lights[0].spot, 1.0f);
}

TEST(ReferenceLighting, EmissionOnly) {
    HandCase c;
    c.front.emission = {0.1f, 0.6f, 0.3f, 1};
    c.front.diffuse = {0, 0, 0, 0.5f};
    const gt::LightingResult r = c.eval({0, 0, -3}, {0, 0, 1});
    EXPECT_EQ(r.color, glm::vec4(0.1f, 0.6f, 0.3f, 0.5f));
    EXPECT_EQ(r.emission, glm::vec3(0.1f, 0.6f, 0.3f));
}

TEST(ReferenceLighting, GlobalAmbientTimesMaterialAmbient) {
    HandCase c;
    c.model.ambient = {0.5f, 0.25f, 1, 1};
    c.front.ambient = {0.5f, 0.5f, 0.5f, 1};
    expect_color(c.eval({0, 0, -3}, {0, 0, 1}).color, {0.25f, 0.125f, 0.5f, 1});
}

TEST(ReferenceLighting, SpecularUsesTheHalfVector) {
    HandCase c;
    EyeLight& l = c.light(0, {0, 0, 1, 0});
    l.params.specular = {1, 1, 1, 1};
    c.front.specular = {0.5f, 0.5f, 0.5f, 1};
    c.front.shininess = 20;
    // Light and infinite viewer both along +z: h = n, full highlight.
    expect_color(c.eval({2, 1, -3}, {0, 0, 1}).color, {0.5f, 0.5f, 0.5f, 1});
    // Normal tilted 30 degrees: n.h = cos 30.
    const glm::vec3 tilted(std::sin(glm::radians(30.0f)), 0, std::cos(glm::radians(30.0f)));
    const float want = 0.5f * std::pow(std::cos(glm::radians(30.0f)), 20.0f);
    expect_color(c.eval({2, 1, -3}, tilted).color, {want, want, want, 1}, 1e-5f);
}

TEST(ReferenceLighting, NoHighlightOnTheUnlitSide) {
    HandCase c;
    EyeLight& l = c.light(0, glm::vec4(glm::normalize(glm::vec3(0, 1, -0.1f)), 0));
    l.params.specular = {1, 1, 1, 1};
    c.front.specular = {1, 1, 1, 1};
    c.front.shininess = 1;
    // n.L < 0 but n.h > 0: f_i = 0 keeps the surface dark.
    const gt::LightingResult r = c.eval({0, 0, -3}, {0, 0, 1});
    expect_color(r.color, {0, 0, 0, 1});
}

TEST(ReferenceLighting, LocalViewerMovesTheHighlight) {
    HandCase c;
    EyeLight& l = c.light(0, {0, 0, 1, 0});
    l.params.specular = {1, 1, 1, 1};
    c.front.specular = {1, 1, 1, 1};
    c.front.shininess = 1;
    const glm::vec3 p(3, 0, -3);  // 45 degrees to the side of the eye
    expect_color(c.eval(p, {0, 0, 1}).color, {1, 1, 1, 1});  // infinite viewer: h = (0,0,1)
    c.model.local_viewer = true;
    // V = normalize(-p) = (-1, 0, 1)/sqrt2, h = normalize(L + V): n.h = cos 22.5 degrees.
    const float want = std::cos(glm::radians(22.5f));
    expect_color(c.eval(p, {0, 0, 1}).color, {want, want, want, 1}, 1e-6f);
}

TEST(ReferenceLighting, ShininessZeroGivesAFlatSpecularOnTheLitSide) {
    HandCase c;
    EyeLight& l = c.light(0, {0, 1, 0.5f, 0});
    l.params.specular = {1, 1, 1, 1};
    c.front.specular = {0.4f, 0.4f, 0.4f, 1};
    c.front.shininess = 0;
    // n.L > 0 and n.h < 0: (n (.) h)^0 = 0^0 = 1.
    expect_color(c.eval({0, 0, -3}, glm::normalize(glm::vec3(0, 1, -1))).color,
                 {0.4f, 0.4f, 0.4f, 1});
}

TEST(ReferenceLighting, TwoSidedBackFaceUsesBackMaterialAndReversedNormal) {
    HandCase c;
    c.light(0, {0, 0, 1, 0}).params.diffuse = {1, 1, 1, 1};
    c.front.diffuse = {1, 0, 0, 1};
    c.back.diffuse = {0, 0, 1, 0.25f};
    const glm::vec3 away(0, 0, -1);  // the back of a surface seen from the eye
    // One-sided: the back face is lit with the front material and the given normal: dark.
    expect_color(c.eval({0, 0, -3}, away, false).color, {0, 0, 0, 1});
    c.model.two_side = true;
    const gt::LightingResult r = c.eval({0, 0, -3}, away, false);
    EXPECT_TRUE(r.back_face);
    expect_color(r.color, {0, 0, 1, 0.25f});
    // A front face under two-sided lighting still uses the front material.
    expect_color(c.eval({0, 0, -3}, {0, 0, 1}, true).color, {1, 0, 0, 1});
}

TEST(ReferenceLighting, SumIsClampedPerComponent) {
    HandCase c;
    for (int i = 0; i < 3; ++i) c.light(i, {0, 0, 1, 0}).params.diffuse = {0.6f, 0.2f, -2, 1};
    c.front.diffuse = {1, 1, 1, 1.5f};
    const gt::LightingResult r = c.eval({0, 0, -3}, {0, 0, 1});
    expect_color(r.color, {1, 0.6f, 0, 1});
    EXPECT_NEAR(r.lights[1].sum.r, 0.6f, 1e-6f);  // the terms themselves are not clamped
}

TEST(ReferenceLighting, DisabledLightsContributeNothing) {
    HandCase c;
    c.light(3, {0, 0, 1, 0}).params.diffuse = {1, 1, 1, 1};
    c.lights[3].enabled = false;
    c.front.diffuse = {1, 1, 1, 1};
    expect_color(c.eval({0, 0, -3}, {0, 0, 1}).color, {0, 0, 0, 1});
}

// ---- eye_lights ------------------------------------------------------------------------------

TEST(EyeLights, WorldSpaceLightsGoThroughTheViewingTransform) {
    gt::Scene s;
    s.camera.eye = {0, 0, 3};
    s.camera.center = {0, 0, 0};
    s.camera.up = {0, 1, 0};
    s.light_space = gt::LightSpace::World;
    s.lights[0].enabled = true;
    s.lights[0].position = {1, 2, 3, 1};
    s.lights[1].enabled = true;
    s.lights[1].position = {0, 0, 1, 0};
    s.lights[1].spot_direction = {0, 2, 0};
    s.lights[1].spot_cutoff = 45;
    s.lights[2].position = {5, 5, 5, 1};  // disabled: the list never sets it, GL keeps its default
    s.rotation = {30, 40, 50};  // moves the model only
    const Lights e = gt::eye_lights(s);
    EXPECT_TRUE(e[0].enabled);
    EXPECT_TRUE(e[1].enabled);
    EXPECT_FALSE(e[2].enabled);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(e[0].position[k], glm::vec4(1, 2, 0, 1)[k], 1e-6f);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(e[1].position[k], glm::vec4(0, 0, 1, 0)[k], 1e-6f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[1].spot_direction[k], glm::vec3(0, 2, 0)[k], 1e-6f);
    EXPECT_EQ(e[2].position, glm::vec4(0, 0, 1, 0));
    EXPECT_EQ(e[0].params, s.lights[0]);

    // Looking from +x at the origin: world +x points at the viewer (eye +z), world +z to the
    // viewer's left (eye -x). Directions rotate and stay unnormalised.
    s.camera.eye = {3, 0, 0};
    s.lights[1].spot_direction = {0, 0, 2};
    const Lights f = gt::eye_lights(s);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(f[0].position[k], glm::vec4(-3, 2, -2, 1)[k], 1e-5f);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(f[1].position[k], glm::vec4(-1, 0, 0, 0)[k], 1e-6f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[1].spot_direction[k], glm::vec3(-2, 0, 0)[k], 1e-6f);
}

TEST(EyeLights, ObjectSpaceLightsTurnWithTheModel) {
    gt::Scene s;
    s.camera.eye = {0, 0, 3};
    s.light_space = gt::LightSpace::Object;
    s.rotation = {0, 90, 0};
    s.lights[0].enabled = true;
    s.lights[0].position = {1, 0, 0, 1};
    s.lights[0].spot_direction = {0, 0, -2};
    s.lights[0].spot_cutoff = 30;
    // glRotatef(90, 0, 1, 0) takes +x to -z and -z to -x; then the viewing transform, 3 back.
    const Lights e = gt::eye_lights(s);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(e[0].position[k], glm::vec4(0, 0, -4, 1)[k], 1e-6f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[0].spot_direction[k], glm::vec3(-2, 0, 0)[k], 1e-6f);
    // The model's glScalef comes after the light: it scales the model only.
    s.model_scale = {2, 2, 2};
    const Lights f = gt::eye_lights(s);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(f[0].position[k], e[0].position[k], 1e-6f);
}

TEST(EyeLights, EyeSpaceLightsIgnoreTheCamera) {
    gt::Scene s;
    s.camera.eye = {3, 1, 0};
    s.light_space = gt::LightSpace::Eye;
    s.lights[2].enabled = true;
    s.lights[2].position = {-2, 2, 2, 1};
    s.lights[2].spot_direction = {1, -1, -1};
    s.lights[2].spot_cutoff = 60;  // a spotlight: its direction is part of the list
    const Lights e = gt::eye_lights(s);
    EXPECT_EQ(e[2].position, glm::vec4(-2, 2, 2, 1));
    EXPECT_EQ(e[2].spot_direction, glm::vec3(1, -1, -1));
}

}  // namespace
