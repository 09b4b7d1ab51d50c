// test_gl33_variant.cpp: the per-vertex program's sources specialised to a state
// (core/render/gl33_variant.h): which branches become constants. That the specialised
// programs draw Mesa's pictures: test_gl33.cpp (its random scenes draw through them).
#include <gtest/gtest.h>

#include <string>

#include "core/render/gl33.h"
#include "core/render/gl33_variant.h"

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
