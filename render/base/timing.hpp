#pragma once
// How LightLab times things: the steady clock, read as milliseconds or seconds since a start.
#include <chrono>

namespace lightlab {

/// The clock every timing reads: steady, so a change of the wall clock cannot make a time negative.
using Clock = std::chrono::steady_clock;

/// Milliseconds from `start` until now.
inline double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Seconds from `start` until now.
inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace lightlab
