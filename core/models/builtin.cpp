// builtin.cpp: the built-in models, the model dispatcher and unitize().
//
// What the tessellation level means per model (the parameter table allows 1..64; each model
// clamps it to what it can draw):
//   teapot       subdivisions per Bezier patch side (1..64)
//   torus        glutSolidTorus(0.25, 0.75, n, n): sides = rings = n (3..64), freeglut's
//                vertices and normals exactly, lying in the xy plane facing the viewer
//   sphere       2n slices around y, n stacks pole to pole (n in 2..64)
//   cube         each face an n x n grid (1..64), flat per-face normals
//   cone         n slices (3..64), n stacks on the side, n/2 rings on the base cap
//   cylinder     as the cone, with a cap at each end
//   plane        a square in the xy plane facing +z (the default camera), a 4n x 4n grid so a
//                spotlight's pool shows under per-vertex lighting
//   icosahedron  subdivision level (n-1)/16, i.e. 0..3: level 0 is the plain icosahedron,
//                each level splits every face in four and pushes the new vertices out to the
//                sphere; the normals stay flat facet normals at every level (the faceted
//                counterpart of the smooth sphere)
// Every model but the torus is unitized; every normal is unit length and every triangle is
// counter-clockwise seen from outside.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "core/models/data_dir.h"
#include "core/models/mesh.h"
#include "core/models/vertex_order.h"
#include "core/models/models_internal.h"

namespace gt {
namespace {

using glm::dvec3;
using models::MeshBuilder;
constexpr double kPi = std::numbers::pi;

// freeglut's fghCircleTable: float angle steps, sin/cos taken in double and stored as float.
// A negative n walks the circle the other way.
void circle_table(int n, std::vector<float>& sint, std::vector<float>& cost) {
    const int size = std::abs(n);
    const float angle = 2 * static_cast<float>(kPi) / static_cast<float>(n == 0 ? 1 : n);
    sint.assign(static_cast<size_t>(size) + 1, 0.0f);
    cost.assign(static_cast<size_t>(size) + 1, 1.0f);
    for (int i = 1; i < size; ++i) {
        sint[static_cast<size_t>(i)] = static_cast<float>(std::sin(static_cast<double>(angle * i)));
        cost[static_cast<size_t>(i)] = static_cast<float>(std::cos(static_cast<double>(angle * i)));
    }
    sint[static_cast<size_t>(size)] = sint[0];
    cost[static_cast<size_t>(size)] = cost[0];
}

// glutSolidTorus(0.25, 0.75, n, n) as freeglut 3 builds it: vertex j*sides+i on ring j and
// side i, then one triangle strip per side, turned into triangles here.
Mesh make_torus(int tess) {
    const int sides = std::clamp(tess, 3, 64), rings = sides;
    const float inner = 0.25f, outer = 0.75f;
    std::vector<float> spsi, cpsi, sphi, cphi;
    circle_table(rings, spsi, cpsi);
    circle_table(-sides, sphi, cphi);

    Mesh m;
    m.positions.reserve(size_t(3 * sides * rings));
    m.normals.reserve(size_t(3 * sides * rings));
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < sides; ++i) {
            const size_t jj = size_t(j), ii = size_t(i);
            // The same float expressions as freeglut, so the numbers match bit for bit.
            m.positions.push_back(cpsi[jj] * (outer + cphi[ii] * inner));
            m.positions.push_back(spsi[jj] * (outer + cphi[ii] * inner));
            m.positions.push_back(sphi[ii] * inner);
            m.normals.push_back(cpsi[jj] * cphi[ii]);
            m.normals.push_back(spsi[jj] * cphi[ii]);
            m.normals.push_back(sphi[ii]);
        }
    }
    // freeglut's strip for side i: (j*sides+i, j*sides+i+ioff) for each ring j, closed by
    // repeating ring 0. Even strip triangles keep their order, odd ones swap the first two,
    // exactly as GL_TRIANGLE_STRIP does; the result is counter-clockwise from outside.
    std::vector<uint32_t> strip;
    for (int i = 0; i < sides; ++i) {
        const int ioff = i == sides - 1 ? -i : 1;
        strip.clear();
        for (int j = 0; j < rings; ++j) {
            strip.push_back(uint32_t(j * sides + i));
            strip.push_back(uint32_t(j * sides + i + ioff));
        }
        strip.push_back(uint32_t(i));
        strip.push_back(uint32_t(i + ioff));
        for (size_t k = 0; k + 2 < strip.size(); ++k) {
            if (k % 2 == 0)
                m.indices.insert(m.indices.end(), {strip[k], strip[k + 1], strip[k + 2]});
            else
                m.indices.insert(m.indices.end(), {strip[k + 1], strip[k], strip[k + 2]});
        }
    }
    MeshGroup g;
    g.index_count = uint32_t(m.indices.size());
    m.groups = {g};
    return m;
}

