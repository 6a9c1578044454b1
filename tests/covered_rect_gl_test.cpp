// coveredRect: the pixels the relight pass shades, from the scene box's projected corners. Checked
// against boxes whose projection is known by construction.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer_gpu.hpp"

namespace lightlab::detail {
namespace {

Bounds box(glm::vec3 lo, glm::vec3 hi) {
  Bounds b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

// An orthographic map of x, y in [-1, 1] onto the whole 200 x 100 target; z in front of the eye.
const glm::dmat4 kOrtho = glm::ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
const glm::ivec4 kViewport(0, 0, 200, 100);

TEST(CoveredRect, ABoxProjectsToItsPixelsAndAPixelMore) {
  // x in [-0.5, 0.5] -> pixels 50..150; y in [0, 0.5] -> rows 50..75.
  const glm::ivec4 r = coveredRect(box({-0.5f, 0.0f, -1.0f}, {0.5f, 0.5f, 1.0f}), kOrtho, kViewport, 200, 100);
  EXPECT_EQ(r, glm::ivec4(49, 49, 102, 27));
}

TEST(CoveredRect, ClampedToTheTarget) {
  const glm::ivec4 r = coveredRect(box({-3.0f, -3.0f, 0.0f}, {0.0f, 3.0f, 0.0f}), kOrtho, kViewport, 200, 100);
  EXPECT_EQ(r, glm::ivec4(0, 0, 101, 100));
  // Entirely off to the right: nothing to shade.
  const glm::ivec4 off = coveredRect(box({2.0f, 0.0f, 0.0f}, {3.0f, 1.0f, 0.0f}), kOrtho, kViewport, 200, 100);
  EXPECT_EQ(off.z, 0);
}

TEST(CoveredRect, AViewportLargerThanTheTargetPlacesTheBoxInIt) {
  // A tile: the picture's viewport is 400 x 200 starting at (-100, -50) of this 200 x 100 target.
  const glm::ivec4 r = coveredRect(box({-0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}), kOrtho,
                                   glm::ivec4(-100, -50, 400, 200), 200, 100);
  EXPECT_EQ(r, glm::ivec4(0, 0, 200, 100));  // 0..200 x 0..100 grown by a pixel, then clamped
}

TEST(CoveredRect, ABoxAroundTheEyeCoversEverything) {
  const glm::dmat4 persp = glm::perspective(glm::radians(45.0), 2.0, 0.1, 100.0);
  // The eye is at the origin looking down -Z; this box holds it.
  const glm::ivec4 r = coveredRect(box({-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}), persp, kViewport, 200, 100);
  EXPECT_EQ(r, glm::ivec4(0, 0, 200, 100));
}

TEST(CoveredRect, AnEmptySceneCoversNothing) {
  EXPECT_EQ(coveredRect(Bounds{}, kOrtho, kViewport, 200, 100), glm::ivec4(0));
}

}  // namespace
}  // namespace lightlab::detail
