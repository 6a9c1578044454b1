#include "scene.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const MeshInstance& inst : instances) n += meshes[inst.mesh].triangleCount();
  return n;
}

MeshCost sceneCost(const Scene& scene) {
  MeshCost cost;
  for (const Mesh& m : scene.meshes) {
    cost.vertices += m.positions.size();
    cost.triangles += m.triangleCount();
  }
  cost.drawnTriangles = scene.triangleCount();
  return cost;
}

Bounds computeWorldBounds(const Scene& scene) {
  // In double: a node scale times a position can leave float range on the way, and the farthest
  // point's squared distance does above about 1e19 (and below 1e-19 loses all precision).
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  // Two passes over the transformed points: the box, then the farthest point from its centre.
  auto forEachPoint = [&scene](auto&& f) {
    for (const MeshInstance& inst : scene.instances) {
      // glTF node matrices are affine; most are the identity, which needs no arithmetic at all.
      const glm::dmat3 linear{glm::mat3(inst.world)};
      const glm::dvec3 offset(inst.world[3]);
      const bool identity = inst.world == glm::mat4(1.0f);
      for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
        const glm::dvec3 w = identity ? glm::dvec3(p) : linear * glm::dvec3(p) + offset;
        if (std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)) f(w);
      }
    }
  };
  forEachPoint([&](const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  });
  Bounds b;
  if (lo.x > hi.x) return b;
  // The float box; a world beyond float range (a 1e30 scale on 1e30 positions) saturates.
  const double big = std::numeric_limits<float>::max();
  b.min = glm::vec3(glm::clamp(lo, -big, big));
  b.max = glm::vec3(glm::clamp(hi, -big, big));
  const glm::dvec3 c = 0.5 * (glm::dvec3(b.min) + glm::dvec3(b.max));
  double far2 = 0.0;
  forEachPoint([&](const glm::dvec3& p) { far2 = std::max(far2, glm::dot(p - c, p - c)); });
  b.sphereRadius = float(std::min(std::sqrt(far2), big));
  return b;
}

}  // namespace lightlab
