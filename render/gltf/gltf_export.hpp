#pragma once
// Writes the scene with the normals in use and the light as a KHR_lights_punctual directional light.
#include <string>

#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

/// The illuminance (lux) written for a diffuse intensity of 1: the irradiance of pi W/m^2 (at which a
/// white Lambertian surface facing the light reflects a radiance of 1, LightLab's full-white diffuse
/// term) times 683 lm/W, the factor Blender's glTF importer divides lux by. intensity = diffuse x this.
inline constexpr double kLuxPerDiffuse = 683.0 * 3.14159265358979323846;

/// The KHR_lights_punctual intensity (lux) written for LightLab's diffuse intensity, and back.
inline double diffuseToLux(float diffuse) {
  return double(diffuse) * kLuxPerDiffuse;
}
inline float luxToDiffuse(double lux) {
  return float(lux / kLuxPerDiffuse);
}

/// Writes `scene` as a self-contained .gltf (data-URI buffer) or .glb (by extension) with each mesh's
/// normals under settings.normals (vertex order kept for file/vertex modes) and the light as a
/// KHR_lights_punctual directional light whose node's -Z points along the light direction, its
/// intensity diffuseToLux(diffuse); LightLab's exact light (direction, colour, ambient, diffuse) goes in
/// the light's extras.lightlabLight, the whole settings in extras.lightlab. Throws Error(path, reason).
void exportGltf(const std::string& path, const Scene& scene, const Settings& settings);

}  // namespace lightlab
