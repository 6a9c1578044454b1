#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

namespace {
constexpr float kDeg = 3.14159265358979f / 180.0f;

float wrapDegrees(float a) {
  a = std::fmod(a + 180.0f, 360.0f);
  if (a < 0.0f) a += 360.0f;
  return a - 180.0f;
}

float safeRadius(const Bounds& b) {
  const float r = b.radius();
  return std::isfinite(r) && r > 0.0f ? r : 1.0f;
}
}  // namespace

glm::vec3 OrbitCamera::forward() const {
  const float yaw = yawDeg * kDeg, pitch = pitchDeg * kDeg;
  // The eye sits at +Z from the target for yaw 0: forward looks toward -Z.
  return -glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

glm::vec3 OrbitCamera::right() const {
  const float yaw = yawDeg * kDeg;
  return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}

glm::vec3 OrbitCamera::up() const {
  return glm::cross(right(), forward());
}

glm::vec3 OrbitCamera::eye() const {
  return target - distance * forward();
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
  yawDeg = wrapDegrees(yawDeg - dxPixels * kDegPerPixel);
  pitchDeg = std::clamp(pitchDeg + dyPixels * kDegPerPixel, -kMaxPitchDeg, kMaxPitchDeg);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeightPixels) {
  if (!(viewportHeightPixels > 0.0f)) return;
  const float worldPerPixel = 2.0f * distance * std::tan(0.5f * fovDeg * kDeg) / viewportHeightPixels;
  target += worldPerPixel * (-dxPixels * right() + dyPixels * up());
}

void OrbitCamera::zoom(float steps, float minDistance, float maxDistance) {
  distance = std::clamp(distance * std::pow(0.85f, steps), minDistance, maxDistance);
}

void OrbitCamera::frame(const Bounds& bounds, float aspect) {
  target = bounds.center();
  const float r = safeRadius(bounds);
  const float halfV = 0.5f * fovDeg * kDeg;
  const float halfH = std::atan(std::tan(halfV) * (aspect > 0.0f ? aspect : 1.0f));
  // The sphere fits when its angular radius is within the narrower half field of view.
  distance = 1.05f * r / std::sin(std::min(halfV, halfH));
}

void OrbitCamera::retarget(const glm::vec3& point) {
  const glm::vec3 e = eye();
  const glm::vec3 d = e - point;
  const float len = glm::length(d);
  if (!(len > 1e-9f) || !std::isfinite(len)) return;
  target = point;
  distance = len;
  pitchDeg = std::clamp(std::asin(std::clamp(d.y / len, -1.0f, 1.0f)) / kDeg, -kMaxPitchDeg, kMaxPitchDeg);
  if (std::abs(d.x) + std::abs(d.z) > 1e-9f * len) yawDeg = std::atan2(d.x, d.z) / kDeg;
}

CameraSettings OrbitCamera::toSettings() const {
  CameraSettings c;
  c.automatic = false;
  c.eye = eye();
  c.target = target;
  c.up = up();
  c.fovDeg = fovDeg;
  return c;
}

OrbitCamera OrbitCamera::fromSettings(const CameraSettings& camera) {
  OrbitCamera o;
  o.fovDeg = camera.fovDeg;
  o.target = camera.target;
  const glm::vec3 d = camera.eye - camera.target;
  const float len = glm::length(d);
  if (!(len > 0.0f) || !std::isfinite(len)) return o;
  o.distance = len;
  o.pitchDeg = std::clamp(std::asin(std::clamp(d.y / len, -1.0f, 1.0f)) / kDeg, -kMaxPitchDeg, kMaxPitchDeg);
  if (std::abs(d.x) + std::abs(d.z) > 1e-9f * len) o.yawDeg = std::atan2(d.x, d.z) / kDeg;
  return o;
}

float minOrbitDistance(float radius) {
  return 1e-3f * (radius > 0.0f ? radius : 1.0f);
}
float maxOrbitDistance(float radius) {
  return 1e3f * (radius > 0.0f ? radius : 1.0f);
}

}  // namespace lightlab
