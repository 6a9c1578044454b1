#include "arcball.hpp"

#include <algorithm>
#include <cmath>

#include "unit_vector.hpp"

namespace lightlab {

namespace {
constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kPi / 180.0f;
}  // namespace

glm::vec3 arcballPoint(glm::vec2 disc, float side) {
  const float s = side < 0.0f ? -1.0f : 1.0f;
  if (!std::isfinite(disc.x) || !std::isfinite(disc.y)) return {0.0f, 0.0f, s};
  const float r2 = glm::dot(disc, disc);
  if (r2 <= 1.0f) return {disc.x, disc.y, s * std::sqrt(std::max(0.0f, 1.0f - r2))};
  // Past the rim the polar angle grows linearly, reaching the far pole at radius 2.
  const float r = std::sqrt(r2);
  const float theta = 0.5f * kPi * std::min(r, 2.0f);
  const glm::vec2 dir = disc / r;
  return {dir.x * std::sin(theta), dir.y * std::sin(theta), s * std::cos(theta)};
}

glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to) {
  const float d = glm::dot(from, to);
  if (d >= 1.0f - 1e-7f) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  if (d <= -1.0f + 1e-6f) {
    // Opposite: any axis perpendicular to `from` is a shortest rotation; take a stable one.
    glm::vec3 axis = glm::cross(glm::vec3(1.0f, 0.0f, 0.0f), from);
    if (glm::dot(axis, axis) < 1e-6f) axis = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), from);
    axis = glm::normalize(axis);
    return glm::quat(0.0f, axis.x, axis.y, axis.z);
  }
  const glm::vec3 c = glm::cross(from, to);
  return glm::normalize(glm::quat(1.0f + d, c.x, c.y, c.z));
}

AzimuthElevation toAzimuthElevation(const glm::vec3& direction, float keepAzimuthDeg) {
  glm::vec3 from;
  if (!normalizedDirection(-direction, from)) return {keepAzimuthDeg, 0.0f};
  AzimuthElevation a;
  a.elevationDeg = std::asin(std::clamp(from.y, -1.0f, 1.0f)) / kDeg;
  const float horizontal = std::sqrt(from.x * from.x + from.z * from.z);
  a.azimuthDeg = horizontal < 1e-6f ? keepAzimuthDeg : std::atan2(from.x, from.z) / kDeg;
  // No "-0.0" in the panel.
  a.azimuthDeg += 0.0f;
  a.elevationDeg += 0.0f;
  return a;
}

glm::vec3 fromAzimuthElevation(const AzimuthElevation& angles) {
  const float az = angles.azimuthDeg * kDeg;
  const float el = std::clamp(angles.elevationDeg, -90.0f, 90.0f) * kDeg;
  const glm::vec3 from(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  return -from;
}

glm::vec3 snapDirection(const glm::vec3& direction, float stepDeg) {
  if (!(stepDeg > 0.0f)) return direction;
  AzimuthElevation a = toAzimuthElevation(direction);
  a.azimuthDeg = stepDeg * std::round(a.azimuthDeg / stepDeg);
  a.elevationDeg = std::clamp(stepDeg * std::round(a.elevationDeg / stepDeg), -90.0f, 90.0f);
  return fromAzimuthElevation(a);
}

bool normalizedDirection(const glm::vec3& v, glm::vec3& out) {
  // The renderer's and the settings file's own rule, so the editor accepts exactly what they do.
  return scaleSafeNormalize(v, out);
}

void ArcballDrag::begin(glm::vec2 disc, const glm::vec3& direction, float side) {
  m_side = side < 0.0f ? -1.0f : 1.0f;
  m_start = arcballPoint(disc, m_side);
  if (!normalizedDirection(direction, m_direction)) m_direction = {0.0f, 0.0f, -1.0f};
}

glm::vec3 ArcballDrag::update(glm::vec2 disc) const {
  const glm::vec3 now = arcballPoint(disc, m_side);
  glm::vec3 out;
  if (!normalizedDirection(rotationBetween(m_start, now) * m_direction, out)) return m_direction;
  return out;
}

}  // namespace lightlab
