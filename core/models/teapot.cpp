// teapot.cpp: Newell's teapot, tessellated from its 32 bicubic Bezier patches.
//
// Normals come from the patch derivatives (dP/dv x dP/du, which points outward for this data
// set: the file's rows run against the usual orientation). Where a patch edge collapses to a
// point (the lid knob's top, the bottom's centre) that cross product vanishes, so the normal is
// taken a tiny step inside the patch instead. The file is z up; GLUT's teapot is y up with the
// spout along +x, so (x, y, z) becomes (x, z, -y), a proper rotation that keeps the winding.
#include <algorithm>
#include <array>
#include <iterator>

#include "core/models/models_internal.h"

namespace gt::models {
namespace {

struct Patch {
    float p[16][3];  // 4 rows (u) of 4 control points (v), z up
};

constexpr Patch kTeapotPatches[] = {
#include "core/models/teapot_data.inc"
};
static_assert(std::size(kTeapotPatches) == 32, "Newell's teapot has 32 patches");

// Bernstein cubic basis and its derivative at t.
void bernstein(double t, double b[4], double d[4]) {
    const double s = 1 - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

struct Sample {
    glm::dvec3 p, du, dv;
};

// Evaluates a patch whose control points are already in GL's y-up frame.
Sample evaluate(const std::array<glm::dvec3, 16>& cp, double u, double v) {
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    Sample s{glm::dvec3(0), glm::dvec3(0), glm::dvec3(0)};
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            const glm::dvec3& q = cp[4 * r + c];
            s.p += bu[r] * bv[c] * q;
            s.du += du[r] * bv[c] * q;
            s.dv += bu[r] * dv[c] * q;
        }
    }
    return s;
}

// The outward normal at (u, v), where the patch sampled as s; not normalized, and zero only if
// no nearby sample helps either.
glm::dvec3 outward_normal(const std::array<glm::dvec3, 16>& cp, const Sample& s, double u,
                          double v) {
    auto good = [](const Sample& q, const glm::dvec3& n) {
        // Relative test: a collapsed edge gives a cross product tiny next to its factors.
        const double scale = glm::dot(q.du, q.du) + glm::dot(q.dv, q.dv);
        return glm::dot(n, n) > 1e-18 * scale * scale && scale > 0;
    };
    glm::dvec3 n = glm::cross(s.dv, s.du);
    if (good(s, n)) return n;
    // Step towards the patch interior: along u, along v, then both, a little further each time.
    const double su = u < 0.5 ? 1 : -1, sv = v < 0.5 ? 1 : -1;
    for (double eps : {1e-4, 1e-3, 1e-2}) {
        const std::array<std::array<double, 2>, 3> steps{{{su * eps, 0}, {0, sv * eps},
                                                          {su * eps, sv * eps}}};
        for (const auto& st : steps) {
            const Sample t = evaluate(cp, u + st[0], v + st[1]);
            n = glm::cross(t.dv, t.du);
            if (good(t, n)) return n;
        }
    }
    return glm::dvec3(0);
}

}  // namespace

Mesh make_teapot(int per_patch) {
    const int n = std::clamp(per_patch, 1, 64);
    const int side = n + 1;
    MeshBuilder b;
    b.reserve(std::size(kTeapotPatches) * side * side, std::size(kTeapotPatches) * 2 * n * n);

    std::vector<glm::dvec3> grid(static_cast<size_t>(side * side));
    for (const Patch& patch : kTeapotPatches) {
        std::array<glm::dvec3, 16> cp;
        for (int k = 0; k < 16; ++k) cp[k] = {patch.p[k][0], patch.p[k][2], -patch.p[k][1]};

        const uint32_t base = b.vertex_count();
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; j <= n; ++j) {
                const double u = double(i) / n, v = double(j) / n;
                const Sample sample = evaluate(cp, u, v);
                const glm::dvec3 p = sample.p;
                glm::dvec3 nrm = outward_normal(cp, sample, u, v);
                if (glm::dot(nrm, nrm) == 0) nrm = p - glm::dvec3(0, 1.5, 0); // never for this data
                grid[static_cast<size_t>(i * side + j)] = p;
                b.vertex(p, nrm);
            }
        }
        // Corners a=(i,j), b=(i+1,j), c=(i+1,j+1), d=(i,j+1): with dv x du outward, (a,d,c)
        // and (a,c,b) are counter-clockwise from outside. Triangles on a collapsed edge have no
        // area and are dropped.
        auto add = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
            const glm::dvec3& p0 = grid[static_cast<size_t>(i0 * side + j0)];
            const glm::dvec3& p1 = grid[static_cast<size_t>(i1 * side + j1)];
            const glm::dvec3& p2 = grid[static_cast<size_t>(i2 * side + j2)];
            const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
            if (glm::dot(c, c) < 1e-24) return;
            b.triangle(base + uint32_t(i0 * side + j0), base + uint32_t(i1 * side + j1),
                       base + uint32_t(i2 * side + j2));
        };
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) {
                add(i, j, i, j + 1, i + 1, j + 1);
                add(i, j, i + 1, j + 1, i + 1, j);
            }
        }
    }
    return b.finish();
}

}  // namespace gt::models
