#pragma once
// Light-direction math for the editor: the arcball that maps the mouse onto a virtual sphere, the
// azimuth/elevation form of a direction and 15° snapping. Pure math, no ImGui, no GL.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace lightlab {

/// Maps a point of the arcball's disc (units of its radius, +x right, +y up) onto the unit sphere.
/// Inside the disc the point lies on the near hemisphere (+z toward the viewer, orthographic);
/// past the rim, out to radius 2, it continues over the far hemisphere so the whole sphere is
/// reachable. side = -1 swaps the hemispheres (for a drag that starts on the far half).
glm::vec3 arcballPoint(glm::vec2 disc, float side = 1.0f);

/// The shortest rotation taking unit `from` to unit `to`; for opposite vectors it turns 180° about
/// an axis perpendicular to `from`, so it is defined (and finite) for every pair.
glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to);

/// Where the light comes from, in degrees: elevation above the XZ plane (-90..90) and azimuth
/// around +Y measured from +Z toward +X (-180..180). `direction` is the way the light travels.
struct AzimuthElevation {
  float azimuthDeg = 0.0f;
  float elevationDeg = 0.0f;
};

/// The angles of a travel direction; at the poles, where azimuth is undefined, `keepAzimuthDeg` is kept.
AzimuthElevation toAzimuthElevation(const glm::vec3& direction, float keepAzimuthDeg = 0.0f);

/// The unit travel direction for light coming from `angles`.
glm::vec3 fromAzimuthElevation(const AzimuthElevation& angles);

/// Rounds the direction's azimuth and elevation to multiples of `stepDeg`.
glm::vec3 snapDirection(const glm::vec3& direction, float stepDeg);

/// Normalizes `v`, or returns false (and leaves `out` alone) if it is zero or not finite.
bool normalizedDirection(const glm::vec3& v, glm::vec3& out);

/// One drag of a direction on the arcball, in view space: the direction turns with the rotation
/// from the press point to the current point, so it never jumps when the drag starts.
class ArcballDrag {
 public:
  /// `disc` is the press point in disc units; `side` picks the hemisphere the drag starts on.
  void begin(glm::vec2 disc, const glm::vec3& direction, float side);
  /// The direction for the mouse at `disc`.
  glm::vec3 update(glm::vec2 disc) const;
  float side() const { return m_side; }

 private:
  glm::vec3 m_start{0.0f, 0.0f, 1.0f};
  glm::vec3 m_direction{0.0f, 0.0f, -1.0f};
  float m_side = 1.0f;
};

}  // namespace lightlab
