#pragma once
// Private to lightlab_render (render/accuracy*): what the normals measurements (accuracy.cpp) and the
// rendered ones (accuracy_renders.cpp) share.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "accuracy.hpp"
#include "internal.hpp"

namespace lightlab::accuracy_detail {

using Clock = std::chrono::steady_clock;
using Pixels = std::vector<std::uint8_t>;
using Mask = std::vector<std::uint8_t>;

inline double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The angle between two directions, in degrees. atan2 keeps small angles exact where acos of a dot
// product near 1 would round a 1e-4 degree difference up to a hundredth of a degree.
inline double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

inline bool usable(const glm::vec3& n) {
  const float len2 = glm::dot(n, n);
  return len2 > 0.0f && std::isfinite(len2);
}

/// Shading and MSAA: renders the scene with a renderer of its own (the caller's GL state and caches are
/// left as they were) and appends their rows to the report.
void measureRenders(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                    AccuracyReport& report);

}  // namespace lightlab::accuracy_detail