// A unit sphere about y. Rows run from the north pole down (theta), columns around (phi);
// the seam column is duplicated and each pole has one vertex per column, so pole triangles
// get a well-defined normal (the pole's) without degenerate slivers.
Mesh make_sphere(int tess) {
    const int stacks = std::clamp(tess, 2, 64), slices = 2 * stacks;
    MeshBuilder b;
    b.reserve(size_t((stacks + 1) * (slices + 1)), size_t(2 * stacks * slices));
    auto at = [&](int i, int j) { return uint32_t(i * (slices + 1) + j); };
    for (int i = 0; i <= stacks; ++i) {
        const double theta = kPi * i / stacks;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2 * kPi * (j % slices) / slices;
            dvec3 p(std::sin(theta) * std::sin(phi), std::cos(theta),
                    std::sin(theta) * std::cos(phi));
            if (i == 0) p = {0, 1, 0};
            if (i == stacks) p = {0, -1, 0};
            b.vertex(p, p);
        }
    }
    // d(theta) x d(phi) points outward, so (a,b,c) and (a,c,d) with a=(i,j), b=(i+1,j),
    // c=(i+1,j+1), d=(i,j+1) are counter-clockwise from outside.
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            if (i != stacks - 1) b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            if (i != 0) b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    return b.finish();
}

// A cube of half-size 1; each face is an n x n grid of its own vertices.
Mesh make_cube(int tess) {
    const int n = std::clamp(tess, 1, 64);
    // Face normal and two tangents with s x t = normal, so the grid winds outward.
    const std::array<std::array<dvec3, 3>, 6> faces{{
        {dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 1)},
        {dvec3(-1, 0, 0), dvec3(0, 0, 1), dvec3(0, 1, 0)},
        {dvec3(0, 1, 0), dvec3(0, 0, 1), dvec3(1, 0, 0)},
        {dvec3(0, -1, 0), dvec3(1, 0, 0), dvec3(0, 0, 1)},
        {dvec3(0, 0, 1), dvec3(1, 0, 0), dvec3(0, 1, 0)},
        {dvec3(0, 0, -1), dvec3(0, 1, 0), dvec3(1, 0, 0)},
    }};
    MeshBuilder b;
    b.reserve(size_t(6 * (n + 1) * (n + 1)), size_t(12 * n * n));
    for (const auto& f : faces) {
        const uint32_t base = b.vertex_count();
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                b.vertex(f[0] + (2.0 * i / n - 1) * f[1] + (2.0 * j / n - 1) * f[2], f[0]);
        auto at = [&](int i, int j) { return base + uint32_t(i * (n + 1) + j); };
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) {
                b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
            }
        }
    }
    return b.finish();
}

// A flat disc of radius 1 at height y facing +y (up) or -y, subdivided into rings.
void add_cap(MeshBuilder& b, double y, bool up, int slices, int rings) {
    const dvec3 nrm(0, up ? 1 : -1, 0);
    const uint32_t centre = b.vertex(dvec3(0, y, 0), nrm);
    const uint32_t base = b.vertex_count();
    for (int k = 1; k <= rings; ++k) {
        const double r = double(k) / rings;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2 * kPi * (j % slices) / slices;
            b.vertex(dvec3(r * std::sin(phi), y, r * std::cos(phi)), nrm);
        }
    }
    auto at = [&](int k, int j) {  // ring k >= 1
        return base + uint32_t((k - 1) * (slices + 1) + j);
    };
    // Radial step x angular step points up; a down-facing cap takes the reverse order.
    for (int j = 0; j < slices; ++j) {
        if (up)
            b.triangle(centre, at(1, j), at(1, j + 1));
        else
            b.triangle(centre, at(1, j + 1), at(1, j));
    }
    for (int k = 1; k < rings; ++k) {
        for (int j = 0; j < slices; ++j) {
            if (up) {
                b.triangle(at(k, j), at(k + 1, j), at(k + 1, j + 1));
                b.triangle(at(k, j), at(k + 1, j + 1), at(k, j + 1));
            } else {
                b.triangle(at(k, j), at(k, j + 1), at(k + 1, j + 1));
                b.triangle(at(k, j), at(k + 1, j + 1), at(k + 1, j));
            }
        }
    }
}

