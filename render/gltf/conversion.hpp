#pragma once
// Internal to the render library: a validated model to LightLab's Scene.
#include <string>

#include "internal.hpp"
#include "gltf/validation.hpp"
#include "scene.hpp"

namespace lightlab::gltf {

/// Converts `validated` (consumed: its checked index lists move into the meshes) into `scene`'s images,
/// materials, meshes and instances of the default scene, appending warnings. Throws Error(path, reason)
/// for what only conversion shows (see ValidatedModel).
void convertModel(const std::string& path, ValidatedModel validated, Scene& scene);

}  // namespace lightlab::gltf
