#include "probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "gizmo.hpp"

namespace lightlab {
namespace {

// A unit quad in the XY plane facing +Z, and the streams the renderer would draw for it.
struct QuadScene {
  Scene scene;
  ShadedMesh shaded;
  QuadScene() {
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
};

TEST(Probe, PixelRayAndProjectionAgree) {
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 1.5f, 0.1f, 100.0f);
  const glm::vec2 size(600, 400);
  glm::vec2 px;
  ASSERT_TRUE(projectToPixel(view, proj, {0.5f, 0.25f, 0.0f}, size, px));
  const Ray r = pixelRay(view, proj, px, size);
  // The ray passes through the projected point.
  const float t = -r.origin.z / r.direction.z;
  const glm::vec3 p = r.origin + t * r.direction;
  EXPECT_NEAR(p.x, 0.5f, 1e-3f);
  EXPECT_NEAR(p.y, 0.25f, 1e-3f);
  EXPECT_FALSE(projectToPixel(view, proj, {0.0f, 0.0f, 10.0f}, size, px));  // behind the eye
}

TEST(Probe, PicksTheQuadAndSplitsTheColourByTheSeedsEquation) {
  QuadScene q;
  const Ray ray{{0.2f, 0.3f, 5.0f}, {0.0f, 0.0f, -1.0f}};
  const SurfaceHit hit = pickSurface(ray, q.scene, q.source());
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.distance, 5.0f, 1e-5f);
  EXPECT_NEAR(hit.position.x, 0.2f, 1e-5f);

  Settings s;
  s.light.direction = glm::normalize(glm::vec3(1.0f, 0.0f, -1.0f));  // 45° onto the quad
  s.light.ambientIntensity = 0.2f;
  s.light.diffuseIntensity = 0.8f;
  s.light.color = {1.0f, 0.5f, 0.25f};
  const ProbeSample p = probeSurface(hit, q.scene, q.shaded, s);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.angleDeg, 45.0f, 1e-3f);
  EXPECT_NEAR(p.cosTheta, std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(p.ambient.g, 0.5f * 0.2f, 1e-6f);
  EXPECT_NEAR(p.diffuse.r, 0.8f * std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(p.result.r, std::min(1.0f, 0.2f + 0.8f * std::sqrt(0.5f)), 1e-5f);
}

TEST(Probe, MissesAndBackFacesOfSingleSidedMeshes) {
  QuadScene q;
  EXPECT_FALSE(pickSurface({{3.0f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}}, q.scene, q.source()).hit);
  // From behind: culled by the renderer, so not picked.
  EXPECT_FALSE(pickSurface({{0.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 1.0f}}, q.scene, q.source()).hit);
  q.scene.materials.push_back(Material{});
  q.scene.materials[0].doubleSided = true;
  q.scene.meshes[0].material = 0;
  const SurfaceHit back = pickSurface({{0.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 1.0f}}, q.scene, q.source());
  ASSERT_TRUE(back.hit);
  EXPECT_TRUE(back.backFace);
  Settings s;
  s.light.direction = {0.0f, 0.0f, 1.0f};  // lights the back side head-on
  const ProbeSample p = probeSurface(back, q.scene, q.shaded, s);
  EXPECT_NEAR(p.normal.z, -1.0f, 1e-6f);
  EXPECT_NEAR(p.cosTheta, 1.0f, 1e-6f);
}

TEST(Probe, NormalMatrixModesDifferUnderNonUniformScale) {
  const glm::mat4 world = glm::scale(glm::mat4(1.0f), glm::vec3(4.0f, 1.0f, 1.0f));
  const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
  const glm::vec3 it = glm::normalize(probeNormalMatrix(world, NormalMatrixMode::InverseTranspose) * n);
  const glm::vec3 w = glm::normalize(probeNormalMatrix(world, NormalMatrixMode::World) * n);
  // The surface x + y = c becomes x/4 + y = c: its true normal is (1/4, 1, 0) normalized.
  EXPECT_NEAR(glm::dot(it, glm::normalize(glm::vec3(0.25f, 1.0f, 0.0f))), 1.0f, 1e-5f);
  EXPECT_LT(glm::dot(w, it), 0.8f);
}

TEST(Gizmo, HandleSitsOnTheSphereWhereTheLightComesFrom) {
  QuadScene q;
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 6), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f);
  // Light travelling to -X comes from +X: the handle is right of the centre.
  const GizmoLayout g = layoutGizmo(view, proj, {0, 0}, {800, 800}, q.scene.bounds, {-1.0f, 0.0f, 0.0f});
  EXPECT_NEAR(g.center.x, 400.0f, 0.5f);
  EXPECT_NEAR(g.handle.x - g.center.x, g.radius, 1e-3f);
  EXPECT_NEAR(g.handle.y, g.center.y, 1e-3f);

  LightGizmo gizmo;
  ASSERT_TRUE(gizmo.overHandle(g, g.handle + glm::vec2(3.0f, -2.0f)));
  gizmo.begin(g, g.handle, {-1.0f, 0.0f, 0.0f}, true);
  // No jump at the press, then dragging the sun up moves the light above: it travels downward.
  EXPECT_NEAR(glm::length(gizmo.drag(g.handle, false) - glm::vec3(-1.0f, 0.0f, 0.0f)), 0.0f, 1e-4f);
  const glm::vec3 up = gizmo.drag(g.handle + glm::vec2(-0.3f * g.radius, -0.5f * g.radius), false);
  EXPECT_LT(up.y, -0.3f);
  const glm::vec3 snapped = gizmo.drag(g.handle + glm::vec2(-0.3f * g.radius, -0.5f * g.radius), true);
  const AzimuthElevation a = toAzimuthElevation(snapped);
  EXPECT_NEAR(std::fmod(std::abs(a.elevationDeg) + 1e-3f, 15.0f), 0.0f, 1e-2f);
}

}  // namespace
}  // namespace lightlab
