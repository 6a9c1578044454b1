#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "unit_vector.hpp"

namespace lightlab {
namespace {

// Room around the bounding sphere for normal arrows and the light gizmo, which reach past the model.
constexpr double kDepthMargin = 1.5;
// The framed bounding sphere fills this share of the view's smaller side, leaving a margin around it.
constexpr double kFramingFill = 0.9;
// Near never closer than far / this: keeps 24-bit depth precise inside the scene.
constexpr double kMaxDepthRatio = 1e4;
// The smallest radius framed: the smallest positive float, so a single point still gets a camera.
constexpr double kMinRadius = 1.4e-45;

glm::dvec3 centerOf(const Bounds& b) {
  return b.empty() ? glm::dvec3(0.0) : 0.5 * (glm::dvec3(b.min) + glm::dvec3(b.max));
}

double radiusOf(const Bounds& b) {
  if (b.empty()) return 1.0;
  const double r = b.sphereRadius >= 0.0f ? double(b.sphereRadius)
                                          : 0.5 * glm::length(glm::dvec3(b.max) - glm::dvec3(b.min));
  // A model that float spacing collapsed to a point far out (a unit sphere at 1e21) is framed as
  // large as that spacing, so the eye stays distinguishable from the target.
  const glm::dvec3 c = glm::abs(centerOf(b));
  return std::max({r, kMinRadius, 0x1p-23 * std::max({c.x, c.y, c.z})});
}

double framingDistance(double radius, float fovDeg, float aspect) {
  const double halfV = glm::radians(double(fovDeg)) * 0.5;
  const double halfH = std::atan(std::tan(halfV) * std::max(double(aspect), 1e-3));
  return radius / (kFramingFill * std::sin(std::min(halfV, halfH)));
}

// glm::lookAt in double, with the axes normalised scale-safely (eye 1e20 from the target, or 1e-30).
glm::dmat4 lookAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
  glm::dvec3 f, s, u;
  if (!scaleSafeNormalize(target - eye, f)) f = glm::dvec3(0.0, 0.0, -1.0);
  if (!scaleSafeNormalize(glm::cross(f, up), s)) s = glm::dvec3(1.0, 0.0, 0.0);
  u = glm::cross(s, f);
  glm::dmat4 m(1.0);
  m[0][0] = s.x;
  m[1][0] = s.y;
  m[2][0] = s.z;
  m[0][1] = u.x;
  m[1][1] = u.y;
  m[2][1] = u.z;
  m[0][2] = -f.x;
  m[1][2] = -f.y;
  m[2][2] = -f.z;
  m[3][0] = -glm::dot(s, eye);
  m[3][1] = -glm::dot(u, eye);
  m[3][2] = glm::dot(f, eye);
  return m;
}

// The float arithmetic cameraMatrices always had, for scenes of ordinary size where none of it can
// over- or underflow: their pictures stay the same to the byte.
void ordinaryCamera(const CameraSettings& settings, const Bounds& bounds, float aspect, CameraMatrices& m) {
  CameraSettings camera = settings;
  if (settings.automatic) {
    const float radius = std::max(bounds.radius(), 1e-30f);
    const float halfV = glm::radians(settings.fovDeg) * 0.5f;
    const float halfH = std::atan(std::tan(halfV) * std::max(aspect, 1e-3f));
    const float distance = radius / (float(kFramingFill) * std::sin(std::min(halfV, halfH)));
    camera.target = bounds.center();
    camera.eye = camera.target + glm::vec3(0.0f, 0.0f, distance);
    camera.up = {0.0f, 1.0f, 0.0f};
  }
  m.eye = camera.eye;
  m.view = glm::lookAt(camera.eye, camera.target, camera.up);
  const float radius = std::max(bounds.radius(), 1e-30f) * float(kDepthMargin);
  const float distance = glm::length(camera.eye - bounds.center());
  const float farPlane = distance + radius;
  const float nearPlane = std::max(distance - radius, farPlane / float(kMaxDepthRatio));
  m.proj = glm::perspective(glm::radians(camera.fovDeg), std::max(aspect, 1e-3f), nearPlane, farPlane);
  m.ordinary = true;
}

}  // namespace

