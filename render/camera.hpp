#pragma once
// View and projection for a CameraSettings and the scene's bounds (near/far follow the bounds).
#include <glm/glm.hpp>

#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

struct CameraMatrices {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::vec3 eye{0.0f};
  float nearPlane = 0.1f;
  float farPlane = 100.0f;
};

/// The camera that frames `bounds`' bounding sphere from +Z at the settings' field of view.
CameraSettings framingCamera(const Bounds& bounds, float fovDeg, float aspect);

/// Matrices for `camera` (framing `bounds` when automatic); near and far hug the bounding sphere so
/// huge and tiny scenes keep their depth precision.
CameraMatrices cameraMatrices(const CameraSettings& camera, const Bounds& bounds, float aspect);

}  // namespace lightlab
