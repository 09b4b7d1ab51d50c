// test_models.cpp: the models layer without GL: built-in geometry (unit normals, outward
// counter-clockwise winding, unitized extents, the teapot's orientation and degenerate
// corners, GLUT's torus), OBJ/MTL loading (the classic models, crease-angle smoothing,
// materials) and a corpus of malformed files that must each fail with one clear line.
#include <gtest/gtest.h>

#include <time.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/models/mesh.h"
#include "test_helpers.h"

using namespace gt;
namespace fs = std::filesystem;

namespace {

glm::dvec3 pos(const Mesh& m, size_t i) {
    return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
}
glm::dvec3 nrm(const Mesh& m, size_t i) {
    return {m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]};
}

struct Bounds {
    glm::dvec3 lo{1e300}, hi{-1e300};
};
Bounds bounds(const Mesh& m) {
    Bounds b;
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        b.lo = glm::min(b.lo, pos(m, i));
        b.hi = glm::max(b.hi, pos(m, i));
    }
    return b;
}

// Array sizes agree, indices are in range, groups tile the index list, numbers are finite and
// normals unit length.
void expect_well_formed(const Mesh& m, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(m.positions.size(), m.normals.size());
    ASSERT_EQ(m.positions.size() % 3, 0u);
    ASSERT_EQ(m.indices.size() % 3, 0u);
    ASSERT_GT(m.triangle_count(), 0u);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertex_count());
    ASSERT_FALSE(m.groups.empty());
    uint32_t next = 0;
    for (const MeshGroup& g : m.groups) {
        EXPECT_EQ(g.first_index, next);
        EXPECT_EQ(g.index_count % 3, 0u);
        next += g.index_count;
    }
    EXPECT_EQ(next, m.indices.size());
    for (float p : m.positions) ASSERT_TRUE(std::isfinite(p));
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec3 n = nrm(m, i);
        ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z))
            << "vertex " << i;
        ASSERT_NEAR(glm::length(n), 1.0, 1e-5) << "vertex " << i;
    }
}

void expect_unitized(const Mesh& m, const std::string& what) {
    SCOPED_TRACE(what);
    const Bounds b = bounds(m);
    const glm::dvec3 c = (b.lo + b.hi) * 0.5, h = (b.hi - b.lo) * 0.5;
    EXPECT_NEAR(c.x, 0, 1e-5);
    EXPECT_NEAR(c.y, 0, 1e-5);
    EXPECT_NEAR(c.z, 0, 1e-5);
    EXPECT_NEAR(std::max({h.x, h.y, h.z}), 1, 1e-5);
}

double signed_volume(const Mesh& m) {
    double v = 0;
    for (size_t t = 0; t < m.triangle_count(); ++t)
        v += glm::dot(pos(m, m.indices[3 * t]),
                      glm::cross(pos(m, m.indices[3 * t + 1]), pos(m, m.indices[3 * t + 2])));
    return v / 6;
}

// Every triangle with area winds counter-clockwise around its vertices' normals. Returns the
// number of offending triangles.
size_t winding_disagreements(const Mesh& m) {
    size_t bad = 0;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
        const glm::dvec3 f = glm::cross(pos(m, b) - pos(m, a), pos(m, c) - pos(m, a));
        if (glm::length(f) < 1e-12) continue;
        if (glm::dot(f, nrm(m, a) + nrm(m, b) + nrm(m, c)) <= 0) ++bad;
    }
    return bad;
}

std::string write_temp(const std::string& name, const std::string& text) {
    const std::string p = gt::test::temp_dir() + "/" + name;
    gt::test::write_text(p, text);
    return p;
}

// The message of the ModelError that loading `path` throws ("" if it loads).
std::string load_error(const std::string& path) {
    try {
        load_obj_model(path);
    } catch (const ModelError& e) {
        return e.what();
    }
    return "";
}

std::string bad(const std::string& name) {
    return std::string(GLTUTOR_TEST_DATA_DIR) + "/bad_obj/" + name;
}

// A one-line error naming the file, with ":LINE:" when a line is given, and the phrase.
void expect_error(const std::string& path, int line, const std::string& phrase) {
    SCOPED_TRACE(path);
    const std::string msg = load_error(path);
    ASSERT_FALSE(msg.empty()) << "loaded without error";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(fs::path(path).filename().string()), std::string::npos) << msg;
    if (line > 0) {
        EXPECT_NE(msg.find(":" + std::to_string(line) + ": "), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(phrase), std::string::npos) << msg;
}

