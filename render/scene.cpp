#include "scene.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const MeshInstance& inst : instances) n += meshes[inst.mesh].triangleCount();
  return n;
}

Bounds computeWorldBounds(const Scene& scene) {
  Bounds b;
  // Two passes over the transformed points: the box, then the farthest point from its centre.
  auto forEachPoint = [&scene](auto&& f) {
    for (const MeshInstance& inst : scene.instances) {
      // glTF node matrices are affine; most are the identity, which needs no arithmetic at all.
      const glm::mat3 linear(inst.world);
      const glm::vec3 offset(inst.world[3]);
      const bool identity = inst.world == glm::mat4(1.0f);
      for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
        const glm::vec3 w = identity ? p : linear * p + offset;
        if (std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)) f(w);
      }
    }
  };
  forEachPoint([&b](const glm::vec3& p) { b.extend(p); });
  if (b.empty()) return b;
  const glm::vec3 c = b.center();
  float far2 = 0.0f;
  forEachPoint([&](const glm::vec3& p) { far2 = std::max(far2, glm::dot(p - c, p - c)); });
  b.sphereRadius = std::sqrt(far2);
  return b;
}

}  // namespace lightlab
