#pragma once
// Loads glTF 2.0 (.gltf, .glb) through tinygltf into a Scene, after validating every index and range.
#include <string>

#include "scene.hpp"
#include "scene_source.hpp"  // LoadOptions; and loadScene for this header's includers

namespace lightlab {

/// Loads a .gltf or .glb file (see loadScene).
Scene loadGltf(const std::string& path, const LoadOptions& options = {});

}  // namespace lightlab