const char* kCubeNoNormals = R"(# a unit cube, counter-clockwise quads, no normals
v -1 -1 -1
v  1 -1 -1
v  1  1 -1
v -1  1 -1
v -1 -1  1
v  1 -1  1
v  1  1  1
v -1  1  1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 4 8 7 3
f 1 5 8 4
f 2 3 7 6
)";

}  // namespace

// ---- built-ins ----------------------------------------------------------------------------

TEST(BuiltinModels, NamesInMenuOrder) {
    const std::vector<std::string> expected{"teapot", "torus",    "sphere", "cube",
                                            "cone",   "cylinder", "plane",  "icosahedron"};
    EXPECT_EQ(builtin_model_names(), expected);
    for (const auto& n : expected) EXPECT_TRUE(is_builtin_model(n));
    EXPECT_FALSE(is_builtin_model("dodecahedron"));
    EXPECT_FALSE(is_builtin_model("teapot.obj"));
}

TEST(BuiltinModels, AllBuildWellFormedAtSeveralTessellations) {
    for (const auto& name : builtin_model_names()) {
        for (int tess : {-5, 0, 1, 2, 3, 10, 28, 64, 1000}) {
            const std::string what = name + " @" + std::to_string(tess);
            const Mesh m = make_builtin_model(name, tess);
            expect_well_formed(m, what);
            if (name != "torus") expect_unitized(m, what);
            // One or two triangles per teapot patch cannot follow the surface: the handle's
            // and spout's four patch corners lie in one plane that contains their normals.
            if (name != "teapot" || tess >= 3) {
                EXPECT_EQ(winding_disagreements(m), 0u) << what;
            }
            if (name != "plane") {
                EXPECT_GT(signed_volume(m), 0.1) << what << ": closed and outward";
            }
            ASSERT_EQ(m.groups.size(), 1u);
            EXPECT_FALSE(m.groups[0].material.has_value());
        }
    }
}

TEST(BuiltinModels, TessellationIsClampedNotRejected) {
    EXPECT_EQ(make_builtin_model("teapot", 0).triangle_count(),
              make_builtin_model("teapot", 1).triangle_count());
    EXPECT_EQ(make_builtin_model("teapot", 99).triangle_count(),
              make_builtin_model("teapot", 64).triangle_count());
    EXPECT_EQ(make_builtin_model("torus", 1).vertex_count(), 9u);  // at least 3 x 3
}

TEST(BuiltinModels, UnknownNameIsAModelError) {
    EXPECT_THROW(make_builtin_model("dodecahedron", 10), ModelError);
    try {
        load_model(ModelChoice{"teapott", 10});
        FAIL() << "no error";
    } catch (const ModelError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("teapott: unknown model"), std::string::npos) << msg;
        EXPECT_NE(msg.find("teapot, torus"), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos);
    }
}

TEST(BuiltinModels, LoadModelDispatches) {
    const Mesh a = load_model(ModelChoice{"cube", 2});
    EXPECT_EQ(a.triangle_count(), 6u * 2 * 2 * 2);
    const std::string p = write_temp("dispatch.obj", kCubeNoNormals);
    EXPECT_EQ(load_model(ModelChoice{p, 10}).triangle_count(), 12u);
}

TEST(BuiltinModels, CubeFacesAreFlatGrids) {
    for (int n : {1, 3}) {
        const Mesh m = make_builtin_model("cube", n);
        EXPECT_EQ(m.vertex_count(), size_t(6 * (n + 1) * (n + 1)));
        EXPECT_EQ(m.triangle_count(), size_t(12 * n * n));
        for (size_t i = 0; i < m.vertex_count(); ++i) {
            const glm::dvec3 v = nrm(m, i), p = pos(m, i);
            // Axis-aligned, and the vertex lies on the face it faces.
            EXPECT_NEAR(std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z), 1, 1e-6);
            EXPECT_NEAR(glm::dot(v, p), 1, 1e-6);
        }
    }
}

TEST(BuiltinModels, SphereNormalsAreItsPositions) {
    const Mesh m = make_builtin_model("sphere", 10);
    EXPECT_EQ(m.triangle_count(), size_t(2 * 20 * 10 - 2 * 20));
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        EXPECT_NEAR(glm::length(pos(m, i)), 1, 1e-5);
        EXPECT_GT(glm::dot(pos(m, i), nrm(m, i)), 0.99999);
    }
}

TEST(BuiltinModels, PlaneFacesTheDefaultCamera) {
    const Mesh m = make_builtin_model("plane", 3);
    EXPECT_EQ(m.vertex_count(), size_t(13 * 13));
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        EXPECT_EQ(pos(m, i).z, 0);
        EXPECT_EQ(nrm(m, i), glm::dvec3(0, 0, 1));
    }
    EXPECT_EQ(make_builtin_model("plane", 1).vertex_count(), size_t(5 * 5));
}

