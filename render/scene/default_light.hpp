#pragma once
// The light a model opens with: the seed's on its pyramid, the file's own, or a key light that shows it.
#include <string>

#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

/// Where the default key light comes from, relative to the default camera (at +Z looking down -Z): 40
/// degrees to the left (azimuth -40, the editor's convention: positive toward +X) and 35 degrees up.
inline constexpr float kKeyAzimuthDeg = -40.0f;
inline constexpr float kKeyElevationDeg = 35.0f;

/// The key light's travel direction (unit): from the camera's upper left and front toward the model.
glm::vec3 keyLightDirection();

/// The light a scene starts with and why, for the message line.
struct InitialLight {
  DirectionalLight light;
  std::string note;  ///< "light from the file: NAME", or empty
};

/// builtin:pyramid keeps `base` (the seed's light, travelling +X); a scene with a file light starts from
/// it (direction, colour, diffuse; ambient too where LightLab's extras gave it); any other scene gets
/// `base` with its direction turned to keyLightDirection().
InitialLight initialLight(const Scene& scene, const DirectionalLight& base);

/// Applies initialLight to `light`; returns the note (empty when there is nothing to say).
std::string applyInitialLight(const Scene& scene, DirectionalLight& light);

}  // namespace lightlab
