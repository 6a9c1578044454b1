#include "arcball.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(Arcball, PointsInsideTheDiscLieOnTheNearHemisphere) {
  const glm::vec3 c = arcballPoint({0.0f, 0.0f});
  EXPECT_NEAR(c.z, 1.0f, 1e-6f);
  const glm::vec3 p = arcballPoint({0.6f, 0.0f});
  EXPECT_NEAR(p.x, 0.6f, 1e-6f);
  EXPECT_NEAR(p.z, 0.8f, 1e-6f);
  const glm::vec3 back = arcballPoint({0.6f, 0.0f}, -1.0f);
  EXPECT_NEAR(back.z, -0.8f, 1e-6f);
}

TEST(Arcball, PastTheRimItContinuesOverTheFarSideToThePole) {
  const glm::vec3 rimIn = arcballPoint({0.9999f, 0.0f}), rimOut = arcballPoint({1.0001f, 0.0f});
  EXPECT_LT(glm::length(rimIn - rimOut), 0.03f);  // continuous at the rim
  const glm::vec3 mid = arcballPoint({0.0f, 1.5f});
  EXPECT_NEAR(mid.y, std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(mid.z, -std::sqrt(0.5f), 1e-5f);
  const glm::vec3 pole = arcballPoint({-2.0f, 0.0f});
  EXPECT_NEAR(pole.z, -1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(arcballPoint({50.0f, -3.0f})), 1.0f, 1e-5f);
}

TEST(Arcball, EveryPointIsUnitAndFinite) {
  for (float x = -3.0f; x <= 3.0f; x += 0.05f)
    for (float y = -3.0f; y <= 3.0f; y += 0.05f) {
      const glm::vec3 p = arcballPoint({x, y});
      ASSERT_TRUE(finite(p));
      ASSERT_NEAR(glm::length(p), 1.0f, 1e-5f);
    }
  EXPECT_TRUE(finite(arcballPoint({NAN, 0.0f})));
}

TEST(Arcball, RotationBetweenHandlesEqualAndOppositeVectors) {
  const glm::vec3 a(0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(glm::length(rotationBetween(a, a) * a - a), 0.0f, 1e-6f);
  for (const glm::vec3& v : {glm::vec3(0, 0, -1), glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0)}) {
    const glm::vec3 from = -v;
    const glm::vec3 r = rotationBetween(from, v) * from;
    EXPECT_TRUE(finite(r));
    EXPECT_NEAR(glm::length(r - v), 0.0f, 1e-5f);
  }
  const glm::vec3 b = glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f));
  EXPECT_NEAR(glm::length(rotationBetween(a, b) * a - b), 0.0f, 1e-5f);
}

TEST(Arcball, DragStartsWithoutAJumpAndFollowsTheMouse) {
  ArcballDrag drag;
  const glm::vec3 start = arcballPoint({0.3f, 0.2f});
  drag.begin({0.3f, 0.2f}, start, 1.0f);
  EXPECT_NEAR(glm::length(drag.update({0.3f, 0.2f}) - start), 0.0f, 1e-6f);
  // Grabbing the point under the mouse: the point stays under the mouse.
  const glm::vec3 p = drag.update({-0.4f, 0.5f});
  EXPECT_NEAR(p.x, -0.4f, 1e-3f);
  EXPECT_NEAR(p.y, 0.5f, 1e-3f);
  EXPECT_GT(p.z, 0.0f);
}

TEST(Arcball, DragThroughThePolesStaysFiniteAndSmooth) {
  ArcballDrag drag;
  drag.begin({0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 1.0f);
  glm::vec3 prev = drag.update({0.0f, 0.0f});
  for (float y = 0.0f; y <= 2.5f; y += 0.01f) {
    const glm::vec3 d = drag.update({0.0f, y});
    ASSERT_TRUE(finite(d));
    ASSERT_NEAR(glm::length(d), 1.0f, 1e-5f);
    ASSERT_LT(glm::length(d - prev), 0.25f) << "jump at y=" << y;
    prev = d;
  }
  EXPECT_NEAR(prev.z, -1.0f, 1e-4f);  // the far pole, reached past the rim
}

TEST(AzimuthElevation, RoundTripsAndKeepsAzimuthAtThePoles) {
  for (float az = -170.0f; az <= 170.0f; az += 20.0f)
    for (float el = -80.0f; el <= 80.0f; el += 20.0f) {
      const glm::vec3 d = fromAzimuthElevation({az, el});
      EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
      const AzimuthElevation back = toAzimuthElevation(d);
      EXPECT_NEAR(back.azimuthDeg, az, 1e-3f);
      EXPECT_NEAR(back.elevationDeg, el, 1e-3f);
    }
  // The seed's light travels left to right: it comes from -X.
  EXPECT_NEAR(toAzimuthElevation({1.0f, 0.0f, 0.0f}).azimuthDeg, -90.0f, 1e-4f);
  // Straight down: light from above, azimuth undefined and kept.
  const AzimuthElevation down = toAzimuthElevation({0.0f, -1.0f, 0.0f}, 33.0f);
  EXPECT_NEAR(down.elevationDeg, 90.0f, 1e-4f);
  EXPECT_EQ(down.azimuthDeg, 33.0f);
  EXPECT_TRUE(finite(fromAzimuthElevation({33.0f, 90.0f})));
}

TEST(Snap, RoundsToFifteenDegreeSteps) {
  const glm::vec3 d = snapDirection(fromAzimuthElevation({37.0f, 23.0f}), 15.0f);
  const AzimuthElevation a = toAzimuthElevation(d);
  EXPECT_NEAR(a.azimuthDeg, 30.0f, 1e-3f);
  EXPECT_NEAR(a.elevationDeg, 30.0f, 1e-3f);
  const glm::vec3 pole = snapDirection({0.01f, -1.0f, 0.0f}, 15.0f);
  EXPECT_TRUE(finite(pole));
  EXPECT_NEAR(pole.y, -1.0f, 1e-4f);
}

TEST(Direction, ZeroAndNonFiniteAreRefused) {
  glm::vec3 out(7.0f);
  EXPECT_FALSE(normalizedDirection({0.0f, 0.0f, 0.0f}, out));
  EXPECT_FALSE(normalizedDirection({NAN, 1.0f, 0.0f}, out));
  EXPECT_FALSE(normalizedDirection({INFINITY, 1.0f, 0.0f}, out));
  EXPECT_EQ(out, glm::vec3(7.0f));
  ASSERT_TRUE(normalizedDirection({0.0f, 3.0f, 4.0f}, out));
  EXPECT_NEAR(out.z, 0.8f, 1e-6f);
  ASSERT_TRUE(normalizedDirection({1e-30f, 0.0f, 0.0f}, out));  // tiny but valid
  EXPECT_NEAR(out.x, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace lightlab
