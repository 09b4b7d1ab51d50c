// test_vertex_order.cpp: the triangle order for a software rasterizer's vertex cache
// (core/models/vertex_order.h): the same triangles, each as it was, and fewer shader runs in
// the cache's model. That the emulator draws the same pictures with it: test_gl33.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <tuple>
#include <vector>

#include "core/models/mesh.h"
#include "core/models/vertex_order.h"

using namespace gt;

namespace {

std::vector<std::array<uint32_t, 3>> triangles(const std::vector<uint32_t>& idx, size_t first, size_t count) {
    std::vector<std::array<uint32_t, 3>> t;
    for (size_t i = first; i + 3 <= first + count; i += 3) t.push_back({idx[i], idx[i + 1], idx[i + 2]});
    std::sort(t.begin(), t.end());
    return t;
}

}  // namespace

TEST(VertexOrder, CountsShaderRunsAsTheCacheTakesThem) {
    // One triangle: one run of four lanes shades all three.
    EXPECT_EQ(vertex_shader_runs({0, 1, 2}, 0, 3), 1u);
    // The last vertex is taken first: (5, 3, 4) misses at 5, whose run shades 5, 3, 4 and the
    // next entry; two triangles with nothing shared take two runs...
    EXPECT_EQ(vertex_shader_runs({0, 1, 2, 3, 4, 5}, 0, 6), 2u);
    // ...and one held triangle drawn again takes none.
    EXPECT_EQ(vertex_shader_runs({0, 1, 2, 0, 1, 2}, 0, 6), 1u);
    // Index 64 takes index 0's slot: 0 is shaded again.
    EXPECT_EQ(vertex_shader_runs({0, 1, 2, 64, 65, 66, 0, 1, 2}, 0, 9), 3u);
    // A batch of 128 triangles starts with an empty cache.
    std::vector<uint32_t> same;
    for (int t = 0; t < 129; ++t) same.insert(same.end(), {0, 1, 2});
    EXPECT_EQ(vertex_shader_runs(same, 0, same.size()), 2u);
    // Only the range asked for.
    EXPECT_EQ(vertex_shader_runs({0, 1, 2, 3, 4, 5, 6, 7, 8}, 3, 3), 1u);
}

TEST(VertexOrder, KeepsEveryTriangleAsItWas) {
    for (const char* name : {"teapot", "torus", "sphere", "cube", "icosahedron"}) {
        const Mesh m = make_builtin_model(name, 12);
        for (const MeshGroup& g : m.groups) {
            const std::vector<uint32_t> o = order_for_vertex_cache(m.indices, g.first_index, g.index_count);
            ASSERT_EQ(o.size(), g.index_count) << name;
            // The same triangles, each with its vertices in its own order (its winding and its
            // provoking vertex): equal as sorted lists of ordered triples.
            EXPECT_EQ(triangles(o, 0, o.size()), triangles(m.indices, g.first_index, g.index_count)) << name;
        }
    }
}

TEST(VertexOrder, HalvesTheShaderRunsOfTheTutorsModels) {
    // The teapot (lightposition's model) and the torus (lightmaterial's) at the tutors' own
    // tessellation and coarse: at most 0.6 of the runs. A row longer than the cache holds (the
    // teapot at 64: 65 vertices) and the sphere's fan at the poles gain less: at most 0.85.
    for (const auto& [name, tess, most] : std::vector<std::tuple<const char*, int, double>>{
             {"teapot", 28, 0.6}, {"torus", 28, 0.6}, {"teapot", 6, 0.6}, {"teapot", 64, 0.85}, {"sphere", 28, 0.85}}) {
        const Mesh m = make_builtin_model(name, tess);
        size_t before = 0, after = 0;
        for (const MeshGroup& g : m.groups) {
            before += vertex_shader_runs(m.indices, g.first_index, g.index_count);
            after += vertex_shader_runs(order_for_vertex_cache(m.indices, g.first_index, g.index_count), 0,
                                        g.index_count);
        }
        std::cout << "[vertex order] " << name << " " << tess << ": " << before << " -> " << after << " shader runs\n";
        EXPECT_LT(static_cast<double>(after), most * static_cast<double>(before)) << name << " " << tess;
        // Never fewer than a run per four vertices.
        EXPECT_GE(after * 4, m.positions.size() / 3) << name;
    }
}

TEST(VertexOrder, TakesAnEmptyOrPartRange) {
    EXPECT_TRUE(order_for_vertex_cache({}, 0, 0).empty());
    const std::vector<uint32_t> idx = {9, 9, 9, 0, 1, 2, 2, 1, 3, 9, 9, 9};
    const std::vector<uint32_t> o = order_for_vertex_cache(idx, 3, 6);
    EXPECT_EQ(triangles(o, 0, o.size()), triangles(idx, 3, 6));
}
