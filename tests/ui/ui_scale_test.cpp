#include "ui_scale.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

TEST(UiScale, StepsUpAndDownTheTableAndStopsAtItsEnds) {
  EXPECT_FLOAT_EQ(stepUiScale(1.0f, 1), 1.125f);
  EXPECT_FLOAT_EQ(stepUiScale(1.0f, -1), 0.875f);
  EXPECT_FLOAT_EQ(stepUiScale(1.25f, 1), 1.5f);
  EXPECT_FLOAT_EQ(stepUiScale(3.0f, 1), 3.0f);
  EXPECT_FLOAT_EQ(stepUiScale(0.5f, -1), 0.5f);
  EXPECT_FLOAT_EQ(stepUiScale(2.5f, 0), 1.0f);  // Ctrl+0: back to the monitor's own scale
  // Up then down returns where it was, from every step.
  for (float s : kUiScaleSteps) {
    const float up = stepUiScale(s, 1);
    if (up != s) {
      EXPECT_FLOAT_EQ(stepUiScale(up, -1), s);
    }
  }
  // A factor between steps (an edited file) moves to the next step in the asked direction.
  EXPECT_FLOAT_EQ(stepUiScale(1.3f, 1), 1.5f);
  EXPECT_FLOAT_EQ(stepUiScale(1.3f, -1), 1.25f);
  EXPECT_FLOAT_EQ(stepUiScale(1.2f, 1), 1.25f);
}

TEST(UiScale, FontPixelsFollowTheMonitorAndTheUser) {
  EXPECT_FLOAT_EQ(uiFontPixels(1.0f, 1.0f), 13.0f);  // ImGui's font at its own size: sharp
  EXPECT_FLOAT_EQ(uiFontPixels(2.0f, 1.0f), 26.0f);  // a HiDPI monitor
  EXPECT_FLOAT_EQ(uiFontPixels(1.0f, 1.5f), 20.0f);  // 19.5 rounded: whole pixels
  EXPECT_FLOAT_EQ(uiFontPixels(1.25f, 1.5f), 24.0f);
  EXPECT_FLOAT_EQ(uiFontPixels(0.0f, 1.0f), 13.0f);  // a monitor that reports nothing
  EXPECT_FLOAT_EQ(uiFontPixels(1.0f, 0.01f), 8.0f);
  EXPECT_FLOAT_EQ(uiFontPixels(50.0f, 3.0f), 96.0f);
}

TEST(UiScale, KeptBetweenRunsAndABadFileIsScaleOne) {
  const fs::path dir = fs::temp_directory_path() / ("lightlab_ui_scale_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "ui.json";
  EXPECT_FLOAT_EQ(loadUiScale(file), 1.0f);  // missing
  ASSERT_TRUE(saveUiScale(file, 1.75f));
  EXPECT_FLOAT_EQ(loadUiScale(file), 1.75f);
  for (const char* bad :
       {"{\"uiScale\": 40}", "{\"uiScale\": \"big\"}", "[1.5]", "not json", "{\"uiScale\": -1}"}) {
    std::ofstream(file) << bad;
    EXPECT_FLOAT_EQ(loadUiScale(file), 1.0f) << bad;
  }
  EXPECT_FALSE(saveUiScale(dir / "missing" / "ui.json", 1.5f));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lightlab
