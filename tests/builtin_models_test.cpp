#include "builtin_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "error.hpp"

namespace lightlab {
namespace {

// Every triangle of a closed built-in must wind counter-clockwise seen from outside: its geometric
// normal agrees with the analytic normals of its corners (or, without normals, points away from the centre).
void expectOutwardWinding(const Mesh& m) {
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const glm::vec3 ref = m.normals.empty() ? (a + b + c) / 3.0f : m.normals[m.indices[3 * t]];
    ASSERT_GT(glm::dot(n, ref), 0.0f) << m.name << " triangle " << t;
  }
}

TEST(BuiltinModels, SphereIsClosedUnitAndOutward) {
  const Mesh m = makeUvSphere(8, 16);
  EXPECT_EQ(m.triangleCount(), 2u * 16 * 7);
  EXPECT_EQ(m.positions.size(), 7u * 16 + 2);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.positions[i]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(m.normals[i] - m.positions[i]), 0.0f, 1e-6f);
  }
  expectOutwardWinding(m);
}

TEST(BuiltinModels, TorusNormalsAreAnalytic) {
  const float R = 1.0f, r = 0.4f;
  const Mesh m = makeTorus(R, r, 24, 12);
  EXPECT_EQ(m.triangleCount(), 2u * 24 * 12);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    // The tube centre lies on the ring of radius R in the XY plane; the normal points away from it.
    const glm::vec3 p = m.positions[i];
    const glm::vec3 centre = R * glm::normalize(glm::vec3(p.x, p.y, 0.0f));
    EXPECT_NEAR(glm::length(p - centre), r, 1e-5f);
    EXPECT_LT(glm::length(glm::normalize(p - centre) - m.normals[i]), 1e-5f);
  }
  expectOutwardWinding(m);
}

TEST(BuiltinModels, EveryNameBuildsAValidScene) {
  for (const std::string& name : builtinNames()) {
    const Scene s = makeBuiltin(name);
    ASSERT_EQ(s.instances.size(), 1u) << name;
    const Mesh& m = s.meshes.at(0);
    for (std::uint32_t i : m.indices) ASSERT_LT(i, m.positions.size()) << name;
    EXPECT_FALSE(s.bounds.empty()) << name;
    if (name != "plane") expectOutwardWinding(m);
  }
  const Scene pyramid = makeBuiltin("pyramid");
  ASSERT_EQ(pyramid.images.size(), 1u);
  EXPECT_EQ(pyramid.images[0].width, 256);
  EXPECT_EQ(pyramid.meshes[0].triangleCount(), 4u);
  EXPECT_TRUE(pyramid.meshes[0].normals.empty());
}

TEST(BuiltinModels, TriangleCountSuffix) {
  const Scene s = makeBuiltin("sphere:100000");
  EXPECT_NEAR(double(s.triangleCount()), 100000.0, 2000.0);
  EXPECT_THROW(makeBuiltin("sphere:abc"), Error);
  EXPECT_THROW(makeBuiltin("sphere:999999999999"), Error);
  EXPECT_THROW(makeBuiltin("teapot"), Error);
}

// Exact normals: every built-in carries its surface's analytic normals except the seed's pyramid, which
// has none; the cube's and the plane's flat normals are exact too. A file's normals never are, whatever
// they hold, nor a built-in's once a mesh has lost them.
TEST(BuiltinModels, ExactNormalsAreTheBuiltInsAnalyticOnes) {
  for (const std::string& name : builtinNames()) {
    const Scene s = makeBuiltin(name);
    EXPECT_EQ(hasExactNormals(s), name != "pyramid") << name;
  }
  for (const char* spec : {"cube", "plane:200", "sphere:300", "torus:500", "icosphere:400:irregular",
                           "cylinder:300", "heightfield:500:regular"})
    EXPECT_TRUE(hasExactNormals(makeBuiltin(spec))) << spec;
  Scene file = makeBuiltin("cube");
  file.source = "cube.gltf";
  EXPECT_FALSE(hasExactNormals(file));
  Scene stripped = makeBuiltin("sphere");
  stripped.meshes[0].normals.clear();
  EXPECT_FALSE(hasExactNormals(stripped));
  EXPECT_FALSE(hasExactNormals(Scene{}));
}

}  // namespace
}  // namespace lightlab
