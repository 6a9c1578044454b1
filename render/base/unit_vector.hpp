#pragma once
// Scale-safe normalisation of a direction: one function for light directions, file normals and the
// camera, so every entry point accepts the same vectors.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace lightlab {

/// v / |v| for any finite non-zero v (1e-30 and 3e38 components alike): divided by its largest
/// component first, in double, so nothing squared over- or underflows. False for zero or non-finite v.
inline bool scaleSafeNormalize(const glm::vec3& v, glm::vec3& out) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  const glm::dvec3 d(v);
  const double m = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
  if (!(m > 0.0)) return false;
  const glm::dvec3 s = d / m;
  out = glm::vec3(s / std::sqrt(glm::dot(s, s)));
  return true;
}

/// The same in double, for the camera's own arithmetic.
inline bool scaleSafeNormalize(const glm::dvec3& v, glm::dvec3& out) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  if (!(m > 0.0) || !std::isfinite(m)) return false;
  const glm::dvec3 s = v / m;
  out = s / std::sqrt(glm::dot(s, s));
  return true;
}

}  // namespace lightlab
