#include "scene.hpp"

#include <algorithm>
#include <cmath>

#include "quote.hpp"

namespace lightlab {

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const MeshInstance& inst : instances) n += meshes[inst.mesh].triangleCount();
  return n;
}

void rescaleTinyMeshes(Scene& scene) {
  constexpr int kTinyExponent = -100, kTargetExponent = -64;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    Mesh& mesh = scene.meshes[m];
    float largest = 0.0f;
    bool subnormal = false;
    for (const glm::vec3& p : mesh.positions)
      for (int c = 0; c < 3; ++c) {
        const float a = std::abs(p[c]);
        if (!std::isfinite(a)) continue;
        largest = std::max(largest, a);
        subnormal = subnormal || std::fpclassify(a) == FP_SUBNORMAL;
      }
    if (largest == 0.0f || largest >= std::ldexp(1.0f, kTinyExponent)) continue;
    int e = 0;
    std::frexp(largest, &e);  // largest = f 2^e, f in [0.5, 1)
    const int k = kTargetExponent + 1 - e;
    // Scaling up by a power of two is exact, subnormals included; the world matrices' entries scaled
    // down by at most 2^-87 stay normal floats (exact) unless they were below 2^-39.
    for (glm::vec3& p : mesh.positions)
      for (int c = 0; c < 3; ++c) p[c] = std::ldexp(p[c], k);
    for (MeshInstance& inst : scene.instances)
      if (inst.mesh == int(m))
        for (int col = 0; col < 3; ++col)
          for (int row = 0; row < 3; ++row) inst.world[col][row] = std::ldexp(inst.world[col][row], -k);
    if (subnormal) {
      scene.warnings.push_back("mesh " + std::to_string(m) + (mesh.name.empty() ? "" : " " + quote(mesh.name)) +
                               " has subnormal positions (below 1.2e-38, with fewer than 24 bits of "
                               "precision); drawn rescaled by 2^" + std::to_string(k) + ", exactly");
    }
  }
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
