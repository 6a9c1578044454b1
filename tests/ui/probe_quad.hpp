#pragma once
// The probe tests' scene: a unit quad in the XY plane facing +Z (normal (0, 0, 1)), and the shaded
// streams the renderer would draw for it.
#include "probe.hpp"

namespace lightlab::test {

struct ProbeQuad {
  Scene scene;
  ShadedMesh shaded;
  ProbeQuad() {
    Mesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.indices = {0, 1, 2, 0, 2, 3};
    scene.meshes.push_back(m);
    scene.instances.push_back({0, glm::mat4(1.0f)});
    for (const glm::vec3& p : m.positions) shaded.vertices.push_back({p, {0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}});
    shaded.indices = m.indices;
    scene.bounds = computeWorldBounds(scene);
  }
  ShadedMeshSource source() const {
    return [this](int) -> const ShadedMesh& { return shaded; };
  }
  /// The surface under (x, y), seen from z = 5 looking down -Z.
  SurfaceHit hitAt(float x, float y) const {
    return pickSurface({{x, y, 5.0f}, {0.0f, 0.0f, -1.0f}}, scene, source());
  }
  ProbeSample probe(const SurfaceHit& h, const Settings& s) const {
    return probeSurface(h, scene, shaded, s);
  }
};

}  // namespace lightlab::test