// A cone about y: apex (0, 1, 0), base of radius 1 at y = -1, smooth side normals. The apex
// has one vertex per slice carrying the normal of the middle of that slice, as glutSolidCone.
Mesh make_cone(int tess) {
    const int slices = std::clamp(tess, 3, 64), stacks = std::clamp(tess, 1, 64);
    const int rings = std::max(1, stacks / 2);
    MeshBuilder b;
    const double height = 2, radius = 1;
    // Side normal: radial * height + up * radius, normalized (by MeshBuilder).
    auto side_normal = [&](double phi) {
        return dvec3(height * std::sin(phi), radius, height * std::cos(phi));
    };
    const uint32_t apex = b.vertex_count();
    for (int j = 0; j < slices; ++j)
        b.vertex(dvec3(0, 1, 0), side_normal(2 * kPi * (j + 0.5) / slices));
    const uint32_t base = b.vertex_count();
    for (int i = 1; i <= stacks; ++i) {
        const double t = double(i) / stacks;  // 0 at the apex, 1 at the base
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2 * kPi * (j % slices) / slices;
            b.vertex(dvec3(t * radius * std::sin(phi), 1 - height * t, t * radius * std::cos(phi)),
                     side_normal(phi));
        }
    }
    auto at = [&](int i, int j) { return base + uint32_t((i - 1) * (slices + 1) + j); };
    for (int j = 0; j < slices; ++j) b.triangle(apex + uint32_t(j), at(1, j), at(1, j + 1));
    for (int i = 1; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    add_cap(b, -1, false, slices, rings);
    return b.finish();
}

