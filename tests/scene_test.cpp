#include "scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

TEST(Bounds, EmptyUntilExtended) {
  Bounds b;
  EXPECT_TRUE(b.empty());
  b.extend({1, 2, 3});
  b.extend({-1, 0, 3});
  EXPECT_FALSE(b.empty());
  EXPECT_EQ(b.center(), glm::vec3(0, 1, 3));
  EXPECT_FLOAT_EQ(b.radius(), 0.5f * std::sqrt(8.0f));
}

// One normal per position, or none: an empty mesh has none, and a count that does not match is none
// (the mesh smooths instead of reading past its normals).
TEST(Mesh, HasNormalsOnlyWithOnePerPosition) {
  Mesh m;
  EXPECT_FALSE(m.hasNormals());
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.indices = {0, 1, 2};
  EXPECT_FALSE(m.hasNormals());
  m.normals = {{0, 0, 1}, {0, 0, 1}};
  EXPECT_FALSE(m.hasNormals());
  m.normals.emplace_back(0, 0, 1);
  EXPECT_TRUE(m.hasNormals());
}

TEST(Bounds, WorldBoundsHoldTheTightSphere) {
  // Points of the unit sphere, the six axis points among them so the box is exactly [-1, 1]^3, placed at
  // (5, 0, 0) and scaled by 2: the tight radius is 2, where the box's half diagonal would be 2 sqrt 3.
  Scene s;
  Mesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int i = 0; i < 64; ++i) {
    const float a = 0.1f * float(i), b = 0.37f * float(i);
    m.positions.push_back({std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)});
  }
  s.meshes.push_back(m);
  glm::mat4 world(2.0f);
  world[3] = glm::vec4(5, 0, 0, 1);
  s.instances.push_back({0, world});
  const Bounds b = computeWorldBounds(s);
  EXPECT_NEAR(glm::length(b.center() - glm::vec3(5, 0, 0)), 0.0f, 1e-5f);
  EXPECT_NEAR(b.radius(), 2.0f, 1e-5f);
  // A box grown by hand knows only its corners.
  Bounds box;
  box.extend(b.min);
  box.extend(b.max);
  EXPECT_NEAR(box.radius(), 2.0f * std::sqrt(3.0f), 1e-4f);
}

}  // namespace
}  // namespace lightlab
