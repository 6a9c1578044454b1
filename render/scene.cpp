#include "scene.hpp"

#include <cmath>

namespace lightlab {

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const MeshInstance& inst : instances) n += meshes[inst.mesh].triangleCount();
  return n;
}

Bounds computeWorldBounds(const Scene& scene) {
  Bounds b;
  for (const MeshInstance& inst : scene.instances) {
    for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
      const glm::vec4 w = inst.world * glm::vec4(p, 1.0f);
      if (std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)) b.extend(glm::vec3(w));
    }
  }
  return b;
}

}  // namespace lightlab
