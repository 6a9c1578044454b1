#pragma once
// The "hard" variant of a mesh used by the normals tests, the render tests and the benchmarks, as in
// the performance anchors: 5% extra zero-area triangles (repeated indices and collinear triples, as
// T-junction crack fillers make) and 8 slivers of aspect ratio ~1e6.
#include <glm/glm.hpp>

#include "scene.hpp"

namespace lightlab::test {

/// `base` (with normals) plus the degenerate and sliver triangles; the originals keep their indices.
inline Mesh makeHardMesh(const Mesh& base) {
  Mesh m = base;
  const std::size_t triangles = base.triangleCount();
  for (std::size_t k = 0; k < triangles / 20; ++k) {
    const std::size_t f = (k * 7919) % triangles;
    const std::uint32_t a = base.indices[3 * f], b = base.indices[3 * f + 1];
    if (k % 2 == 0) {
      m.indices.insert(m.indices.end(), {a, a, b});
    } else {
      const auto mid = static_cast<std::uint32_t>(m.positions.size());
      m.positions.push_back(0.5f * (base.positions[a] + base.positions[b]));
      m.normals.push_back(base.normals[a]);
      m.indices.insert(m.indices.end(), {a, mid, b});
    }
  }
  for (int s = 0; s < 8; ++s) {
    const std::size_t f = (std::size_t(s) * 104729 + 17) % triangles;
    const std::uint32_t a = base.indices[3 * f], b = base.indices[3 * f + 1];
    const glm::vec3 pa = base.positions[a], pb = base.positions[b];
    const glm::vec3 off = glm::normalize(glm::cross(pb - pa, base.normals[a])) * glm::length(pb - pa) * 1e-6f;
    const auto apex = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back(0.5f * (pa + pb) + off);
    m.normals.push_back(base.normals[a]);
    m.indices.insert(m.indices.end(), {a, b, apex});
  }
  return m;
}

}  // namespace lightlab::test
