#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "gizmo.hpp"
#include "probe.hpp"

namespace lightlab {
namespace {

// Points spread over a sphere's surface (a Fibonacci lattice), whose projections any ring around the
// model must enclose: the model lies inside its bounding sphere.
std::vector<glm::vec3> spherePoints(const glm::vec3& c, float r, int n = 2000) {
  std::vector<glm::vec3> pts;
  for (int i = 0; i < n; ++i) {
    const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(n), ring = std::sqrt(1.0f - y * y);
    const float phi = 2.399963f * float(i);
    pts.push_back(c + r * glm::vec3(ring * std::cos(phi), y, ring * std::sin(phi)));
  }
  return pts;
}

Bounds boxAround(const glm::vec3& c, float halfSide) {
  Bounds b;
  b.extend(c - glm::vec3(halfSide));
  b.extend(c + glm::vec3(halfSide));
  return b;
}

// The largest distance of the sphere's projected points from the gizmo's centre.
float farthestProjected(const GizmoLayout& g, const glm::mat4& view, const glm::mat4& proj, glm::vec2 origin,
                        glm::vec2 size, const Bounds& b) {
  float farthest = 0.0f;
  for (const glm::vec3& p : spherePoints(b.center(), b.radius())) {
    glm::vec2 px;
    if (projectToPixel(view, proj, p, size, px))
      farthest = std::max(farthest, glm::length(origin + px - g.center));
  }
  return farthest;
}

TEST(GizmoRing, LiesOutsideTheProjectedBoundsWhenTheModelFillsTheView) {
  // Framed as the editor frames (1.05 x the radius over sin of the half field of view): the sphere's
  // projection is nearly half the short side, more than a fixed fraction of the viewport would give.
  const Bounds b = boxAround(glm::vec3(0.0f), 1.0f);
  const float d = 1.05f * b.radius() / std::sin(glm::radians(22.5f));
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, d), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::vec2 origin(0.0f, 20.0f), size(920.0f, 780.0f);
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), size.x / size.y, 0.01f, 100.0f);
  const GizmoLayout g = layoutGizmo(view, proj, origin, size, b, {1.0f, 0.0f, 0.0f});
  const float farthest = farthestProjected(g, view, proj, origin, size, b);
  EXPECT_GT(farthest, 0.45f * size.y);  // the case of the issue: the sphere fills the view
  EXPECT_GE(g.radius, farthest + kSunClearance);
  EXPECT_LT(g.radius, farthest * 1.1f + kSunClearance);  // outside, not far outside
  // The sun (light from -X) sits on the ring, left of every projected point of the model.
  EXPECT_NEAR(g.handle.x, g.center.x - g.radius, 1e-3f);
}

TEST(GizmoRing, EnclosesTheEllipseOfASphereOffTheViewsAxis) {
  // A wide view with the model near its corner: perspective stretches the sphere's projection outward,
  // beyond r / sqrt(d^2 - r^2) of the projection's scale.
  const Bounds b = boxAround(glm::vec3(2.6f, 1.4f, 0.0f), 0.5f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 4), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::vec2 size(1000.0f, 600.0f);
  const glm::mat4 proj = glm::perspective(glm::radians(80.0f), size.x / size.y, 0.01f, 100.0f);
  const GizmoLayout g = layoutGizmo(view, proj, {0.0f, 0.0f}, size, b, {0.0f, -1.0f, 0.0f});
  const float farthest = farthestProjected(g, view, proj, {0.0f, 0.0f}, size, b);
  const float d = glm::length(b.center() - glm::vec3(0, 0, 4));
  const float onAxis = b.radius() / std::sqrt(d * d - b.radius() * b.radius()) * proj[1][1] * 0.5f * size.y;
  EXPECT_GT(farthest, onAxis * 1.1f);  // the off-axis stretch is real here
  EXPECT_GE(g.radius, farthest + kSunClearance - 0.5f);
  EXPECT_LE(g.radius, 0.5f * size.y);  // the sun stays on screen
  glm::vec2 c;
  EXPECT_NEAR(projectedSphereRadius(view, proj, size, b.center(), b.radius(), c), farthest, farthest * 0.01f);
}

TEST(GizmoRing, FarAwayItKeepsAUsableSizeAndInsideTheSphereTheFallback) {
  const Bounds b = boxAround(glm::vec3(0.0f), 0.01f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 50), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 1.0f, 0.01f, 100.0f);
  EXPECT_NEAR(layoutGizmo(view, proj, {0, 0}, {800, 800}, b, {1, 0, 0}).radius, 0.12f * 800.0f, 1e-3f);
  const glm::mat4 inside = glm::lookAt(glm::vec3(0, 0, 0.001f), glm::vec3(0), glm::vec3(0, 1, 0));
  glm::vec2 c;
  EXPECT_EQ(projectedSphereRadius(inside, proj, {800, 800}, b.center(), b.radius(), c), 0.0f);
  const GizmoLayout g = layoutGizmo(inside, proj, {0, 0}, {800, 800}, b, {1, 0, 0});
  EXPECT_NEAR(g.radius, 0.35f * 800.0f, 1e-3f);
  EXPECT_TRUE(std::isfinite(g.handle.x) && std::isfinite(g.handle.y));
}

}  // namespace
}  // namespace lightlab
