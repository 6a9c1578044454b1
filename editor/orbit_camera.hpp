#pragma once
// The editor's turntable camera: orbit around a target, pan, dolly, frame the scene. Pure math.
#include <glm/glm.hpp>

#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

/// A camera orbiting `target` at `distance`, turned by yaw (around +Y, 0 = looking from +Z) and
/// pitch (up positive, kept short of the poles so "up" stays defined).
struct OrbitCamera {
  glm::vec3 target{0.0f};
  float distance = 3.0f;
  float yawDeg = 0.0f;
  float pitchDeg = 0.0f;
  float fovDeg = 45.0f;  ///< vertical

  static constexpr float kMaxPitchDeg = 89.5f;
  static constexpr float kDegPerPixel = 0.35f;

  glm::vec3 eye() const;
  /// Unit vector from the eye toward the target.
  glm::vec3 forward() const;
  glm::vec3 right() const;
  glm::vec3 up() const;

  /// Turns by mouse motion in pixels (right drag turns the model right, down tilts it toward you).
  void orbit(float dxPixels, float dyPixels);
  /// Moves target and eye so the target-depth point under the mouse follows it.
  void pan(float dxPixels, float dyPixels, float viewportHeightPixels);
  /// Wheel steps toward (+) or away from (-) the target, distance kept within [minDistance, maxDistance].
  void zoom(float steps, float minDistance, float maxDistance);
  /// Looks at the bounding sphere's centre from the current angles, close enough to fit it whole.
  void frame(const Bounds& bounds, float aspect);
  /// Keeps the eye where it is and aims at `point` (the double-click "orbit around here").
  void retarget(const glm::vec3& point);

  /// The explicit look-at camera for the renderer (automatic off).
  CameraSettings toSettings() const;
  /// The orbit reproducing an explicit look-at (its roll, if any, is dropped).
  static OrbitCamera fromSettings(const CameraSettings& camera);
};

/// Sensible dolly limits for a scene of bounding radius `radius`.
float minOrbitDistance(float radius);
float maxOrbitDistance(float radius);

}  // namespace lightlab
