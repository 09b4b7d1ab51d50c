// vertex_order.h: a mesh's triangles put in the order a software rasterizer's vertex cache
// shades fewest vertices in, each triangle's own vertices kept as they are (its winding and its
// provoking vertex: a flat-shaded picture does not change). Pure functions, no GL.
//
// The cache modelled is SwiftShader's, the browser's WebGL when there is no GPU (lab machines,
// VMs, remote desktops): it holds 64 shaded vertices, slot = index mod 64; a vertex it does not
// hold makes the vertex shader run for it and the next three entries of the index stream at
// once (four SIMD lanes); triangles are taken in batches of 128 that start with an empty
// cache; and with GL's last-vertex convention each triangle's last vertex is taken first. A
// mesh built row by row (the teapot) makes one shader run per two triangles in that model;
// this order makes about 0.6 as many, and the vertex shader, the fixed-function lighting
// equation, is half the cost of drawing a large mesh there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/models/mesh.h"

namespace gt {

// Each of the mesh's groups in that order. load_model does it to the models gltutor tessellates
// itself (the teapot, the sphere, ...), so that every renderer draws the same triangles in the
// same order: where two surfaces meet at equal depth, the same one is drawn first everywhere.
void order_for_vertex_cache(Mesh& m);

// indices[first, first + count) (whole triangles) in a new order, the same triangles each
// with its vertices in its own order.
std::vector<uint32_t> order_for_vertex_cache(const std::vector<uint32_t>& indices, size_t first, size_t count);

// How many times the modelled cache runs the vertex shader (four lanes each) for the triangle
// list indices[first, first + count).
size_t vertex_shader_runs(const std::vector<uint32_t>& indices, size_t first, size_t count);

}  // namespace gt
