#pragma once
// Private to lightlab_render (render/normals*): the kernels that sum each triangle's weighted
// contribution into its corners' vertices (four triangles at a time in SSE lanes where they can) and
// turn the sums into unit normals.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "internal.hpp"
#include "normal_settings.hpp"

namespace lightlab::normals_detail {

/// A contribution to a vertex owned by another thread, applied after the face pass.
struct Spill {
  std::uint32_t v;
  glm::vec4 c;
};

/// Sums are (x, y, z, magnitude) so one 16-byte add per corner does both.
struct Accumulator {
  glm::vec4* sum;
  std::uint32_t lo = 0, hi = 0;  // the vertex range this thread owns
  std::vector<Spill>* spill = nullptr;
  std::uint32_t loadLimit = 0;  // corners below this index can be read as 16 bytes (vertexCount - 1)
  bool unfaithful = false;      // a contribution (area or Max) was dropped: it does not fit a float
};

/// Sums the contributions of triangles [f0, f1) into acc.sum; see pickAccumulate.
using AccumulateFn = void (*)(const glm::vec3*, const std::uint32_t*, const std::uint32_t*, std::size_t,
                              std::size_t, Accumulator&);

/// The kernel for one weighting: remap sums over welded groups (remap[v] is v's representative),
/// split sends corners outside [acc.lo, acc.hi) to acc.spill instead of adding them.
AccumulateFn pickAccumulate(Weighting w, bool remap, bool split);

/// out[v] = finalizeNormal(acc[remap[v]]) for v in [lo, hi). Four vertices at a time: when all four
/// take finalizeNormal's first branch the same operations run in four lanes (identical results);
/// otherwise those four go through finalizeNormal itself. Writes nothing outside [lo, hi). Appends
/// to fellBack each vertex that got kFallbackNormal for want of a usable sum.
/// Instantiated for kRemap true and false.
template <bool kRemap>
void finalizeRange(const glm::vec4* acc, const std::uint32_t* remap, glm::vec3* out, std::uint32_t lo,
                   std::uint32_t hi, std::vector<std::uint32_t>& fellBack);

}  // namespace lightlab::normals_detail
