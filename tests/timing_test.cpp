// The one timing helper: milliseconds (and seconds) on the steady clock, with their fractions.
#include "timing.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

// A start 1.5 ms ago reads at least 1.5 ms: not whole milliseconds (1), not seconds (0.0015).
TEST(Timing, MsSinceCountsFractionalMilliseconds) {
  const Clock::time_point start = Clock::now() - std::chrono::microseconds(1500);
  const double ms = msSince(start);
  EXPECT_GE(ms, 1.5);
  EXPECT_LT(ms, 1500.0);  // a slow machine's pause, never a unit too small
  const double s = secondsSince(start);
  EXPECT_GE(s, 0.0015);
  EXPECT_LT(s, 1.5);
  EXPECT_LE(ms / 1000.0, secondsSince(start));  // read later: never less
}

}  // namespace
}  // namespace lightlab
