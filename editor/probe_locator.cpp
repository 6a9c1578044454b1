#include "probe_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab {

namespace {

// About this many triangles a cell on a surface; the grid's side grows with the square root of the
// count, as a surface's cells do.
constexpr float kTrianglesPerCell = 4.0f;
constexpr int kMaxResolution = 1024;

}  // namespace

TriangleGrid::TriangleGrid(const ShadedMesh& mesh) {
  const std::size_t tris = mesh.indices.size() / 3;
  Bounds box;
  for (const Vertex& v : mesh.vertices) box.extend(v.m_pos);
  if (box.empty() || tris == 0) return;
  const glm::vec3 size = box.max - box.min;
  const float extent = std::max({size.x, size.y, size.z});
  m_res = std::clamp(int(std::sqrt(float(tris) / kTrianglesPerCell)), 1, kMaxResolution);
  // The point comes from a depth buffer or a float target: a triangle's box is grown by far more than
  // that error, relative to the mesh, so the triangle under the point is always in the point's cell.
  m_pad = std::max(extent * 1e-4f, std::numeric_limits<float>::min());
  m_min = box.min - glm::vec3(m_pad);
  m_cell = glm::max((size + glm::vec3(2.0f * m_pad)) / float(m_res), glm::vec3(m_pad));
  std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs;
  pairs.reserve(tris * 2);
  for (std::size_t t = 0; t < tris; ++t) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    bool valid = true;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.indices[3 * t + k];
      if (i >= mesh.vertices.size()) {
        valid = false;
        break;
      }
      lo = glm::min(lo, mesh.vertices[i].m_pos);
      hi = glm::max(hi, mesh.vertices[i].m_pos);
    }
    if (!valid || !std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z)) continue;
    const glm::ivec3 a = cellOf(lo - glm::vec3(m_pad)), b = cellOf(hi + glm::vec3(m_pad));
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) pairs.emplace_back(cellKey(x, y, z), std::uint32_t(t));
  }
  std::sort(pairs.begin(), pairs.end());
  m_keys.reserve(pairs.size());
  m_triangles.reserve(pairs.size());
  for (const auto& [key, t] : pairs) {
    m_keys.push_back(key);
    m_triangles.push_back(t);
  }
}

glm::ivec3 TriangleGrid::cellOf(const glm::vec3& p) const {
  const glm::vec3 c = (p - m_min) / m_cell;
  const auto axis = [this](float v) { return std::clamp(int(std::floor(v)), 0, m_res - 1); };
  return {axis(c.x), axis(c.y), axis(c.z)};
}

std::uint64_t TriangleGrid::cellKey(int x, int y, int z) const {
  return (std::uint64_t(z) * std::uint64_t(m_res) + std::uint64_t(y)) * std::uint64_t(m_res) +
         std::uint64_t(x);
}

void TriangleGrid::candidates(const glm::vec3& p, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (!std::isfinite(p.x + p.y + p.z)) return;
  const glm::ivec3 c = cellOf(p);
  const std::uint64_t key = cellKey(c.x, c.y, c.z);
  const auto range = std::equal_range(m_keys.begin(), m_keys.end(), key);
  for (auto it = range.first; it != range.second; ++it)
    out.push_back(m_triangles[std::size_t(it - m_keys.begin())]);
}

void ProbeLocator::reset() {
  m_grids.clear();
}

const TriangleGrid& ProbeLocator::grid(int mesh, const ShadedMesh& shaded) {
  if (m_grids.size() <= std::size_t(mesh)) m_grids.resize(std::size_t(mesh) + 1);
  Entry& e = m_grids[std::size_t(mesh)];
  if (!e.grid || e.shaded != &shaded || e.vertices != shaded.vertices.size() ||
      e.indices != shaded.indices.size()) {
    e.grid = std::make_unique<TriangleGrid>(shaded);
    e.shaded = &shaded;
    e.vertices = shaded.vertices.size();
    e.indices = shaded.indices.size();
  }
  return *e.grid;
}

// The ray test is pickSurface's own (probe.cpp), over the point's cell instead of every triangle, so the
// hit's numbers are the ones a full cast gives.
SurfaceHit ProbeLocator::locate(const Ray& ray, const glm::vec3& point, const Scene& scene,
                                const ShadedMeshSource& shaded) {
  SurfaceHit best;
  float bestT = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    Ray local;
    glm::mat4 toObject;
    if (!instanceRay(scene, i, ray, local, toObject)) continue;
    const MeshInstance& inst = scene.instances[i];
    const glm::vec3 p = glm::vec3(toObject * glm::vec4(point, 1.0f));
    if (!std::isfinite(p.x + p.y + p.z)) continue;
    const ShadedMesh& sm = shaded(inst.mesh);
    grid(inst.mesh, sm).candidates(p, m_scratch);
    if (m_scratch.empty()) continue;
    const InstanceSides sides = instanceSides(scene, inst);
    // Candidates come in index order, so a tie keeps the triangle a full cast keeps.
    for (const std::uint32_t t : m_scratch) hitTriangle(sm, t, local, ray, sides, int(i), bestT, best);
  }
  return best;
}

}  // namespace lightlab
