#pragma once
// Finding the probed triangle from a known surface point (read back from the viewport's image) instead
// of ray-casting every triangle: a grid of each mesh's triangles in object space, built once per mesh
// and normal settings, and the ray tested against the few triangles in the point's cell.
#include <cstdint>
#include <memory>
#include <vector>

#include "probe.hpp"

namespace lightlab {

/// The triangles of one shaded mesh by grid cell; no GL, so it runs in unit tests.
class TriangleGrid {
 public:
  explicit TriangleGrid(const ShadedMesh& mesh);
  /// Triangles whose box (grown by a tolerance) holds object-space point `p`.
  void candidates(const glm::vec3& p, std::vector<std::uint32_t>& out) const;

 private:
  std::uint64_t cellKey(int x, int y, int z) const;
  glm::ivec3 cellOf(const glm::vec3& p) const;

  glm::vec3 m_min{0.0f}, m_cell{1.0f};
  int m_res = 1;
  float m_pad = 0.0f;
  std::vector<std::uint64_t> m_keys;       ///< sorted cell keys, one per (cell, triangle) pair
  std::vector<std::uint32_t> m_triangles;  ///< the triangle of each key
};

/// Locates the surface under a pixel from the point the image gave for it.
class ProbeLocator {
 public:
  /// The hit pickSurface(ray) would give, found among the triangles near `point` (world space, where
  /// the ray meets the surface). A miss (the point is off every mesh) returns hit = false.
  SurfaceHit locate(const Ray& ray, const glm::vec3& point, const Scene& scene,
                    const ShadedMeshSource& shaded);
  /// Forgets the grids (the scene or the normal settings changed).
  void reset();

 private:
  const TriangleGrid& grid(int mesh, const ShadedMesh& shaded);

  struct Entry {
    const ShadedMesh* shaded = nullptr;  // with the sizes, a guard; reset() is what the caller must call
    std::size_t vertices = 0, indices = 0;
    std::unique_ptr<TriangleGrid> grid;
  };
  std::vector<Entry> m_grids;
  std::vector<std::uint32_t> m_scratch;
};

}  // namespace lightlab
