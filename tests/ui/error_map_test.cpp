// The error map's logic: the legend's scale, the percentile and the colour ramp.
#include "error_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightlab {
namespace {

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
