// The split view's difference image: |A - B| per pixel as the largest channel difference in 1/255 steps,
// its max and mean, and the heat map's colours (black for none, each step its own, brighter with size).
#include "image_diff.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

float luminance(glm::u8vec3 c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

TEST(ImageDiff, LargestChannelPerPixelMaxAndMean) {
  // Four pixels: equal; red off by 3; blue off by 7 and green by 2 (7 counts); alpha differs only (0).
  const std::uint8_t a[] = {10, 20, 30, 255, 100, 0, 0, 255, 50, 50, 50, 255, 9, 9, 9, 255};
  const std::uint8_t b[] = {10, 20, 30, 255, 97, 0, 0, 255, 50, 52, 57, 255, 9, 9, 9, 0};
  std::vector<std::uint8_t> per;
  const DiffStats s = diffImages(a, b, 4, &per);
  EXPECT_EQ(per, (std::vector<std::uint8_t>{0, 3, 7, 0}));
  EXPECT_EQ(s.max, 7);
  EXPECT_DOUBLE_EQ(s.mean, 10.0 / 4.0);
  EXPECT_EQ(s.differing, 2u);
  EXPECT_EQ(s.pixels, 4u);
  EXPECT_EQ(heatScaleMax(s), 7);
  // Symmetric: |A - B| = |B - A|, including where B is the brighter one.
  const DiffStats t = diffImages(b, a, 4, nullptr);
  EXPECT_EQ(t.max, 7);
  EXPECT_DOUBLE_EQ(t.mean, s.mean);
}

TEST(ImageDiff, FullRangeDifference) {
  const std::uint8_t a[] = {0, 0, 0, 255}, b[] = {255, 0, 0, 255};
  EXPECT_EQ(diffImages(a, b, 1).max, 255);
}

TEST(ImageDiff, IdenticalImagesScaleToOneStep) {
  const std::uint8_t a[] = {1, 2, 3, 255};
  const DiffStats s = diffImages(a, a, 1);
  EXPECT_EQ(s.max, 0);
  EXPECT_EQ(heatScaleMax(s), 1);  // never a division by zero, and 1/255 would still show
}

TEST(HeatColor, ZeroIsBlackEveryStepDistinctAndBrighter) {
  for (int top : {1, 2, 3, 7, 16, 40}) {
    EXPECT_EQ(heatColor(0, top), glm::u8vec3(0, 0, 0)) << top;
    float last = 0.0f;
    for (int d = 1; d <= top; ++d) {
      const glm::u8vec3 c = heatColor(d, top);
      EXPECT_GT(luminance(c), last + 0.5f) << "step " << d << " of " << top;
      last = luminance(c);
    }
    EXPECT_EQ(heatColor(top, top), glm::u8vec3(255, 255, 255)) << top;
    EXPECT_EQ(heatColor(top + 1, top), glm::u8vec3(255, 255, 255));
  }
  // The smallest difference is plainly visible against black, whatever the top.
  EXPECT_GT(luminance(heatColor(1, 255)), 15.0f);
  float last = 0.0f;
  for (int d = 1; d <= 255; ++d) {
    EXPECT_GE(luminance(heatColor(d, 255)), last) << d;
    last = luminance(heatColor(d, 255));
  }
}

TEST(HeatMap, MapsEachPixelThroughTheRamp) {
  const std::vector<std::uint8_t> per = {0, 1, 2, 200};
  const std::vector<std::uint8_t> rgba = heatMap(per, 2);
  ASSERT_EQ(rgba.size(), 16u);
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::u8vec3 c = heatColor(per[i], 2);
    EXPECT_EQ(rgba[i * 4], c.r);
    EXPECT_EQ(rgba[i * 4 + 1], c.g);
    EXPECT_EQ(rgba[i * 4 + 2], c.b);
    EXPECT_EQ(rgba[i * 4 + 3], 255);
  }
  EXPECT_EQ(rgba[12], 255);  // past the top: white
}

}  // namespace
}  // namespace lightlab
