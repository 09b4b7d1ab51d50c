// test_gl33_variant.cpp: the per-vertex program's sources specialised to a state
// (core/render/gl33_variant.h): which branches become constants. That the specialised
// programs draw Mesa's pictures: test_gl33.cpp (its random scenes draw through them); that
// they build: here, in a core context.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/render/gl33.h"
#include "core/render/gl33_variant.h"
#include "core/render/offscreen.h"

using namespace gt;

namespace {

// The per-vertex program's sources, as the renderer makes them (per_pixel a constant false).
Gl33VariantSources per_vertex_sources() {
    std::string vs = gl33_vertex_source(), fs = gl33_fragment_source();
    const std::string decl = "uniform bool  per_pixel;", constant = "const bool    per_pixel = false;";
    vs.replace(vs.find(decl), decl.size(), constant);
    fs.replace(fs.find(decl), decl.size(), constant);
    return {vs, fs};
}

// Light 0 on as the tutors' default: positional, not a spot, not attenuated.
TracedGlState one_light() {
    TracedGlState st;
    st.lighting = true;
    st.lights[0].enabled = true;
    st.lights[0].position = {1, 1, 1, 1};
    return st;
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Gl33Variant, APlainLightFoldsTheSpotAttenuationAndDirectionBranches) {
    const Gl33VariantSources src = per_vertex_sources();
    const auto v = gl33_variant_sources(src.vertex, src.fragment, one_light());
    ASSERT_TRUE(v);
    for (const std::string& s : {v->vertex, v->fragment}) {
        EXPECT_TRUE(has(s, "for (int i = 0; i < 1; ++i) {"));
        EXPECT_TRUE(has(s, "const bool    lighting = true;"));
        EXPECT_TRUE(has(s, "const bool    local_viewer = false;"));
        EXPECT_TRUE(has(s, "const bool    two_side = false;"));
        EXPECT_TRUE(has(s, "if (true) {")) << "positional";
        EXPECT_FALSE(has(s, "if (light_spot_cutoff[i] != 180.0) {"));
        EXPECT_TRUE(has(s, "attenuation = 1.0;"));
        EXPECT_TRUE(has(s, "bool attenuated_or_spot = false;"));
    }
    EXPECT_TRUE(has(v->vertex, "const bool normalize_normals = false;"));
    EXPECT_TRUE(has(v->fragment, "const bool flat_shading = false;"));
}

TEST(Gl33Variant, ABranchALightThatIsOnNeedsStays) {
    const Gl33VariantSources src = per_vertex_sources();
    TracedGlState st = one_light();
    st.lights[0].params.spot_cutoff = 30;              // a spot
    st.lights[2].enabled = true;                       // and a directional light
    st.lights[2].position = {0, 0, 1, 0};
    st.lights[2].params.linear_attenuation = 0.5f;     // attenuation does not apply to it
    const auto v = gl33_variant_sources(src.vertex, src.fragment, st);
    ASSERT_TRUE(v);
    EXPECT_TRUE(has(v->vertex, "for (int i = 0; i < 3; ++i) {"));
    EXPECT_TRUE(has(v->vertex, "if (light_spot_cutoff[i] != 180.0) {"));
    EXPECT_TRUE(has(v->vertex, "if (light_pos[i].w != 0.0) {")) << "one positional, one directional";
    EXPECT_TRUE(has(v->vertex, "attenuation = 1.0;")) << "light 0 is not attenuated, light 2 is directional";
    EXPECT_FALSE(has(v->vertex, "bool attenuated_or_spot = false;"));
    // Attenuated: the equation stays.
    st.lights[0].params.constant_attenuation = 2;
    const auto a = gl33_variant_sources(src.vertex, src.fragment, st);
    EXPECT_TRUE(has(a->vertex, "attenuation = 1.0 / (light_Kc[i]"));
    EXPECT_NE(gl33_variant_key(st), gl33_variant_key(one_light()));
}

TEST(Gl33Variant, KeysSeparateWhatTheSourcesSeparate) {
    const TracedGlState a = one_light();
    TracedGlState b = a;
    b.lights[0].position = {1, 1, 1, 0};  // directional now
    TracedGlState c = a;
    c.light_model.local_viewer = true;
    TracedGlState d = a;
    d.normalize = true;
    TracedGlState e = a;
    e.lights[0].params.diffuse = {0.5f, 0.5f, 0.5f, 1};  // a colour is a uniform: the same program
    EXPECT_NE(gl33_variant_key(a), gl33_variant_key(b));
    EXPECT_NE(gl33_variant_key(a), gl33_variant_key(c));
    EXPECT_NE(gl33_variant_key(a), gl33_variant_key(d));
    EXPECT_EQ(gl33_variant_key(a), gl33_variant_key(e));
    const Gl33VariantSources src = per_vertex_sources();
    EXPECT_TRUE(has(gl33_variant_sources(src.vertex, src.fragment, b)->vertex, "if (false) {\n            vec3 d"));
}

TEST(Gl33Variant, SourcesThatAreNotTheEmulatorsAreNotSpecialised) {
    EXPECT_FALSE(gl33_variant_sources("void main() {}", "void main() {}", one_light()));
}

namespace {

// The interpolants a stage declares, by name, from "out vec4 front_color;"-like lines.
std::vector<std::string> interface(const std::string& src, const std::string& qualifier) {
    std::vector<std::string> names;
    for (const char* name : {"eye_position", "eye_normal", "front_color", "back_color", "front_color_flat",
                             "back_color_flat"})
        for (const char* type : {" vec3 ", " vec4 "})
            if (has(src, qualifier + type + name + ";")) names.emplace_back(name);
    return names;
}

}  // namespace

TEST(Gl33Variant, OnlyTheColoursTheFragmentStageReadsArePassedBetweenTheStages) {
    const Gl33VariantSources src = per_vertex_sources();
    ASSERT_EQ(interface(src.vertex, "out").size(), 6u) << "the unspecialised program passes all six";
    struct Case {
        bool two_side, flat;
        std::vector<std::string> passed;
    };
    for (const Case& c : {Case{false, false, {"front_color"}}, Case{true, false, {"front_color", "back_color"}},
                          Case{false, true, {"front_color_flat"}},
                          Case{true, true, {"front_color_flat", "back_color_flat"}}}) {
        TracedGlState st = one_light();
        st.light_model.two_side = c.two_side;
        st.shade_model = c.flat ? ShadeModel::Flat : ShadeModel::Smooth;
        const auto v = gl33_variant_sources(src.vertex, src.fragment, st);
        ASSERT_TRUE(v);
        EXPECT_EQ(interface(v->vertex, "out"), c.passed) << "two_side " << c.two_side << " flat " << c.flat;
        EXPECT_EQ(interface(v->fragment, "in"), c.passed) << "two_side " << c.two_side << " flat " << c.flat;
    }
}

// Every specialisation builds (a variant that did not would be drawn by the unspecialised
// program: the same pixels, so only variant_log() tells), in a real 3.3 core context.
TEST(Gl33Variant, EveryShadingCombinationBuildsInACoreContext) {
    OffscreenContext core(32, 32, GlProfile::Core33);
    Gl33Renderer r;
    ASSERT_TRUE(r.ready()) << r.log();
    Scene s = default_scene(Tutor::LightMaterial);
    s.model.name = "sphere";
    s.model.tessellation = 8;
    for (const bool two_side : {false, true})
        for (const bool flat : {false, true})
            for (const bool spot : {false, true}) {
                s.light_model.two_side = two_side;
                s.shade_model = flat ? ShadeModel::Flat : ShadeModel::Smooth;
                s.lights[0].spot_cutoff = spot ? 30.0f : 180.0f;
                r.draw_screen_view(s, Viewport{0, 0, 32, 32});
            }
    EXPECT_EQ(r.variant_log(), "");
}
