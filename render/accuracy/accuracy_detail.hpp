#pragma once
// Private to lightlab_render (render/accuracy*): what the normals measurements (accuracy.cpp) and the
// rendered ones (accuracy_renders.cpp) share.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "accuracy.hpp"
#include "internal.hpp"
#include "timing.hpp"

namespace lightlab::accuracy_detail {

using Pixels = std::vector<std::uint8_t>;
using Mask = std::vector<std::uint8_t>;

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

/// The median and the spread of one choice's timed runs, in ms.
struct Timing {
  double median = 0.0, min = 0.0, max = 0.0;
  int rounds = 0;
};

/// Counts the measurement's steps for AccuracyOptions::onProgress and polls its cancel flag.
class Progress {
 public:
  Progress(const AccuracyOptions& options, int total) : m_options(options), m_total(std::max(1, total)) {}
  /// Throws MeasureCancelled once the cancel flag is set.
  void poll() const {
    if (m_options.cancel && m_options.cancel->load()) throw MeasureCancelled();
  }
  /// One step done (of the total given at construction).
  void step() {
    poll();
    m_done = std::min(m_done + 1, m_total);
    if (m_options.onProgress) m_options.onProgress(float(m_done) / float(m_total));
  }

 private:
  const AccuracyOptions& m_options;
  int m_total;
  int m_done = 0;
};

/// Runs `work(i)` for each of `count` choices once to warm up, then in rounds that alternate between
/// them (ABCABC...) so that a drift in the machine's speed hits every choice alike: `maxRounds` rounds,
/// or fewer once `budgetMs` is spent (3 at least unless one round alone is over budget).
std::vector<Timing> timeAlternating(std::size_t count, const std::function<void(std::size_t)>& work,
                                    int maxRounds, double budgetMs, Progress& progress);

/// Mean, 99th percentile and max of `values` (reordered).
ErrorStat statOf(std::vector<double>& values);

/// Normals: the weighting and weld rows (accuracy_normals.cpp).
void measureNormals(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                    Progress& progress, AccuracyReport& report);

/// Shading and MSAA: renders the scene with a renderer of its own (the caller's GL state and caches are
/// left as they were, apart from the framebuffer binding) and appends their rows to the report.
void measureRenders(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                    Progress& progress, AccuracyReport& report);

}  // namespace lightlab::accuracy_detail
