// What a sample count means, in one place: 0 and 1 are both a single sample (no multisampling), and a
// count is capped at what the GL has.
#include <gtest/gtest.h>

#include "settings.hpp"
#include "settings_schema.hpp"

namespace lightlab {
namespace {

OutputSettings withMsaa(int msaa) {
  OutputSettings o;
  o.msaa = msaa;
  return o;
}

TEST(Samples, ZeroAndOneAreOff) {
  EXPECT_EQ(outputSamples(withMsaa(0)), 0);
  EXPECT_EQ(outputSamples(withMsaa(1)), 0);
  EXPECT_EQ(outputSamples(withMsaa(2)), 2);
  EXPECT_EQ(outputSamples(withMsaa(4)), 4);
  EXPECT_EQ(outputSamples(withMsaa(16)), 16);
  EXPECT_FALSE(multisampled(withMsaa(0)));
  EXPECT_FALSE(multisampled(withMsaa(1)));
  EXPECT_TRUE(multisampled(withMsaa(2)));
  // What GL_SAMPLES reports for a single-sample framebuffer: 0, or 1 on some drivers.
  EXPECT_FALSE(multisampled(0));
  EXPECT_FALSE(multisampled(1));
  EXPECT_TRUE(multisampled(4));
}

TEST(Samples, TheCountIsCappedAtWhatTheGlHas) {
  EXPECT_EQ(outputSamples(withMsaa(16), 4), 4);
  EXPECT_EQ(outputSamples(withMsaa(4), 8), 4);
  EXPECT_EQ(outputSamples(withMsaa(1), 8), 0);
  EXPECT_EQ(effectiveSamples(8, 0), 0);  // a GL without multisampling
  EXPECT_EQ(effectiveSamples(8, 1), 0);
  EXPECT_EQ(effectiveSamples(8, 2), 2);
}

// Every count the settings accept means off or itself.
TEST(Samples, EveryAcceptedCountIsOffOrItself) {
  for (const SettingField& f : settingsSchema()) {
    if (f.path != "output.msaa") continue;
    ASSERT_FALSE(f.allowed.empty());
    for (int n : f.allowed) EXPECT_EQ(outputSamples(withMsaa(n)), n <= 1 ? 0 : n) << n;
  }
}

}  // namespace
}  // namespace lightlab