TEST(BuiltinModels, IcosahedronLevels) {
    EXPECT_EQ(make_builtin_model("icosahedron", 1).triangle_count(), 20u);
    EXPECT_EQ(make_builtin_model("icosahedron", 16).triangle_count(), 20u);
    EXPECT_EQ(make_builtin_model("icosahedron", 17).triangle_count(), 80u);
    EXPECT_EQ(make_builtin_model("icosahedron", 64).triangle_count(), 1280u);
    // Flat facets: the three corners of each triangle share the facet normal.
    const Mesh m = make_builtin_model("icosahedron", 1);
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        const uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
        const glm::dvec3 f =
            glm::normalize(glm::cross(pos(m, b) - pos(m, a), pos(m, c) - pos(m, a)));
        for (uint32_t v : {a, b, c}) EXPECT_GT(glm::dot(f, nrm(m, v)), 0.99999);
    }
}

// glutSolidTorus(0.25, 0.75, n, n) in freeglut: vertex j*n+i on ring psi = 2 pi j / n and side
// phi = -2 pi i / n.
TEST(BuiltinModels, TorusIsGlutSolidTorus) {
    for (int n : {3, 5, 28, 64}) {
        const Mesh m = make_builtin_model("torus", n);
        ASSERT_EQ(m.vertex_count(), size_t(n * n));
        EXPECT_EQ(m.triangle_count(), size_t(2 * n * n));
        for (int j : {0, 1, n / 2, n - 1}) {
            for (int i : {0, 1, n / 3, n - 1}) {
                const double psi = 2 * std::numbers::pi * j / n,
                             phi = -2 * std::numbers::pi * i / n;
                const size_t v = size_t(j * n + i);
                const glm::dvec3 p(std::cos(psi) * (0.75 + 0.25 * std::cos(phi)),
                                   std::sin(psi) * (0.75 + 0.25 * std::cos(phi)),
                                   0.25 * std::sin(phi));
                const glm::dvec3 q(std::cos(psi) * std::cos(phi), std::sin(psi) * std::cos(phi),
                                   std::sin(phi));
                EXPECT_NEAR(glm::length(pos(m, v) - p), 0, 1e-6) << n << " " << j << " " << i;
                EXPECT_NEAR(glm::length(nrm(m, v) - q), 0, 1e-6) << n << " " << j << " " << i;
            }
        }
        // In the xy plane facing the viewer, not unitized: its outer radius is exactly 1.
        const Bounds b = bounds(m);
        EXPECT_EQ(b.hi.x, 1.0);
        EXPECT_LE(b.hi.z, 0.25 + 1e-7);
        EXPECT_GE(b.lo.z, -0.25 - 1e-7);
        if (n % 4 == 0) {
            EXPECT_NEAR(b.hi.z, 0.25, 1e-6);
            EXPECT_NEAR(b.lo.z, -0.25, 1e-6);
        }
    }
}

// ---- the teapot ---------------------------------------------------------------------------

namespace {

struct TeapotFrame {
    Bounds box;
    glm::dvec3 lid_top;  // the vertex of greatest y
    double x_axis, z_axis;  // the vertical axis of revolution through the lid top
};

TeapotFrame teapot_frame(const Mesh& m) {
    TeapotFrame f;
    f.box = bounds(m);
    size_t top = 0;
    for (size_t i = 0; i < m.vertex_count(); ++i)
        if (pos(m, i).y > pos(m, top).y) top = i;
    f.lid_top = pos(m, top);
    f.x_axis = f.lid_top.x;
    f.z_axis = f.lid_top.z;
    return f;
}

}  // namespace

TEST(Teapot, SpoutAlongPlusXLidUpPlusY) {
    const Mesh m = make_builtin_model("teapot", 10);
    const TeapotFrame f = teapot_frame(m);
    // Lid up: the highest point is on the axis, level with the top of the box.
    EXPECT_NEAR(f.lid_top.y, f.box.hi.y, 1e-6);
    EXPECT_NEAR(f.z_axis, 0, 1e-4);  // the spout and handle lie in the xy plane
    // The spout (x up to 3.43 in the file's units) reaches further from the axis than the
    // handle (-3.0), and its tip is high: teapot.bpt's spout tip is at z = 2.4..2.5 of 0..3.15.
    size_t right = 0, left = 0;
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        if (pos(m, i).x > pos(m, right).x) right = i;
        if (pos(m, i).x < pos(m, left).x) left = i;
    }
    EXPECT_GT(pos(m, right).x - f.x_axis, f.x_axis - pos(m, left).x);
    const double height = f.box.hi.y - f.box.lo.y;
    const double tip = (pos(m, right).y - f.box.lo.y) / height * 3.15;
    EXPECT_GT(tip, 2.3);
    EXPECT_LT(tip, 2.6);
    EXPECT_NEAR(pos(m, right).z, 0, 0.15);
}

