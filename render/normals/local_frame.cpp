#include "local_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightlab::normals_detail {

std::vector<glm::vec3> localFramePositions(const std::vector<glm::vec3>& positions, int keepExp) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  for (const glm::vec3& p : positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  if (lo.x > hi.x) return {};
  glm::dvec3 c = 0.5 * (lo + hi);
  const double half = std::max({hi.x - c.x, hi.y - c.y, hi.z - c.z});
  if (!(half > 0.0)) return {};
  // A power of two: the scaling itself is exact.
  const int k = std::ilogb(half);
  const double s = std::ldexp(1.0, -k);
  if (k >= -keepExp && k <= keepExp) return {};
  // Re-centring rounds every position once more; skip it unless the scaled positions would leave a
  // comfortable float range (a small mesh far from the origin).
  const double far = std::max({-lo.x, -lo.y, -lo.z, hi.x, hi.y, hi.z});
  if (far * s <= 0x1p64) c = glm::dvec3(0.0);
  std::vector<glm::vec3> out(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) out[i] = glm::vec3((glm::dvec3(positions[i]) - c) * s);
  return out;
}

}  // namespace lightlab::normals_detail
