// vertex_order.cpp: see vertex_order.h.
#include "core/models/vertex_order.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <tuple>

namespace gt {
namespace {

constexpr uint32_t kSlots = 64;           // cache entries, slot = index mod 64
constexpr int kLanes = 4;                 // vertices shaded per run
constexpr size_t kBatch = 128;            // triangles per batch, each starting with an empty cache
constexpr uint32_t kEmpty = 0xFFFFFFFFu;  // WebGL 2's primitive restart index: never a vertex
// The order the cache takes a triangle's vertices in: the last (provoking) one first.
constexpr std::array<int, 3> kTaken = {2, 0, 1};

struct Cache {
    std::array<uint32_t, kSlots> tag;
    int lanes = 0;  // of the last run, still to be filled by the next entries of the stream
    Cache() { tag.fill(kEmpty); }
    // Takes vertex v; true when that ran the shader.
    bool take(uint32_t v) {
        const bool held = tag[v % kSlots] == v;
        if (lanes > 0) {
            --lanes;
            tag[v % kSlots] = v;
            return false;
        }
        if (held) return false;
        lanes = kLanes - 1;
        tag[v % kSlots] = v;
        return true;
    }
};

// What taking triangle t would do to the cache, which is left as it is.
struct Effect {
    int runs = 0;    // shader runs it starts
    int wasted = 0;  // lanes of a run spent on a vertex already held
    int held = 0;    // of its vertices, those already held
};
Effect try_triangle(const Cache& c, const uint32_t* t) {
    Effect e;
    std::array<uint32_t, 3> taken{};
    int n = 0, lanes = c.lanes;
    for (int k : kTaken) {
        const uint32_t v = t[k];
        bool held = c.tag[v % kSlots] == v;
        for (int i = 0; i < n; ++i)
            if (taken[static_cast<size_t>(i)] % kSlots == v % kSlots) held = taken[static_cast<size_t>(i)] == v;
        if (held) ++e.held;
        if (lanes > 0) {
            --lanes;
            if (held) ++e.wasted;
        } else if (!held) {
            ++e.runs;
            lanes = kLanes - 1;
        }
        taken[static_cast<size_t>(n++)] = v;
    }
    return e;
}

}  // namespace

size_t vertex_shader_runs(const std::vector<uint32_t>& indices, size_t first, size_t count) {
    size_t runs = 0;
    const size_t triangles = count / 3;
    for (size_t b = 0; b < triangles; b += kBatch) {
        Cache c;
        for (size_t t = b; t < std::min(triangles, b + kBatch); ++t)
            for (int k : kTaken) runs += c.take(indices[first + 3 * t + static_cast<size_t>(k)]) ? 1 : 0;
    }
    return runs;
}

// Batch by batch, each batch's own triangles in a new order (which triangles share a batch does
// not change, so neither does the order of two triangles in different batches: where two
// surfaces meet at equal depth the same one is drawn first): greedily, the next triangle is,
// of the batch's not yet taken that share a vertex with the last few taken (and its first not
// yet taken), the one that starts the fewest shader runs, then wastes the fewest lanes, then
// has the most vertices held.
std::vector<uint32_t> order_for_vertex_cache(const std::vector<uint32_t>& indices, size_t first, size_t count) {
    const size_t triangles = count / 3;
    const uint32_t* tri = indices.data() + first;
    uint32_t vertices = 0;
    for (size_t i = 0; i < 3 * triangles; ++i) vertices = std::max(vertices, tri[i] + 1);
    // Each vertex's triangles.
    std::vector<uint32_t> start(size_t{vertices} + 1, 0), of(3 * triangles);
    for (size_t i = 0; i < 3 * triangles; ++i) ++start[tri[i] + 1];
    for (size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < 3 * triangles; ++i) of[fill[tri[i]]++] = static_cast<uint32_t>(i / 3);

    std::vector<uint32_t> out;
    out.reserve(3 * triangles);
    std::vector<char> done(triangles, 0);
    constexpr size_t kRecent = 12;  // the last vertices taken whose triangles are candidates
    std::vector<uint32_t> candidates;
    for (size_t batch = 0; batch < triangles; batch += kBatch) {
        const size_t end = std::min(triangles, batch + kBatch);
        Cache c;
        std::array<uint32_t, kRecent> recent{};
        size_t recent_n = 0, next = batch;
        for (size_t b = batch; b < end; ++b) {
            candidates.clear();
            for (size_t r = 0; r < std::min(recent_n, kRecent); ++r) {
                const uint32_t v = recent[(recent_n - 1 - r) % kRecent];
                for (uint32_t i = start[v]; i < start[v + 1]; ++i)
                    if (of[i] >= batch && of[i] < end && !done[of[i]]) candidates.push_back(of[i]);
            }
            while (next < end && done[next]) ++next;
            if (next < end) candidates.push_back(static_cast<uint32_t>(next));
            std::tuple<int, int, int, uint32_t> best{1 << 30, 0, 0, 0};
            for (uint32_t t : candidates) {
                const Effect e = try_triangle(c, tri + 3 * size_t{t});
                best = std::min(best, std::tuple<int, int, int, uint32_t>{e.runs, e.wasted, -e.held, t});
            }
            const uint32_t t = std::get<3>(best);
            done[t] = 1;
            for (int k : kTaken) c.take(tri[3 * size_t{t} + static_cast<size_t>(k)]);
            for (int k = 0; k < 3; ++k) {
                out.push_back(tri[3 * size_t{t} + static_cast<size_t>(k)]);
                recent[recent_n++ % kRecent] = tri[3 * size_t{t} + static_cast<size_t>(k)];
            }
        }
    }
    return out;
}

void order_for_vertex_cache(Mesh& m) {
    for (const MeshGroup& g : m.groups) {
        const std::vector<uint32_t> o = order_for_vertex_cache(m.indices, g.first_index, g.index_count);
        std::copy(o.begin(), o.end(), m.indices.begin() + static_cast<std::ptrdiff_t>(g.first_index));
    }
}

}  // namespace gt
