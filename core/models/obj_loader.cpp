// obj_loader.cpp: Wavefront OBJ and MTL loading with tinyobjloader, behind a strict pre-scan.
//
// tinyobjloader reads numbers and indices leniently: "nan" or "abc" become 0, index 0 or an
// out-of-range index is stored as is, and it never says on which line. So the whole file is
// first checked here, line by line in linear time (binary bytes, over-long lines, numbers,
// index ranges, face sizes), and only a file that passes is handed to tinyobjloader's callback
// parser, whose vertices and faces are then turned into a Mesh:
//   * polygons are fan-triangulated (linear in the number of corners, so a face with tens of
//     thousands of vertices costs no more than as many triangles);
//   * faces without normals get smoothed vertex normals: faces sharing an edge are smoothed
//     together unless their normals differ by the crease angle (90 degrees, as the classic GLM
//     reader used) or more, where the vertex is split, so a cube gets 24 vertices with facet
//     normals while an octahedron stays smooth;
//   * triangles are grouped by material; a face with no usemtl in effect takes the material
//     its group ("g" or the old "group" keyword) was last given, the GLM reader's rule that the
//     classic al.obj relies on (its usemtl lines all come at the end of the file).
// Every error is one line, "FILE:LINE: problem" (or "FILE: problem" when no line applies). A
// missing or malformed MTL file is only a warning: the model loads with groups that carry no
// material of their own.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <numbers>
#include <optional>
#include <streambuf>
#include <string_view>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/jobs/progress.h"
#include "core/models/mesh.h"
#include "core/models/obj_check.h"

namespace gt {
namespace {

namespace fs = std::filesystem;
using namespace obj_check;

constexpr double kCreaseDegrees = 90;
constexpr size_t kMaxMaterialWarnings = 8;

// A read-only istream over a buffer, to hand text to tinyobjloader without a copy.
struct ViewBuf : std::streambuf {
    explicit ViewBuf(std::string_view s) {
        char* p = const_cast<char*>(s.data());  // never written: the get area only
        setg(p, p, p + s.size());
    }
};

// The same, handed out a chunk at a time so that the bytes read so far are the progress of
// tinyobjloader's parse; a cancel request ends the stream early (the caller then checks).
class CountedBuf : public std::streambuf {
  public:
    static constexpr size_t kChunk = 1 << 20;
    CountedBuf(std::string_view s, ProgressSpan span) : text_(s), span_(span) {}

  protected:
    int_type underflow() override {
        if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
        if (next_ >= text_.size()) return traits_type::eof();
        span_.report(double(next_) / double(text_.size()));
        if (span_.progress() && span_.progress()->cancelled()) return traits_type::eof();
        char* p = const_cast<char*>(text_.data()) + next_;  // never written: the get area only
        const size_t n = std::min(kChunk, text_.size() - next_);
        setg(p, p, p + n);
        next_ += n;
        return traits_type::to_int_type(*p);
    }

  private:
    std::string_view text_;
    ProgressSpan span_;
    size_t next_ = 0;
};

// Reports and checks every 2^16 steps of a loop of `total`.
struct LoopTicks {
    ProgressSpan span;
    size_t total;
    void operator()(size_t i) const {
        if ((i & 0xffff) == 0) span.step(total ? double(i) / double(total) : 1.0);
    }
};

float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }

// Loads each mtllib file tinyobjloader asks for, relative to the OBJ's directory.
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(fs::path dir, std::map<std::string, Material>& materials,
              std::vector<std::string>& warnings)
        : dir_(std::move(dir)), materials_(materials), warnings_(warnings) {}

    bool any_failed() const { return failed_; }

