#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace lightlab {
namespace {

// Room around the bounding sphere for normal arrows and the light gizmo, which reach past the model.
constexpr float kDepthMargin = 1.5f;
// The framed bounding sphere fills this share of the view's smaller side, leaving a margin around it.
constexpr float kFramingFill = 0.9f;
// Near never closer than far / this: keeps 24-bit depth precise inside the scene.
constexpr float kMaxDepthRatio = 1e4f;

}  // namespace

CameraSettings framingCamera(const Bounds& bounds, float fovDeg, float aspect) {
  const float radius = std::max(bounds.radius(), 1e-30f);
  const float halfV = glm::radians(fovDeg) * 0.5f;
  const float halfH = std::atan(std::tan(halfV) * std::max(aspect, 1e-3f));
  const float distance = radius / (kFramingFill * std::sin(std::min(halfV, halfH)));
  CameraSettings camera;
  camera.automatic = false;
  camera.fovDeg = fovDeg;
  camera.target = bounds.center();
  camera.eye = camera.target + glm::vec3(0.0f, 0.0f, distance);
  camera.up = {0.0f, 1.0f, 0.0f};
  return camera;
}

CameraMatrices cameraMatrices(const CameraSettings& settings, const Bounds& bounds, float aspect) {
  const CameraSettings camera =
      settings.automatic ? framingCamera(bounds, settings.fovDeg, aspect) : settings;
  CameraMatrices m;
  m.eye = camera.eye;
  m.view = glm::lookAt(camera.eye, camera.target, camera.up);
  const float radius = std::max(bounds.radius(), 1e-30f) * kDepthMargin;
  const float distance = glm::length(camera.eye - bounds.center());
  m.farPlane = distance + radius;
  m.nearPlane = std::max(distance - radius, m.farPlane / kMaxDepthRatio);
  m.proj = glm::perspective(glm::radians(camera.fovDeg), std::max(aspect, 1e-3f), m.nearPlane, m.farPlane);
  return m;
}

}  // namespace lightlab
