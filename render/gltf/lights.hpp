#pragma once
// Internal to the render library: the file's KHR_lights_punctual directional light, read into the Scene.
#include <tiny_gltf.h>

#include <string>

#include "internal.hpp"
#include "scene.hpp"

namespace lightlab::gltf {

/// Sets scene.fileLight from the first directional light placed in the default scene (depth first, in
/// node order): its node's world -Z as the direction, colour, intensity in lux mapped back to a diffuse
/// intensity (gltf_export.hpp), and LightLab's exact values from the light's extras where they still
/// agree with the node. A malformed light is one warning in scene.warnings, never an error.
void importLights(const tinygltf::Model& model, Scene& scene);

}  // namespace lightlab::gltf