    bool operator()(const std::string& mat_id, std::vector<tinyobj::material_t>* mats,
                    std::map<std::string, int>* mat_map, std::string* warn,
                    std::string* err) override {
        // An empty name (doubled spaces on the mtllib line) is nothing to load, not a failure.
        if (Tokens{mat_id}.remainder().empty()) return false;
        const fs::path p = fs::path(mat_id).is_absolute() ? fs::path(mat_id) : dir_ / mat_id;
        const std::string shown = printable(p.string(), 200);
        auto warn_user = [&](size_t line, const std::string& what) {
            warnings_.push_back(where(shown, line) + ": warning: " + what);
            failed_ = true;
            return false;
        };
        std::string problem;
        std::optional<std::string> text = read_text(p.string(), kMaxMtlBytes, problem);
        if (!text) return warn_user(0, problem + "; using the panel's material");
        if (auto bad = check_bytes(*text))
            return warn_user(bad->line, bad->what + "; materials ignored");
        std::vector<std::pair<std::string, unsigned>> defs;
        if (auto bad = scan_mtl(*text, defs))
            return warn_user(bad->line, bad->what + "; materials ignored");

        ViewBuf buf(*text);
        std::istream in(&buf);
        const size_t first = mats->size();
        tinyobj::LoadMtl(mat_map, mats, &in, warn, err);
        const size_t added = mats->size() - first;
        for (size_t i = 0; i < added; ++i) {
            const tinyobj::material_t& tm = (*mats)[first + i];
            // Pair by order with the pre-scan, which trimmed the names the way usemtl is read.
            const bool paired = added == defs.size();
            const std::string name =
                paired ? defs[i].first : std::string(Tokens{tm.name}.remainder());
            const unsigned keys = paired ? defs[i].second : (kKa | kKd | kKs | kKe | kNs);
            if (name.empty() || materials_.count(name)) continue;  // first definition wins
            Material m;  // GL's defaults for whatever the MTL leaves out
            for (int k = 0; k < 3; ++k) {
                if (keys & kKa) m.ambient[k] = tm.ambient[k];
                if (keys & kKd) m.diffuse[k] = tm.diffuse[k];
                if (keys & kKs) m.specular[k] = tm.specular[k];
                if (keys & kKe) m.emission[k] = tm.emission[k];
            }
            // GL takes a lit vertex's alpha from the diffuse colour.
            m.diffuse[3] = clamp01(tm.dissolve);
            // Wavefront's Ns runs 0..1000, GL_SHININESS 0..128.
            if (keys & kNs) m.shininess = std::clamp(tm.shininess * 128.0f / 1000.0f, 0.0f, 128.0f);
            materials_.emplace(name, m);
        }
        return added > 0;
    }

private:
    fs::path dir_;
    std::map<std::string, Material>& materials_;
    std::vector<std::string>& warnings_;
    bool failed_ = false;
};

// ---- tinyobjloader pass -----------------------------------------------------------------------

struct Collected {
    const ObjScan* scan = nullptr;
    std::vector<float> v, vn;
    std::vector<uint32_t> corner_v;  // 0-based position index per corner
    std::vector<int32_t> corner_n;   // 0-based normal index, or -1
    size_t face = 0;
    bool mismatch = false;
};

void on_vertex(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
               tinyobj::real_t) {
    auto& c = *static_cast<Collected*>(user);
    c.v.insert(c.v.end(), {x, y, z});
}

void on_normal(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z) {
    auto& c = *static_cast<Collected*>(user);
    c.vn.insert(c.vn.end(), {x, y, z});
}

void on_face(void* user, tinyobj::index_t* idx, int n) {
    auto& c = *static_cast<Collected*>(user);
    if (c.mismatch || c.face >= c.scan->face_corners.size()) {
        c.mismatch = true;
        return;
    }
    // tinyobjloader reads a trailing "# comment" as more corners; the pre-scan knows how many
    // corners the face really has.
    const uint32_t expected = c.scan->face_corners[c.face++];
    if (n < 0 || uint32_t(n) < expected) {
        c.mismatch = true;
        return;
    }
    const long long nv = static_cast<long long>(c.v.size() / 3);
    const long long nn = static_cast<long long>(c.vn.size() / 3);
    for (uint32_t k = 0; k < expected; ++k) {
        // Raw OBJ indices: positive from 1, negative relative to what is defined so far.
        const long long vi =
            idx[k].vertex_index > 0 ? idx[k].vertex_index - 1 : nv + idx[k].vertex_index;
        long long ni = -1;
        if (idx[k].normal_index > 0) ni = idx[k].normal_index - 1;
        if (idx[k].normal_index < 0) ni = nn + idx[k].normal_index;
        if (vi < 0 || ni < -1) c.mismatch = true;
        c.corner_v.push_back(static_cast<uint32_t>(std::max(vi, 0LL)));
        c.corner_n.push_back(static_cast<int32_t>(std::max(ni, -1LL)));
    }
}

// ---- building the mesh ------------------------------------------------------------------------

glm::dvec3 position(const Collected& c, uint32_t i) {
    return {c.v[3 * size_t(i)], c.v[3 * size_t(i) + 1], c.v[3 * size_t(i) + 2]};
}

