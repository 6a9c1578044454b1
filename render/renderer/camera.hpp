#pragma once
// View and projection for a CameraSettings and the scene's bounds (near/far follow the bounds).
#include <glm/glm.hpp>

#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

/// A camera's matrices. Computed in double, so any finite float scene (1e-30 or 1e30 across) frames;
/// view and proj are their float roundings, for the UI's picking and gizmo.
struct CameraMatrices {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::dmat4 viewProj{1.0};  ///< proj * view in double, what the renderer composes with each world matrix
  glm::vec3 eye{0.0f};
  double nearPlane = 0.1;
  double farPlane = 100.0;
  /// The scene is of ordinary size (2^-16 .. 2^16): view and proj were computed in float as they
  /// always were, and clipMatrix composes them in float, so ordinary pictures keep every byte.
  bool ordinary = false;
};

/// The camera that frames `bounds`' bounding sphere from +Z at the settings' field of view.
CameraSettings framingCamera(const Bounds& bounds, float fovDeg, float aspect);

/// Matrices for `camera` (framing `bounds` when automatic); near and far hug the bounding sphere so
/// huge and tiny scenes keep their depth precision.
CameraMatrices cameraMatrices(const CameraSettings& camera, const Bounds& bounds, float aspect);

/// viewProj * world as a float matrix for the GPU, scaled by a power of two so its entries stay well
/// inside float range whatever the scene's size: a homogeneous scale, which changes no pixel, keeps the
/// GPU's float arithmetic away from over- and underflow (1e30 squared, 1e-30 squared, subnormals).
glm::mat4 clipMatrix(const CameraMatrices& camera, const glm::mat4& world);

}  // namespace lightlab
