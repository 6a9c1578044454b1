// The one timing helper: milliseconds (and seconds) on the steady clock, with their fractions.
#include "timing.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

// A start 1.5 ms ago reads at least 1.5 ms: not whole milliseconds (1), not seconds (0.0015), not
// microseconds (1500). Each reading is bracketed by the clock read just before and just after it, in
// the unit asked for, so a pause of the machine between the lines moves both ends and fails nothing.
TEST(Timing, MsSinceCountsFractionalMilliseconds) {
  using Ms = std::chrono::duration<double, std::milli>;
  using S = std::chrono::duration<double>;
  const Clock::time_point start = Clock::now() - std::chrono::microseconds(1500);
  const Clock::time_point beforeMs = Clock::now();
  const double ms = msSince(start);
  const Clock::time_point afterMs = Clock::now();
  EXPECT_GE(ms, 1.5);
  EXPECT_GE(ms, Ms(beforeMs - start).count());
  EXPECT_LE(ms, Ms(afterMs - start).count());
  const Clock::time_point beforeS = Clock::now();
  const double s = secondsSince(start);
  const Clock::time_point afterS = Clock::now();
  EXPECT_GE(s, 0.0015);
  EXPECT_GE(s, S(beforeS - start).count());
  EXPECT_LE(s, S(afterS - start).count());
  EXPECT_LE(ms / 1000.0, s);  // read later: never less
}

}  // namespace
}  // namespace lightlab
