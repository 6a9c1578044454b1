#include "accuracy_panel.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

TEST(AccuracyPanel, ErrorCellsSayMeanThenMaxOrThatThereIsNoReference) {
  ErrorStat e;
  EXPECT_EQ(formatAccuracyError(e, "deg"), "no reference");
  e.measured = true;
  e.mean = 0.0625;
  e.max = 0.569;
  EXPECT_EQ(formatAccuracyError(e, "deg"), "0.062 / 0.569 deg");
  e.mean = 22.815;
  e.max = 69.0;
  EXPECT_EQ(formatAccuracyError(e, "/255"), "22.82 / 69 /255");
}

TEST(AccuracyPanel, CostsAreInMillisecondsWithSensibleDigits) {
  EXPECT_EQ(formatMs(152.4), "152 ms");
  EXPECT_EQ(formatMs(12.1974), "12.2 ms");
  EXPECT_EQ(formatMs(6.4249), "6.42 ms");
  EXPECT_EQ(formatMs(0.0604), "0.060 ms");
  EXPECT_EQ(formatMs(1.44e-5), "< 0.001 ms");
  EXPECT_EQ(formatMs(-1.0), "?");
}

TEST(AccuracyPanel, TheHighlightFollowsTheLiveSettings) {
  Settings s;
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::Weighting, "uniform", s));
  s.normals.weighting = Weighting::Angle;
  EXPECT_FALSE(isCurrentChoice(AccuracyOption::Weighting, "uniform", s));
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::Weighting, "angle", s));
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::Weld, "off", s));
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::Shading, "fragment", s));
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::Msaa, "0", s));
  s.output.msaa = 1;  // 1 sample is no MSAA
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::Msaa, "0", s));
  s.output.msaa = 4;
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::Msaa, "4", s));
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::NormalMatrix, "inverse-transpose", s));
  s.normalMatrix = NormalMatrixMode::World;
  EXPECT_TRUE(isCurrentChoice(AccuracyOption::NormalMatrix, "world", s));
}

}  // namespace
}  // namespace lightlab
