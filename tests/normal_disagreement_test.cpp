// The weightings' disagreement (what the accuracy report and the error map show for a model without
// normals of its own): against hand-computed weights, zero where every method agrees.
#include "normal_disagreement.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

TEST(WeightingDisagreement, DisagreementIsTheLargestAngleBetweenAnyTwoWeightings) {
  // Vertex 0 joins a right-angled triangle in z = 0 (normal +z, |cross| 1, Max weight 1) and a
  // 45-degree one in x = 0 (normal +x, |cross| 2, Max weight 2 / (4 * 2)). From +z the normals lean
  // towards +x by: uniform 45, area atan(2), angle atan(0.5), Max atan(0.25) degrees.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 1, 1}};
  m.indices = {0, 1, 2, 0, 3, 4};
  const std::vector<float> d = weightingDisagreementDeg(m, false);
  ASSERT_EQ(d.size(), 5u);
  const double expected = glm::degrees(std::atan(2.0) - std::atan(0.25));  // area against Max
  EXPECT_NEAR(d[0], expected, 1e-3);
  EXPECT_NEAR(d[1], 0.0, 1e-4);  // one face: every method agrees
  EXPECT_NEAR(d[4], 0.0, 1e-4);
}

TEST(WeightingDisagreement, AFlatGridHasNoDisagreementAndUnusedVerticesStayZero) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.3f, 0.7f, 0}, {5, 5, 5}};
  m.indices = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  for (float v : weightingDisagreementDeg(m, true)) EXPECT_NEAR(v, 0.0f, 1e-4f);
}

// The largest angle over every pair, not from one row to the others: here rows 1 and 2 are 30 degrees
// apart while each is within 20 of row 0.
TEST(WeightingDisagreement, TheLargestAngleIsOverEveryPair) {
  auto at = [](double deg) {
    const double r = glm::radians(deg);
    return glm::vec3(float(std::sin(r)), 0.0f, float(std::cos(r)));
  };
  const std::vector<std::vector<glm::vec3>> rows = {{at(0), at(0)}, {at(10), at(40)}, {at(-20), at(0)}};
  const std::vector<float> d = largestAngleDeg(rows, {true, false});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0], 30.0f, 1e-4f);
  EXPECT_EQ(d[1], 0.0f);                                   // unused
  EXPECT_EQ(largestAngleDeg({{at(5)}}, {true})[0], 0.0f);  // one row: nothing to disagree with
}

}  // namespace
}  // namespace lightlab
