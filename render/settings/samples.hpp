#pragma once
// What a multisample count means: 0 and 1 both ask for a single sample (no multisampling). The one
// place that says so; settings.hpp adds the output's own count (outputSamples).

namespace lightlab {

/// A sample count as the targets take it: 0 for a single sample (a request of 0 or 1), otherwise the
/// count, at most `maxSamples` (what the GL has; a GL with at most one gives 0).
inline int effectiveSamples(int requested, int maxSamples = 1 << 30) {
  const int samples = requested < maxSamples ? requested : maxSamples;
  return samples <= 1 ? 0 : samples;
}

/// Whether a sample count (requested, or what GL_SAMPLES reports) multisamples: 2 or more.
inline bool multisampled(int samples) {
  return effectiveSamples(samples) != 0;
}

}  // namespace lightlab