TEST(Teapot, LidTopAndBottomCentreHaveUpAndDownNormals) {
    for (int tess : {1, 2, 10, 64}) {
        const Mesh m = make_builtin_model("teapot", tess);
        const TeapotFrame f = teapot_frame(m);
        size_t top = 0, bottom = 0;
        for (size_t i = 0; i < m.vertex_count(); ++i) {
            const glm::dvec3 p = pos(m, i), n = nrm(m, i);
            ASSERT_FALSE(std::isnan(n.x) || std::isnan(n.y) || std::isnan(n.z));
            const double off_axis = std::hypot(p.x - f.x_axis, p.z - f.z_axis);
            if (off_axis > 1e-4) continue;
            if (std::fabs(p.y - f.box.hi.y) < 1e-6) {
                EXPECT_GT(n.y, 0.99) << "lid top normal " << n.x << " " << n.y << " " << n.z;
                ++top;
            }
            if (std::fabs(p.y - f.box.lo.y) < 1e-6) {
                EXPECT_LT(n.y, -0.99) << "bottom normal " << n.x << " " << n.y << " " << n.z;
                ++bottom;
            }
        }
        EXPECT_GE(top, 4u) << tess;     // one per patch column at least
        EXPECT_GE(bottom, 4u) << tess;
    }
}

TEST(Teapot, BodyNormalsPointAwayFromTheAxis) {
    const Mesh m = make_builtin_model("teapot", 16);
    const TeapotFrame f = teapot_frame(m);
    const double height = f.box.hi.y - f.box.lo.y;
    size_t checked = 0;
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec3 p = pos(m, i), n = nrm(m, i);
        const double z_file = (p.y - f.box.lo.y) / height * 3.15;
        // The body between bottom and rim, away from the spout and handle (which sit at z = 0).
        if (z_file < 0.3 || z_file > 2.3 || std::fabs(p.z - f.z_axis) < 0.3) continue;
        const glm::dvec3 radial(p.x - f.x_axis, 0, p.z - f.z_axis);
        EXPECT_GT(glm::dot(radial, n), 0) << p.x << " " << p.y << " " << p.z;
        ++checked;
    }
    EXPECT_GT(checked, 500u);
}

TEST(Teapot, DefaultTessellationSize) {
    const Mesh m = make_builtin_model("teapot", 10);
    EXPECT_EQ(m.vertex_count(), 32u * 11 * 11);
    // Two triangles per quad, less those on the collapsed edges of the 8 lid-top and bottom
    // patches (one per quad along that edge).
    EXPECT_EQ(m.triangle_count(), 32u * 200 - 8 * 10);
}

// ---- OBJ loading ----------------------------------------------------------------------------

TEST(ObjLoader, CubeWithoutNormalsSplitsAtTheCreaseAngle) {
    const Mesh m = load_obj_model(write_temp("cube.obj", kCubeNoNormals));
    expect_well_formed(m, "cube");
    expect_unitized(m, "cube");
    EXPECT_EQ(m.vertex_count(), 24u);  // faces meet at exactly 90 degrees: split
    EXPECT_EQ(m.triangle_count(), 12u);
    EXPECT_GT(signed_volume(m), 7.9);
    EXPECT_EQ(winding_disagreements(m), 0u);
    for (size_t i = 0; i < m.vertex_count(); ++i) {
        const glm::dvec3 n = nrm(m, i);
        EXPECT_NEAR(std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z), 1, 1e-6);  // facet normals
        EXPECT_NEAR(glm::dot(n, pos(m, i)), 1, 1e-6);
    }
    EXPECT_TRUE(m.warnings.empty());
    ASSERT_EQ(m.groups.size(), 1u);
    EXPECT_FALSE(m.groups[0].material.has_value());
}