CameraSettings framingCamera(const Bounds& bounds, float fovDeg, float aspect) {
  const glm::dvec3 target = centerOf(bounds);
  const double distance = framingDistance(radiusOf(bounds), fovDeg, aspect);
  CameraSettings camera;
  camera.automatic = false;
  camera.fovDeg = fovDeg;
  camera.target = glm::vec3(target);
  camera.eye = glm::vec3(target + glm::dvec3(0.0, 0.0, distance));
  camera.up = {0.0f, 1.0f, 0.0f};
  return camera;
}

CameraMatrices cameraMatrices(const CameraSettings& settings, const Bounds& bounds, float aspect) {
  const glm::dvec3 center = centerOf(bounds);
  const double radius = radiusOf(bounds);
  glm::dvec3 eye, target, up;
  if (settings.automatic) {
    // Straight from double: the float eye of framingCamera may round a tiny distance away.
    target = center;
    eye = center + glm::dvec3(0.0, 0.0, framingDistance(radius, settings.fovDeg, aspect));
    up = glm::dvec3(0.0, 1.0, 0.0);
  } else {
    eye = glm::dvec3(settings.eye);
    target = glm::dvec3(settings.target);
    up = glm::dvec3(settings.up);
  }
  CameraMatrices m;
  m.eye = glm::vec3(eye);
  const glm::dmat4 view = lookAt(eye, target, up);
  const double depthRadius = radius * kDepthMargin;
  const double distance = glm::length(eye - center);
  const double farPlane = distance + depthRadius;
  const double nearPlane = std::max(distance - depthRadius, farPlane / kMaxDepthRatio);
  const glm::dmat4 proj = glm::perspective(glm::radians(double(settings.fovDeg)),
                                           std::max(double(aspect), 1e-3), nearPlane, farPlane);
  m.view = glm::mat4(view);
  m.proj = glm::mat4(proj);
  m.viewProj = proj * view;
  m.nearPlane = nearPlane;
  m.farPlane = farPlane;
  const double extent = std::max({farPlane, std::fabs(eye.x), std::fabs(eye.y), std::fabs(eye.z),
                                  std::fabs(target.x), std::fabs(target.y), std::fabs(target.z)});
  if (extent <= 0x1p16 && radius >= 0x1p-16 && (farPlane - nearPlane) >= 0x1p-16)
    ordinaryCamera(settings, bounds, aspect, m);
  return m;
}

glm::mat4 clipMatrix(const CameraMatrices& camera, const glm::mat4& world) {
  float worldLargest = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) worldLargest = std::max(worldLargest, std::fabs(world[c][r]));
  if (camera.ordinary && worldLargest <= 0x1p16f) return camera.proj * camera.view * world;
  glm::dmat4 m = camera.viewProj * glm::dmat4(world);
  // The linear entries meet positions (as large as the scene), the translation entries stand alone:
  // scaled so the two are reciprocal around 1, a 1e38 scene keeps linear entries of 1e-19 (not 1e-38,
  // which a GPU flushes to zero as subnormal) and clip coordinates of 1e19. A power of two keeps the
  // rounding, and ordinary scenes (within 2^+-16) are not touched at all.
  double linear = 0.0, translation = 0.0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      (c < 3 ? linear : translation) = std::max(c < 3 ? linear : translation, std::fabs(m[c][r]));
  if (!(linear > 0.0) || !(translation > 0.0) || !std::isfinite(linear + translation)) return glm::mat4(m);
  const int k = (std::ilogb(linear) + std::ilogb(translation)) / 2;
  if (k < -16 || k > 16) m *= std::ldexp(1.0, -k);
  return glm::mat4(m);
}

}  // namespace lightlab
