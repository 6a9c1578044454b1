// The error map's logic: the methods' disagreement against hand-computed weights, the legend's scale,
// the percentile and the colour ramp.
#include "error_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

TEST(ErrorMap, DisagreementIsTheLargestAngleBetweenAnyTwoWeightings) {
  // Vertex 0 joins a right-angled triangle in z = 0 (normal +z, |cross| 1, Max weight 1) and a
  // 45-degree one in x = 0 (normal +x, |cross| 2, Max weight 2 / (4 * 2)). From +z the normals lean
  // towards +x by: uniform 45, area atan(2), angle atan(0.5), Max atan(0.25) degrees.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 1, 1}};
  m.indices = {0, 1, 2, 0, 3, 4};
  const std::vector<float> d = weightingDisagreement(m, false);
  ASSERT_EQ(d.size(), 5u);
  const double expected = glm::degrees(std::atan(2.0) - std::atan(0.25));  // area against Max
  EXPECT_NEAR(d[0], expected, 1e-3);
  EXPECT_NEAR(d[1], 0.0, 1e-4);  // one face: every method agrees
  EXPECT_NEAR(d[4], 0.0, 1e-4);
}

TEST(ErrorMap, AFlatGridHasNoDisagreementAndUnusedVerticesStayZero) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.3f, 0.7f, 0}, {5, 5, 5}};
  m.indices = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  for (float v : weightingDisagreement(m, true)) EXPECT_NEAR(v, 0.0f, 1e-4f);
}

TEST(ErrorMap, TheScaleIsTheNextRoundStepAndThePercentileIgnoresTheBackground) {
  EXPECT_EQ(errorMapScale(0.0f), 0.1f);
  EXPECT_EQ(errorMapScale(0.1f), 0.1f);
  EXPECT_EQ(errorMapScale(0.11f), 0.2f);
  EXPECT_EQ(errorMapScale(3.6f), 5.0f);
  EXPECT_EQ(errorMapScale(400.0f), 180.0f);
  std::vector<float> a(1000, -1.0f);                               // background
  for (int i = 0; i < 100; ++i) a[std::size_t(i)] = float(i + 1);  // 1..100 degrees on 100 pixels
  EXPECT_FLOAT_EQ(errorPercentile99(a), 99.0f);
  EXPECT_FLOAT_EQ(errorPercentile99(std::vector<float>(4, -1.0f)), 0.0f);
}

TEST(ErrorMap, TheRampRunsFromDarkBlueToRedAndClamps) {
  EXPECT_EQ(errorRamp(0.0f), glm::u8vec3(20, 30, 110));
  EXPECT_EQ(errorRamp(1.0f), glm::u8vec3(230, 50, 40));
  EXPECT_EQ(errorRamp(2.0f), errorRamp(1.0f));
  EXPECT_EQ(errorRamp(-1.0f), errorRamp(0.0f));
  EXPECT_EQ(errorRamp(0.5f), glm::u8vec3(60, 200, 110));
  const std::vector<std::uint8_t> px = colourErrorMap({-1.0f, 0.0f, 10.0f}, 5.0f);
  ASSERT_EQ(px.size(), 12u);
  EXPECT_EQ(px[0], 40);  // background grey, not the ramp's zero
  EXPECT_EQ(px[4], 20);
  EXPECT_EQ(px[8], 230);  // past the scale: the top colour
  EXPECT_STREQ(errorMapTitle(ErrorMapMeasure::FileNormals), "difference from the file's normals");
}

}  // namespace
}  // namespace lightlab