// A cylinder about y of radius 1 from y = -1 to 1, with flat caps.
Mesh make_cylinder(int tess) {
    const int slices = std::clamp(tess, 3, 64), stacks = std::clamp(tess, 1, 64);
    const int rings = std::max(1, stacks / 2);
    MeshBuilder b;
    const uint32_t base = b.vertex_count();
    for (int i = 0; i <= stacks; ++i) {
        const double y = 1 - 2.0 * i / stacks;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2 * kPi * (j % slices) / slices;
            const dvec3 radial(std::sin(phi), 0, std::cos(phi));
            b.vertex(radial + dvec3(0, y, 0), radial);
        }
    }
    auto at = [&](int i, int j) { return base + uint32_t(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    add_cap(b, 1, true, slices, rings);
    add_cap(b, -1, false, slices, rings);
    return b.finish();
}

// A square from (-1,-1) to (1,1) in the xy plane, facing +z.
Mesh make_plane(int tess) {
    const int n = std::clamp(tess * 4, 1, 256);
    MeshBuilder b;
    b.reserve(size_t((n + 1) * (n + 1)), size_t(2 * n * n));
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            b.vertex(dvec3(2.0 * i / n - 1, 2.0 * j / n - 1, 0), dvec3(0, 0, 1));
    auto at = [&](int i, int j) { return uint32_t(i * (n + 1) + j); };
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            b.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            b.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    return b.finish();
}

// The icosahedron, optionally subdivided towards its circumscribed sphere; flat facets.
Mesh make_icosahedron(int tess) {
    const int level = std::clamp((tess - 1) / 16, 0, 3);
    const double g = std::numbers::phi;
    const std::array<dvec3, 12> v{{{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                   {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                   {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}}};
    const std::array<std::array<int, 3>, 20> f{{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10},
                                                {0, 10, 11}, {1, 5, 9}, {5, 11, 4},  {11, 10, 2},
                                                {10, 7, 6}, {7, 1, 8},  {3, 9, 4},   {3, 4, 2},
                                                {3, 2, 6},  {3, 6, 8},  {3, 8, 9},   {4, 9, 5},
                                                {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}}};
    const double radius = glm::length(v[0]);
    std::vector<std::array<dvec3, 3>> tris;
    for (const auto& t : f) tris.push_back({v[size_t(t[0])], v[size_t(t[1])], v[size_t(t[2])]});
    for (int l = 0; l < level; ++l) {
        std::vector<std::array<dvec3, 3>> next;
        next.reserve(tris.size() * 4);
        auto mid = [&](const dvec3& a, const dvec3& b) { return glm::normalize(a + b) * radius; };
        for (const auto& t : tris) {
            const dvec3 ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            next.push_back({t[0], ab, ca});
            next.push_back({ab, t[1], bc});
            next.push_back({ca, bc, t[2]});
            next.push_back({ab, bc, ca});
        }
        tris = std::move(next);
    }
    MeshBuilder b;
    b.reserve(tris.size() * 3, tris.size());
    for (auto t : tris) {
        dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
        // The solid is convex about the origin: a facet must face away from it.
        if (glm::dot(n, t[0] + t[1] + t[2]) < 0) {
            std::swap(t[1], t[2]);
            n = -n;
        }
        const uint32_t a = b.vertex(t[0], n), bb = b.vertex(t[1], n), c = b.vertex(t[2], n);
        b.triangle(a, bb, c);
    }
    return b.finish();
}

bool ends_with_obj(const std::string& s) {
    if (s.size() < 4) return false;
    std::string ext = s.substr(s.size() - 4);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj";
}

}  // namespace

const std::vector<std::string>& builtin_model_names() {
    static const std::vector<std::string> names{"teapot", "torus",    "sphere", "cube",
                                                "cone",   "cylinder", "plane",  "icosahedron"};
    return names;
}

bool is_builtin_model(const std::string& name) {
    const auto& n = builtin_model_names();
    return std::find(n.begin(), n.end(), name) != n.end();
}

bool is_own_tessellation(const std::string& name) { return is_builtin_model(name) && name != "torus"; }

const std::vector<std::string>& classic_model_names() {
    static const std::vector<std::string> names{"soccerball", "al"};
    return names;
}

bool is_classic_model(const std::string& name) {
    const auto& n = classic_model_names();
    return std::find(n.begin(), n.end(), name) != n.end();
}

std::vector<std::string> model_names() {
    std::vector<std::string> all = builtin_model_names();
    all.insert(all.end(), classic_model_names().begin(), classic_model_names().end());
    return all;
}

std::string classic_model_path(const std::string& name) {
    if (const auto dir = data_dir()) return (*dir / "models" / (name + ".obj")).string();
    std::string looked;
    for (const auto& d : data_dir_candidates()) looked += (looked.empty() ? "" : ", ") + d.string();
    if (looked.empty()) looked = "nothing: /proc/self/exe is unreadable";
    throw ModelError(name + ": gltutor's data folder with the classic models was not found "
                            "(looked for models/ in " + looked + ")");
}

Mesh make_builtin_model(const std::string& name, int tessellation) {
    Mesh m;
    if (name == "torus") return make_torus(tessellation);  // GLUT's own size, not unitized
    if (name == "teapot")
        m = models::make_teapot(tessellation);
    else if (name == "sphere")
        m = make_sphere(tessellation);
    else if (name == "cube")
        m = make_cube(tessellation);
    else if (name == "cone")
        m = make_cone(tessellation);
    else if (name == "cylinder")
        m = make_cylinder(tessellation);
    else if (name == "plane")
        m = make_plane(tessellation);
    else if (name == "icosahedron")
        m = make_icosahedron(tessellation);
    else
        throw ModelError(name + ": not a built-in model");
    unitize(m);
    return m;
}

std::string model_cache_key(const ModelChoice& m) {
    return is_builtin_model(m.name) ? m.name + "#" + std::to_string(m.tessellation) : m.name;
}

namespace {
Mesh load_model_as_made(const ModelChoice& choice, Progress* progress) {
    if (is_builtin_model(choice.name)) return make_builtin_model(choice.name, choice.tessellation);
    if (is_classic_model(choice.name)) return load_obj_model(classic_model_path(choice.name), progress);
    // A word that is neither a model's name nor an existing file is most likely a typo.
    std::error_code ec;
    if (!ends_with_obj(choice.name) && !std::filesystem::exists(choice.name, ec)) {
        std::string list;
        for (const auto& n : model_names()) list += (list.empty() ? "" : ", ") + n;
        throw ModelError(choice.name + ": unknown model (models: " + list +
                         "; or a path to a .obj file)");
    }
    return load_obj_model(choice.name, progress);
}
}  // namespace

Mesh load_model(const ModelChoice& choice, Progress* progress) {
    Mesh m = load_model_as_made(choice, progress);
    // The models gltutor tessellates itself, in the order software WebGL draws fastest; a
    // file's model is drawn as the file lists it (as the classic tutors do).
    if (is_own_tessellation(choice.name)) order_for_vertex_cache(m);
    return m;
}

void unitize(Mesh& m) {
    const size_t nv = m.vertex_count();
    if (nv == 0) return;
    // Doubles, so huge but finite coordinates cannot overflow the extent.
    dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < nv; ++i) {
        const dvec3 p(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const dvec3 centre = (lo + hi) * 0.5;
    const dvec3 half = (hi - lo) * 0.5;
    const double h = std::max({half.x, half.y, half.z});
    const double scale = h > 0 && std::isfinite(h) ? 1 / h : 1;  // a single point: just centre it
    for (size_t i = 0; i < nv; ++i) {
        for (int k = 0; k < 3; ++k) {
            float& c = m.positions[3 * i + size_t(k)];
            c = static_cast<float>((c - centre[k]) * scale);
        }
    }
}

}  // namespace gt
