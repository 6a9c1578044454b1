#pragma once
// Loads glTF 2.0 (.gltf, .glb) through tinygltf into a Scene, after validating every index and range.
#include <string>

#include "scene.hpp"

namespace lightlab {

struct LoadOptions {
  /// Allow buffer and image URIs that are absolute or climb out of the model's folder.
  bool allowExternalUris = false;
};

/// Loads `source`: a .gltf/.glb path or builtin:NAME. Throws Error("SOURCE: reason") on any invalid
/// input; never crashes, hangs or allocates from an unchecked count. Skipped content (points, lines,
/// undecodable textures) is reported in Scene::warnings.
Scene loadScene(const std::string& source, const LoadOptions& options = {});

/// Loads a .gltf or .glb file (see loadScene).
Scene loadGltf(const std::string& path, const LoadOptions& options = {});

}  // namespace lightlab