Mesh build(const std::string& file, const ObjScan& scan, const Collected& c,
           const std::map<std::string, Material>& materials, const ProgressSpan& span) {
    // Shares of the build's time, as measured on a 4-million-triangle grid.
    const LoopTicks facet_ticks{span.sub(0.0, 0.27), scan.face_corners.size()};
    const LoopTicks smooth_ticks{span.sub(0.27, 0.9), c.v.size() / 3};
    const LoopTicks fan_ticks{span.sub(0.9, 1.0), scan.face_corners.size()};
    const size_t nf = scan.face_corners.size();
    const size_t nv = c.v.size() / 3;
    const size_t ncorners = c.corner_v.size();
    std::vector<size_t> face_start(nf + 1, 0);
    for (size_t f = 0; f < nf; ++f) face_start[f + 1] = face_start[f] + scan.face_corners[f];

    // Newell's normal: area-weighted and robust for any planar-ish polygon.
    std::vector<glm::dvec3> facet(nf);
    std::vector<uint8_t> needs_normals(nf, 0);
    for (size_t f = 0; f < nf; ++f) {
        facet_ticks(f);
        glm::dvec3 n(0);
        const size_t b = face_start[f], e = face_start[f + 1];
        for (size_t k = b; k < e; ++k) {
            const glm::dvec3 p = position(c, c.corner_v[k]);
            const glm::dvec3 q = position(c, c.corner_v[k + 1 < e ? k + 1 : b]);
            n += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x),
                            (p.x - q.x) * (p.y + q.y));
        }
        facet[f] = n;
        for (size_t k = b; k < e; ++k) {
            const int32_t ni = c.corner_n[k];
            if (ni < 0) {
                needs_normals[f] = 1;
                break;
            }
            const float* q = &c.vn[3 * size_t(ni)];
            if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] == 0) {  // a zero normal is no normal
                needs_normals[f] = 1;
                break;
            }
        }
    }

    Mesh m;
    std::vector<uint32_t> corner_vertex(ncorners, 0);
    auto add_vertex = [&](uint32_t p, glm::dvec3 n) {
        const double len = glm::length(n);
        n = len > 0 && std::isfinite(len) ? n / len : glm::dvec3(0, 0, 1);
        m.positions.insert(m.positions.end(),
                           {c.v[3 * size_t(p)], c.v[3 * size_t(p) + 1], c.v[3 * size_t(p) + 2]});
        m.normals.insert(m.normals.end(), {float(n.x), float(n.y), float(n.z)});
        return uint32_t(m.normals.size() / 3 - 1);
    };

    // Corners with their own normals: one vertex per distinct (position, normal) pair.
    {
        std::unordered_map<uint64_t, uint32_t> seen;
        for (size_t f = 0; f < nf; ++f) {
            if (needs_normals[f]) continue;
            for (size_t k = face_start[f]; k < face_start[f + 1]; ++k) {
                const uint64_t key = (uint64_t(c.corner_v[k]) << 32) | uint32_t(c.corner_n[k]);
                auto [it, fresh] = seen.try_emplace(key, 0);
                if (fresh) {
                    const float* q = &c.vn[3 * size_t(c.corner_n[k])];
                    it->second = add_vertex(c.corner_v[k], glm::dvec3(q[0], q[1], q[2]));
                }
                corner_vertex[k] = it->second;
            }
        }
    }

    // Corners without: around each position, faces that share an edge are smoothed together
    // when their facet normals differ by less than the crease angle (union-find over those
    // edges); each resulting fan gets one vertex with the area-weighted mean of its faces'
    // normals, so a crease edge splits the vertex and a smooth fan shares it. Incident corners
    // come from a counting sort by position and each position's edges are sorted locally, so
    // the cost is O(corners log valence) even for a vertex shared by thousands of faces.
    {
        const LoopTicks sort_ticks{span.sub(0.27, 0.27), nf};  // checks only: a cancel is seen here too
        std::vector<uint32_t> start(nv + 1, 0);
        for (size_t f = 0; f < nf; ++f) {
            sort_ticks(f);
            if (needs_normals[f])
                for (size_t k = face_start[f]; k < face_start[f + 1]; ++k)
                    ++start[c.corner_v[k] + 1];
        }
        for (size_t i = 0; i < nv; ++i) start[i + 1] += start[i];
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        std::vector<std::pair<uint32_t, uint32_t>> incident(start[nv]);  // (corner, face)
        for (size_t f = 0; f < nf; ++f) {
            sort_ticks(f);
            if (needs_normals[f])
                for (size_t k = face_start[f]; k < face_start[f + 1]; ++k)
                    incident[fill[c.corner_v[k]]++] = {uint32_t(k), uint32_t(f)};
        }

        // Normals closer than this (plus a hair for rounding) are smooth: exactly 90 degrees,
        // a cube's edge, is a crease.
        const double cos_crease = std::cos(kCreaseDegrees * std::numbers::pi / 180) + 1e-5;
        std::vector<glm::dvec3> unit(nf);
        for (size_t f = 0; f < nf; ++f) {
            sort_ticks(f);
            const double len = glm::length(facet[f]);
            unit[f] = len > 0 ? facet[f] / len : glm::dvec3(0);
        }
        std::vector<std::pair<uint32_t, uint32_t>> edges;  // (other end, local corner)
        std::vector<uint32_t> parent, fan_vertex;
        std::vector<glm::dvec3> fan_sum;
        auto find = [&](uint32_t x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        for (uint32_t p = 0; p < nv; ++p) {
            smooth_ticks(p);
            const uint32_t b = start[p], d = start[p + 1] - b;
            if (d == 0) continue;
            edges.clear();
            parent.resize(d);
            for (uint32_t i = 0; i < d; ++i) {
                parent[i] = i;
                const auto [k, f] = incident[b + i];
                const size_t fb = face_start[f], fe = face_start[f + 1];
                const size_t prev = k == fb ? fe - 1 : k - 1, next = k + 1 == fe ? fb : k + 1;
                edges.emplace_back(c.corner_v[prev], i);
                edges.emplace_back(c.corner_v[next], i);
            }
            std::sort(edges.begin(), edges.end());
            for (size_t e = 0; e < edges.size();) {
                size_t e2 = e + 1;
                while (e2 < edges.size() && edges[e2].first == edges[e].first) ++e2;
                // Corners meeting along the edge (p, q): a manifold edge has two.
                for (size_t x = e + 1; x < e2; ++x) {
                    const uint32_t i = edges[e].second, j = edges[x].second;
                    const double dot =
                        glm::dot(unit[incident[b + i].second], unit[incident[b + j].second]);
                    if (dot > cos_crease) parent[find(i)] = find(j);
                }
                e = e2;
            }
            fan_sum.assign(d, glm::dvec3(0));
            fan_vertex.assign(d, UINT32_MAX);
            for (uint32_t i = 0; i < d; ++i) fan_sum[find(i)] += facet[incident[b + i].second];
            for (uint32_t i = 0; i < d; ++i) {
                const uint32_t r = find(i);
                if (fan_vertex[r] == UINT32_MAX) {
                    // Opposite faces can cancel out; this face's own normal is then the answer,
                    // and a degenerate face's corner gets (0, 0, 1) from add_vertex.
                    const glm::dvec3& sum = fan_sum[r];
                    fan_vertex[r] =
                        add_vertex(p, glm::length(sum) > 0 ? sum : facet[incident[b + i].second]);
                }
                corner_vertex[incident[b + i].first] = fan_vertex[r];
            }
        }
    }

    // Fan triangulation, bucketed by material in order of first use.
    const size_t nmat = scan.material_names.size();
    std::vector<uint32_t> tri_count(nmat + 1, 0);
    auto usable = [&](size_t k0, size_t k1, size_t k2) {
        return c.corner_v[k0] != c.corner_v[k1] && c.corner_v[k1] != c.corner_v[k2] &&
               c.corner_v[k2] != c.corner_v[k0];
    };
    std::vector<int64_t> first_use(nmat + 1, -1);
    for (size_t f = 0; f < nf; ++f) {
        const size_t key = size_t(scan.face_material[f] + 1);
        const size_t b = face_start[f];
        for (size_t k = b + 1; k + 1 < face_start[f + 1]; ++k)
            if (usable(b, k, k + 1)) ++tri_count[key];
        if (first_use[key] < 0 && tri_count[key] > 0) first_use[key] = int64_t(f);
    }
    std::vector<size_t> order;
    for (size_t key = 0; key <= nmat; ++key)
        if (tri_count[key] > 0) order.push_back(key);
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return first_use[a] < first_use[b]; });

    std::vector<uint32_t> offset(nmat + 1, 0);
    uint32_t total = 0;
    for (size_t key : order) {
        MeshGroup g;
        g.first_index = 3 * total;
        g.index_count = 3 * tri_count[key];
        if (key > 0) {
            g.material_name = scan.material_names[key - 1];
            if (auto it = materials.find(g.material_name); it != materials.end())
                g.material = it->second;
        }
        m.groups.push_back(g);
        offset[key] = 3 * total;
        total += tri_count[key];
    }
    if (total == 0)
        fail(file, 0, "no usable faces (all " + std::to_string(nf) + " faces are degenerate)");
    m.indices.resize(3 * size_t(total));
    for (size_t f = 0; f < nf; ++f) {
        fan_ticks(f);
        const size_t key = size_t(scan.face_material[f] + 1);
        const size_t b = face_start[f];
        for (size_t k = b + 1; k + 1 < face_start[f + 1]; ++k) {
            if (!usable(b, k, k + 1)) continue;
            uint32_t* out = &m.indices[offset[key]];
            out[0] = corner_vertex[b];
            out[1] = corner_vertex[k];
            out[2] = corner_vertex[k + 1];
            offset[key] += 3;
        }
    }
    return m;
}

}  // namespace

