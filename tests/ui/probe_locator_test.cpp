// The probe's triangle found from the image's surface point (ui/probe_locator.*) must be the one a full
// ray cast finds, with the same numbers.
#include "probe_locator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "builtin_models.hpp"
#include "normals.hpp"
#include "scene_source.hpp"

namespace lightlab {
namespace {

struct Shaded {
  explicit Shaded(const Scene& scene, const NormalSettings& settings) {
    for (const Mesh& m : scene.meshes) meshes.push_back(buildShadedMesh(m, settings));
  }
  ShadedMeshSource source() const {
    return [this](int mesh) -> const ShadedMesh& { return meshes.at(std::size_t(mesh)); };
  }
  std::vector<ShadedMesh> meshes;
};

// Rays from around the scene toward points near its centre, many of them grazing.
void expectSameHitsAsTheFullCast(const Scene& scene, const NormalSettings& normals, int rays) {
  const Shaded shaded(scene, normals);
  ProbeLocator locator;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const glm::vec3 c = scene.bounds.center();
  const float r = glm::length(scene.bounds.max - scene.bounds.min);
  int hits = 0;
  for (int k = 0; k < rays; ++k) {
    const glm::vec3 eye = c + glm::normalize(glm::vec3(u(rng), u(rng), u(rng))) * (2.0f * r);
    const glm::vec3 aim = c + glm::vec3(u(rng), u(rng), u(rng)) * (0.4f * r);
    const Ray ray{eye, glm::normalize(aim - eye)};
    const SurfaceHit full = pickSurface(ray, scene, shaded.source());
    if (!full.hit) continue;
    ++hits;
    // The point as the image gives it: a little off the exact hit (depth and float targets round).
    const glm::vec3 point = full.position + ray.direction * (1e-5f * r);
    const SurfaceHit near = locator.locate(ray, point, scene, shaded.source());
    ASSERT_TRUE(near.hit) << "ray " << k;
    EXPECT_EQ(near.instance, full.instance) << "ray " << k;
    EXPECT_EQ(near.triangle, full.triangle) << "ray " << k;
    EXPECT_EQ(near.barycentric, full.barycentric) << "ray " << k;
    EXPECT_EQ(near.distance, full.distance) << "ray " << k;
    EXPECT_EQ(near.backFace, full.backFace) << "ray " << k;
  }
  EXPECT_GT(hits, rays / 4);
}

TEST(ProbeLocator, FindsTheFullCastsTriangleOnASphere) {
  expectSameHitsAsTheFullCast(loadScene("builtin:sphere:20000"), NormalSettings{}, 400);
}

TEST(ProbeLocator, FindsTheFullCastsTriangleOnATorusWithFaceNormals) {
  NormalSettings face;
  face.mode = NormalMode::Face;  // split vertices: the grid is of the shaded streams, not the mesh
  expectSameHitsAsTheFullCast(loadScene("builtin:torus"), face, 400);
}

TEST(ProbeLocator, FindsTheFullCastsTriangleAcrossInstances) {
  Scene scene = loadScene("builtin:cube");
  // A second, scaled and mirrored instance beside the first.
  glm::mat4 world(1.0f);
  world[0][0] = -2.0f;
  world[3] = glm::vec4(3.0f, 0.5f, 0.0f, 1.0f);
  scene.instances.push_back({scene.instances[0].mesh, world});
  scene.bounds = computeWorldBounds(scene);
  expectSameHitsAsTheFullCast(scene, NormalSettings{}, 400);
}

TEST(ProbeLocator, APointOffTheSurfaceIsAMiss) {
  const Scene scene = loadScene("builtin:sphere:2000");
  const Shaded shaded(scene, NormalSettings{});
  ProbeLocator locator;
  const Ray ray{glm::vec3(0.0f, 0.0f, 5.0f), glm::vec3(0.0f, 0.0f, -1.0f)};
  // On the ray but at the sphere's centre, far from any triangle.
  EXPECT_FALSE(locator.locate(ray, glm::vec3(0.0f), scene, shaded.source()).hit);
}

}  // namespace
}  // namespace lightlab
