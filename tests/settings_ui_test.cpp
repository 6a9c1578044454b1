// The schema's UI domains, which the editor's sliders, combos and keys read (setting_controls.hpp):
// every soft range lies inside what validation accepts, steps fit their ranges, listed choices are
// accepted values, each control fits its row's type, and no two controls share a label.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "error.hpp"
#include "settings.hpp"
#include "settings_schema.hpp"

namespace lightlab {
namespace {

bool isSlider(const SettingField& f) {
  return f.ui.label && f.ui.max > f.ui.min;
}

// `v` set into the row of `base`, through its accessor; whether validation accepts the result.
bool accepts(const SettingField& f, double v) {
  Settings s;
  if (const auto* r = std::get_if<FieldRef<float>>(&f.value)) (*r)(s) = float(v);
  if (const auto* r = std::get_if<FieldRef<int>>(&f.value)) (*r)(s) = int(v);
  try {
    validateSettings(s, "ui");
  } catch (const Error&) {
    return false;
  }
  return true;
}

TEST(SettingsUi, EverySoftRangeLiesWithinWhatValidationAccepts) {
  int sliders = 0;
  for (const SettingField& f : settingsSchema()) {
    if (!isSlider(f)) continue;
    SCOPED_TRACE(f.path);
    ++sliders;
    ASSERT_TRUE(std::holds_alternative<FieldRef<float>>(f.value) ||
                std::holds_alternative<FieldRef<int>>(f.value));
    ASSERT_TRUE(f.check == Check::Between || f.check == Check::Open);
    EXPECT_GE(f.ui.min, f.min);
    EXPECT_LE(f.ui.max, f.max);
    // Validation itself, not only the row's bounds: both ends of the soft range are accepted.
    EXPECT_TRUE(accepts(f, f.ui.min));
    EXPECT_TRUE(accepts(f, f.ui.max));
    EXPECT_NE(f.ui.format, nullptr);
    EXPECT_GE(f.ui.step, 0.0);
    EXPECT_LE(f.ui.step, f.ui.max - f.ui.min);
  }
  EXPECT_EQ(sliders, 6);  // ambient, diffuse, crease, and the arrows' length, count and width
}

// The soft ranges the editor shows, a subset of the hard ones: ambient 0..1 of 0..10 (past 1 ambient
// alone saturates a white surface), diffuse 0..2 of 0..10, the arrows' length 0.005..1 of 0..100 (0 is
// the automatic length's checkbox), count 0..20000 of 0..1e8, width 1..8 of 1..32 pixels.
TEST(SettingsUi, TheSoftRangesAreTheEditorsSliders) {
  auto soft = [](const char* path) {
    return std::make_pair(settingField(path).ui.min, settingField(path).ui.max);
  };
  EXPECT_EQ(soft("light.ambientIntensity"), std::make_pair(0.0, 1.0));
  EXPECT_EQ(soft("light.diffuseIntensity"), std::make_pair(0.0, 2.0));
  EXPECT_EQ(soft("normals.creaseDeg"), std::make_pair(0.0, 180.0));
  EXPECT_EQ(soft("arrows.length"), std::make_pair(0.005, 1.0));
  EXPECT_EQ(soft("arrows.maxArrows"), std::make_pair(0.0, 20000.0));
  EXPECT_EQ(soft("arrows.widthPx"), std::make_pair(1.0, 8.0));
  EXPECT_EQ(settingField("light.ambientIntensity").ui.step, 0.05);
  EXPECT_EQ(settingField("light.diffuseIntensity").ui.step, 0.05);
  EXPECT_EQ(settingField("output.msaa").ui.choices, (std::vector<int>{0, 2, 4, 8}));
}

TEST(SettingsUi, ListedChoicesAreAcceptedValues) {
  for (const SettingField& f : settingsSchema()) {
    if (f.ui.choices.empty()) continue;
    SCOPED_TRACE(f.path);
    ASSERT_EQ(f.check, Check::OneOf);
    for (int v : f.ui.choices) {
      EXPECT_NE(std::find(f.allowed.begin(), f.allowed.end(), v), f.allowed.end()) << v;
      EXPECT_TRUE(accepts(f, v)) << v;
    }
  }
}

TEST(SettingsUi, EachControlFitsItsRowAndHasALabelOfItsOwn) {
  std::set<std::string> labels;
  int controls = 0;
  for (const SettingField& f : settingsSchema()) {
    if (!f.ui.label) {
      EXPECT_EQ(f.ui.step, 0.0) << f.path;  // a key steps only what the editor shows
      continue;
    }
    SCOPED_TRACE(f.path);
    ++controls;
    EXPECT_TRUE(labels.insert(f.ui.label).second) << f.ui.label;
    const bool ranged = isSlider(f) || !f.ui.choices.empty();
    const bool plain = std::holds_alternative<FieldRef<bool>>(f.value) ||
                       std::holds_alternative<EnumRef>(f.value) ||
                       std::holds_alternative<FieldRef<glm::vec3>>(f.value) ||
                       std::holds_alternative<FieldRef<glm::vec4>>(f.value);
    EXPECT_NE(ranged, plain) << "a slider or list on a number, a plain control on the rest";
  }
  EXPECT_EQ(controls, 19);
}

}  // namespace
}  // namespace lightlab
