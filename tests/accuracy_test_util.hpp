#pragma once
// What the accuracy tests share: a measurement small enough to run many times in a test.
#include "accuracy.hpp"

namespace lightlab::test {

/// 160x120, three runs a cost, `frames` frames a run.
inline AccuracyOptions smallAccuracy(int frames) {
  AccuracyOptions o;
  o.width = 160;
  o.height = 120;
  o.frames = frames;
  o.runs = 3;
  return o;
}

}  // namespace lightlab::test