TEST(ObjLoader, OctahedronWithoutNormalsIsSmoothed) {
    // Faces meet at about 109 degrees (normals 70.5 apart): under the crease, so shared.
    const Mesh m = load_obj_model(write_temp("octa.obj", R"(v 1 0 0
v -1 0 0
v 0 1 0
v 0 -1 0
v 0 0 1
v 0 0 -1
f 1 3 5
f 3 2 5
f 2 4 5
f 4 1 5
f 3 1 6
f 2 3 6
f 4 2 6
f 1 4 6
)"));
    expect_well_formed(m, "octahedron");
    EXPECT_EQ(m.vertex_count(), 6u);
    EXPECT_EQ(m.triangle_count(), 8u);
    for (size_t i = 0; i < m.vertex_count(); ++i)
        EXPECT_GT(glm::dot(nrm(m, i), pos(m, i)), 0.99999);
    EXPECT_GT(signed_volume(m), 0);
}

TEST(ObjLoader, FileNormalsAreUsedAndDeduplicated) {
    const Mesh m = load_obj_model(write_temp("normals.obj", R"(v 0 0 0
v 2 0 0
v 2 2 0
v 0 2 0
vn 0 0 3
f 1//1 2//1 3//1 4//1
f -4//-1 -2//-1 -1//-1
)"));
    expect_well_formed(m, "normals");
    EXPECT_EQ(m.vertex_count(), 4u);
    EXPECT_EQ(m.triangle_count(), 3u);
    for (size_t i = 0; i < m.vertex_count(); ++i) EXPECT_EQ(nrm(m, i), glm::dvec3(0, 0, 1));
}

TEST(ObjLoader, TolerantOfCommentsLineEndsAndByteOrderMark) {
    const std::string text = "\xEF\xBB\xBFv 0 0 0 # origin\r\nv +1 0 0\rv 0 1.e0 0\r\n"
                             "vt 0.5\nf 1/1 2/1 3/1 # a comment\r\n";
    const Mesh m = load_obj_model(write_temp("tolerant.obj", text));
    EXPECT_EQ(m.triangle_count(), 1u);
    EXPECT_EQ(m.vertex_count(), 3u);
}

TEST(ObjLoader, MaterialsFromMtl) {
    write_temp("mats.mtl", R"(newmtl shiny
Ka 0.1 0.2 0.3
Kd 0.4 0.5 0.6
Ks 0.7 0.8 0.9
Ke 0.01 0.02 0.03
Ns 500
d 0.25
newmtl dull
Kd 1 0 0
newmtl over
Ns 5000
)");
    const Mesh m = load_obj_model(write_temp("mats.obj", R"(mtllib mats.mtl
v 0 0 0
v 1 0 0
v 0 1 0
v 1 1 0
usemtl shiny
f 1 2 3
usemtl dull
f 2 4 3
usemtl over
f 1 2 4
usemtl shiny
f 1 2 4
)"));
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
    ASSERT_EQ(m.groups.size(), 3u);  // one per material, in order of first use
    EXPECT_EQ(m.groups[0].material_name, "shiny");
    EXPECT_EQ(m.groups[0].index_count, 6u);
    ASSERT_TRUE(m.groups[0].material.has_value());
    const Material& s = *m.groups[0].material;
    EXPECT_EQ(s.ambient, (Vec4{0.1f, 0.2f, 0.3f, 1}));
    EXPECT_EQ(s.diffuse, (Vec4{0.4f, 0.5f, 0.6f, 0.25f}));  // d is the diffuse alpha
    EXPECT_EQ(s.specular, (Vec4{0.7f, 0.8f, 0.9f, 1}));
    EXPECT_EQ(s.emission, (Vec4{0.01f, 0.02f, 0.03f, 1}));
    EXPECT_FLOAT_EQ(s.shininess, 64);  // Ns 0..1000 -> GL 0..128
    // Whatever the MTL leaves out keeps GL's default.
    ASSERT_TRUE(m.groups[1].material.has_value());
    EXPECT_EQ(m.groups[1].material->diffuse, (Vec4{1, 0, 0, 1}));
    EXPECT_EQ(m.groups[1].material->ambient, (Vec4{0.2f, 0.2f, 0.2f, 1}));
    EXPECT_EQ(m.groups[1].material->shininess, 0);
    ASSERT_TRUE(m.groups[2].material.has_value());
    EXPECT_EQ(m.groups[2].material->shininess, 128);  // clamped
}

TEST(ObjLoader, GroupMaterialsGivenAfterTheFaces) {
    // The classic GLM reader's rule, which al.obj relies on: "group X" then "usemtl Y" at the
    // end of the file gives group X the material Y.
    write_temp("late.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
    const Mesh m = load_obj_model(write_temp("late.obj", R"(mtllib late.mtl
v 0 0 0
v 1 0 0
v 0 1 0
g a
f 1 2 3
g b
f 1 3 2
g a
f 2 3 1
group a
usemtl red
group b
usemtl blue
)"));
    ASSERT_EQ(m.groups.size(), 2u);
    EXPECT_EQ(m.groups[0].material_name, "red");
    EXPECT_EQ(m.groups[0].index_count, 6u);
    EXPECT_EQ(m.groups[1].material_name, "blue");
    ASSERT_TRUE(m.groups[1].material.has_value());
    EXPECT_EQ(m.groups[1].material->diffuse, (Vec4{0, 0, 1, 1}));
}

TEST(ObjLoader, UndefinedMaterialIsAWarning) {
    write_temp("some.mtl", "newmtl red\nKd 1 0 0\n");
    const Mesh m =
        load_obj_model(write_temp("undefined.obj", "mtllib some.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                   "usemtl green\nf 1 2 3\n"));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("undefined.obj:5: warning: material 'green'"), std::string::npos)
        << m.warnings[0];
    ASSERT_EQ(m.groups.size(), 1u);
    EXPECT_EQ(m.groups[0].material_name, "green");
    EXPECT_FALSE(m.groups[0].material.has_value());
}

// The classic models ship with the program: by name they load from the data folder found
// beside the executable (for the tests, build/share/gltutor, the build's copy of the project's
// data/models), the very files of the project.
TEST(ObjLoader, ClassicModelsLoadByNameFromTheDataFolder) {
    ASSERT_EQ(classic_model_names(), (std::vector<std::string>{"soccerball", "al"}));
    for (const std::string& name : classic_model_names()) {
        SCOPED_TRACE(name);
        EXPECT_TRUE(is_classic_model(name));
        EXPECT_FALSE(is_builtin_model(name));
        const fs::path path = classic_model_path(name);
        EXPECT_EQ(fs::weakly_canonical(path),
                  fs::weakly_canonical(fs::path(GLTUTOR_BINARY_DIR) / "share/gltutor/models" / (name + ".obj")));
        const std::string project = std::string(GLTUTOR_MODELS_DIR) + "/" + name;
        for (const char* ext : {".obj", ".mtl"}) {
            const std::string found = path.parent_path() / (name + ext);
            ASSERT_TRUE(fs::exists(found));
            EXPECT_EQ(gt::test::slurp(found), gt::test::slurp(project + ext)) << ext;
        }
        const Mesh by_name = load_model({name, 10});
        const Mesh by_path = load_obj_model(project + ".obj");
        EXPECT_EQ(by_name.positions, by_path.positions);
        EXPECT_EQ(by_name.indices, by_path.indices);
        EXPECT_EQ(by_name.groups.size(), by_path.groups.size());
        EXPECT_TRUE(by_name.warnings.empty());
    }
    EXPECT_FALSE(is_classic_model("teapot"));
}

TEST(ObjLoader, ClassicSoccerball) {
    const Mesh m = load_obj_model(std::string(GLTUTOR_MODELS_DIR) + "/soccerball.obj");
    expect_well_formed(m, "soccerball");
    expect_unitized(m, "soccerball");
    EXPECT_TRUE(m.warnings.empty());
    ASSERT_EQ(m.groups.size(), 2u);
    EXPECT_EQ(m.groups[0].material_name, "white");
    EXPECT_EQ(m.groups[1].material_name, "black");
    ASSERT_TRUE(m.groups[0].material && m.groups[1].material);
    EXPECT_EQ(m.groups[0].material->diffuse, (Vec4{1, 1, 1, 1}));
    EXPECT_EQ(m.groups[1].material->diffuse, (Vec4{0.1f, 0.1f, 0.1f, 1}));
    EXPECT_FLOAT_EQ(m.groups[0].material->shininess, 300 * 128.0f / 1000);
    EXPECT_GT(signed_volume(m), 3.5);  // a ball of radius ~1: 4.19
}

TEST(ObjLoader, ClassicAl) {
    const Mesh m = load_obj_model(std::string(GLTUTOR_MODELS_DIR) + "/al.obj");
    expect_well_formed(m, "al");
    expect_unitized(m, "al");
    EXPECT_TRUE(m.warnings.empty());
    size_t with_material = 0;
    for (const MeshGroup& g : m.groups) with_material += g.material.has_value();
    EXPECT_GE(with_material, 30u);  // 35 materials; the file's own quirks leave one group bare
    bool face = false;
    for (const MeshGroup& g : m.groups)
        if (g.material_name == "face") {
            face = true;
            ASSERT_TRUE(g.material.has_value());
            EXPECT_GT(g.material->diffuse[0], 0.5f);  // skin
        }
    EXPECT_TRUE(face);
}

// ---- the malformed corpus ---------------------------------------------------------------------

TEST(BadObj, MissingMtlLoadsWithAWarning) {
    const Mesh m = load_obj_model(bad("missing-mtl.obj"));
    EXPECT_EQ(m.triangle_count(), 1u);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("does-not-exist.mtl: warning: "), std::string::npos)
        << m.warnings[0];
    EXPECT_EQ(m.warnings[0].find('\n'), std::string::npos);
    ASSERT_EQ(m.groups.size(), 1u);
    EXPECT_FALSE(m.groups[0].material.has_value());
}

TEST(BadObj, MalformedMtlLoadsWithAWarning) {
    const Mesh m = load_obj_model(bad("malformed-mtl.obj"));
    EXPECT_EQ(m.triangle_count(), 1u);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("malformed-mtl.mtl:4: warning: "), std::string::npos)
        << m.warnings[0];
    EXPECT_NE(m.warnings[0].find("not a finite number"), std::string::npos) << m.warnings[0];
    ASSERT_EQ(m.groups.size(), 1u);
    EXPECT_FALSE(m.groups[0].material.has_value());
}

TEST(BadObj, BinaryMtlLoadsWithAWarning) {
    write_temp("binary.mtl", std::string("newmtl a\nKd 1 1 1\n\0\0\x01\x02", 22));
    const Mesh m = load_obj_model(write_temp("binary-mtl.obj",
                                             "mtllib binary.mtl\nusemtl a\nv 0 0 0\nv 1 0 0\n"
                                             "v 0 1 0\nf 1 2 3\n"));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("binary.mtl:3: warning: NUL byte"), std::string::npos)
        << m.warnings[0];
    EXPECT_FALSE(m.groups[0].material.has_value());
}

TEST(BadObj, Empty) { expect_error(bad("empty.obj"), 0, ": empty file"); }

TEST(BadObj, NoFaces) { expect_error(bad("no-faces.obj"), 0, "no faces"); }

TEST(BadObj, IndexOutOfRange) {
    expect_error(bad("index-out-of-range.obj"), 6, "vertex index 9 out of range");
}

TEST(BadObj, NegativeIndexOutOfRange) {
    expect_error(bad("negative-index-out-of-range.obj"), 6, "vertex index -4 out of range");
}

TEST(BadObj, NanCoordinates) { expect_error(bad("nan-coords.obj"), 3, "not a finite number"); }

TEST(BadObj, InfCoordinates) { expect_error(bad("inf-coords.obj"), 4, "not a finite number"); }

TEST(BadObj, OverflowingCoordinates) {
    expect_error(write_temp("overflow.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n"), 2,
                 "not a finite number");
    // Finite as a double but not as the float the mesh stores.
    expect_error(write_temp("overflow-float.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n"), 2,
                 "not a finite number");
    // Underflow is just zero.
    EXPECT_EQ(load_error(write_temp("underflow.obj", "v 0 0 1e-999\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
              "");
}

TEST(BadObj, BinaryJunk) {
    std::string junk = "v 0 0 0\nv 1 0 0\n";
    junk += std::string("\x7f" "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0", 16);
    junk += "\nf 1 2 3\n";
    // 0x7f is a control byte too, so the line is named either way.
    expect_error(write_temp("binary-junk.obj", junk), 3, "binary data");
    expect_error(write_temp("binary-nul2.obj", std::string("v 0 0 0\nv 1 0\0 0\n", 17)), 2,
                 "NUL byte");
}

TEST(BadObj, LongLine) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n# ";
    text += std::string(2 << 20, 'x');
    text += "\nf 1 2 3\n";
    const std::string p = write_temp("long-line.obj", text);
    expect_error(p, 4, "longer than 1 MiB");
    fs::remove(p);
}

namespace {

// The CPU time this thread has used, in seconds: other processes on a busy machine do not add
// to it, as they add to the wall clock.
double thread_cpu_seconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// How much more CPU time loading `big` takes than loading `small`, each the least of `reps`
// loads taken in turn. A ratio of two sizes, not seconds: it holds on a slow machine as on a
// fast one.
double load_time_ratio(const std::string& small, const std::string& big, int reps) {
    double best_small = 1e30, best_big = 1e30;
    const auto seconds = [](const std::string& path) {
        const double t0 = thread_cpu_seconds();
        const Mesh m = load_obj_model(path);
        EXPECT_GT(m.triangle_count(), 0u);
        return thread_cpu_seconds() - t0;
    };
    for (int i = 0; i < reps; ++i) {
        best_small = std::min(best_small, seconds(small));
        best_big = std::min(best_big, seconds(big));
    }
    std::printf("[ info     ] %s: %.4f s, %s: %.4f s, ratio %.2f\n", fs::path(small).filename().c_str(),
                best_small, fs::path(big).filename().c_str(), best_big, best_big / best_small);
    return best_big / best_small;
}

// One convex polygon of n vertices on the unit circle.
std::string huge_face(int n) {
    std::string text;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    text += "f";
    for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
    return text + "\n";
}

// An n x n grid of quads without normals, so the smoothing path runs at full size.
std::string quad_grid(int n) {
    std::string text;
    text.reserve(size_t(n + 1) * size_t(n + 1) * 64);
    char buf[96];
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", i / double(n), j / double(n),
                          0.1 * std::sin(i * 0.05) * std::cos(j * 0.05));
            text += buf;
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int a = i * (n + 1) + j + 1;
            std::snprintf(buf, sizeof buf, "f %d %d %d %d\n", a, a + n + 1, a + n + 2, a + 1);
            text += buf;
        }
    return text;
}

}  // namespace

TEST(BadObj, HugeFaceLoadsInLinearTime) {
    const int n = 100000;
    const std::string big = write_temp("huge-face.obj", huge_face(n));
    const std::string small = write_temp("huge-face-eighth.obj", huge_face(n / 8));
    const Mesh m = load_obj_model(big);
    EXPECT_EQ(m.triangle_count(), size_t(n - 2));
    for (size_t i = 0; i < m.vertex_count(); ++i) ASSERT_GT(nrm(m, i).z, 0.999);
    // Eight times the corners: about eight times the work when linear (a little more, as the
    // larger data falls out of the caches), 64 times if quadratic.
    EXPECT_LT(load_time_ratio(small, big, 5), 24.0);
    fs::remove(big);
    fs::remove(small);
}

TEST(BadObj, Directory) {
    const std::string d = gt::test::temp_dir() + "/a-directory.obj";
    fs::create_directories(d);
    expect_error(d, 0, "is a directory");
}

TEST(BadObj, MissingFile) { expect_error(bad("no-such-file.obj"), 0, "no such file"); }

TEST(BadObj, OtherMalformedLines) {
    const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    expect_error(write_temp("index-zero.obj", v3 + "f 0 1 2\n"), 4, "index 0");
    expect_error(write_temp("two-vertex-face.obj", v3 + "f 1 2\n"), 4, "face has 2 vertices");
    expect_error(write_temp("bad-token.obj", v3 + "f 1 2 3/4/5/6\n"), 4,
                 "malformed face vertex '3/4/5/6'");
    expect_error(write_temp("bad-token2.obj", v3 + "f 1 2 x\n"), 4, "malformed face vertex 'x'");
    expect_error(write_temp("short-vertex.obj", "v 0 0\n"), 1, "vertex needs 3 numbers, found 2");
    expect_error(write_temp("word-vertex.obj", "v 0 zero 0\n"), 1, "'zero' is not a number");
    expect_error(write_temp("normal-range.obj", v3 + "vn 0 0 1\nf 1//1 2//2 3//1\n"), 5,
                 "normal index 2 out of range");
    expect_error(write_temp("texcoord-range.obj", v3 + "f 1/1 2/1 3/1\n"), 4,
                 "texture coordinate index 1 out of range");
    expect_error(write_temp("forward.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), 5,
                 "vertex index 4 out of range");
    expect_error(write_temp("huge-index.obj", v3 + "f 1 2 99999999999999999999\n"), 4,
                 "out of range");
    expect_error(write_temp("degenerate.obj", v3 + "f 1 1 1\nf 2 2 3\n"), 0, "no usable faces");
    // A forward reference that is defined later is fine.
    EXPECT_EQ(load_error(write_temp("forward-ok.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n")), "");
}

TEST(BadObj, LargeFileLoadsInProportionalTime) {
    // A 450 x 450 grid (~11 MB) against a 150 x 150 one, a ninth of it.
    const int n = 450;
    const std::string text = quad_grid(n);
    ASSERT_GT(text.size(), size_t(8) << 20);
    const std::string big = write_temp("large.obj", text);
    const std::string small = write_temp("large-ninth.obj", quad_grid(n / 3));
    const Mesh m = load_obj_model(big);
    EXPECT_EQ(m.triangle_count(), size_t(2 * n * n));
    EXPECT_EQ(m.vertex_count(), size_t((n + 1) * (n + 1)));  // smooth: nothing split
    expect_well_formed(m, "large");
    // Nine times the faces: about nine times the work when proportional (here 15 to 17, as the
    // larger data falls out of the caches), 81 times if quadratic.
    EXPECT_LT(load_time_ratio(small, big, 3), 40.0);
    std::printf("[ info     ] %.1f MB OBJ\n", double(text.size()) / (1 << 20));
    fs::remove(big);
    fs::remove(small);
}