Mesh load_obj_model(const std::string& path, Progress* progress) {
    // The phases' shares of the time, as measured on a 4-million-triangle grid.
    const ProgressSpan reading(progress, 0.0, 0.13), checking(progress, 0.13, 0.33),
        parsing(progress, 0.33, 0.58), building(progress, 0.58, 0.99);
    reading.step(0);
    const std::string file = printable(path, 300);
    std::string problem;
    std::optional<std::string> text = read_text(path, kMaxObjBytes, problem, reading);
    if (!text) {
        if (problem == "is a directory, not a file") problem = "is a directory, not an OBJ file";
        fail(file, 0, problem);
    }
    if (text->empty()) fail(file, 0, "empty file");
    checking.step(0);
    if (auto bad = check_bytes(*text)) fail(file, bad->line, bad->what);
    checking.step(0.15);

    const ObjScan scan = scan_obj(file, *text, checking.sub(0.15, 1));
    parsing.step(0);
    if (scan.face_corners.empty())
        fail(file, 0, "no faces (" + std::to_string(scan.counts[0]) + " vertices, 0 faces)");

    Mesh mesh;
    std::map<std::string, Material> materials;
    MtlReader reader(fs::path(path).parent_path(), materials, mesh.warnings);

    Collected c;
    c.scan = &scan;
    c.v.reserve(3 * scan.counts[0]);
    c.vn.reserve(3 * scan.counts[2]);
    c.corner_v.reserve(scan.corner_total);
    c.corner_n.reserve(scan.corner_total);
    tinyobj::callback_t cb;
    cb.vertex_cb = on_vertex;
    cb.normal_cb = on_normal;
    cb.index_cb = on_face;
    CountedBuf buf(*text, parsing);
    std::istream in(&buf);
    std::string warn, err;
    tinyobj::LoadObjWithCallback(in, cb, &c, &reader, &warn, &err);
    parsing.step(1);  // a cancel request ended the stream early: it stops here
    // The pre-scan and tinyobjloader must have seen the same file.
    if (c.mismatch || c.face != scan.face_corners.size() || c.v.size() != 3 * scan.counts[0] ||
        c.vn.size() != 3 * scan.counts[2])
        fail(file, 0,
             "could not be read consistently (an OBJ construct this loader does not support)");
    for (size_t k = 0; k < c.corner_v.size(); ++k)
        if (c.corner_v[k] >= scan.counts[0] ||
            (c.corner_n[k] >= 0 && size_t(c.corner_n[k]) >= scan.counts[2]))
            fail(file, 0, "could not be read consistently (index out of range after parsing)");

    Mesh built = build(file, scan, c, materials, building);
    building.step(1);
    built.warnings = std::move(mesh.warnings);

    // Names used but defined nowhere; when an MTL file failed its own warning says it all.
    if (!reader.any_failed()) {
        size_t missing = 0;
        for (size_t i = 0; i < scan.material_names.size(); ++i) {
            if (materials.count(scan.material_names[i])) continue;
            if (++missing <= kMaxMaterialWarnings)
                built.warnings.push_back(
                    where(file, scan.material_first_line[i]) + ": warning: material '" +
                    printable(scan.material_names[i]) +
                    "' is not defined in any MTL file; using the panel's material");
        }
        if (missing > kMaxMaterialWarnings)
            built.warnings.push_back(
                file + ": warning: " + std::to_string(missing - kMaxMaterialWarnings) +
                " more undefined materials");
    }
    unitize(built);
    return built;
}

}  // namespace gt
