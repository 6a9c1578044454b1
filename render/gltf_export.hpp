#pragma once
// Writes the scene with the normals in use and the light as a KHR_lights_punctual directional light.
#include <string>

#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

/// Writes `scene` as a self-contained .gltf (data-URI buffer) or .glb (by extension) with each mesh's
/// normals under settings.normals (vertex order kept for file/vertex modes) and the light as a
/// KHR_lights_punctual directional light whose node's -Z points along the light direction; the
/// ambient intensity goes in the light's extras. Throws Error(path, reason).
void exportGltf(const std::string& path, const Scene& scene, const Settings& settings);

}  // namespace lightlab
