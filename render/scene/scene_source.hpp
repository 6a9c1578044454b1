#pragma once
// Scene sources as both programs name them: a .gltf/.glb path or builtin:NAME[:TRIANGLES]. Loading one,
// the short name it gives files, and the "WxH" size the programs take beside it.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "error.hpp"
#include "load_budget.hpp"
#include "scene.hpp"

namespace lightlab {

struct LoadOptions {
  /// Allow buffer and image URIs that are absolute or climb out of the model's folder.
  bool allowExternalUris = false;
  /// The most the file (or built-in) may make the load cost.
  LoadBudget budget;
  /// Called once the file is parsed, before its geometry is validated and converted (the longer part
  /// of a load), with what the meshes will need from the shader, one entry per distinct combination.
  /// A prediction: the file may still fail validation. Lets a caller build shaders meanwhile on another
  /// thread. Not called for built-ins or for files that fail to parse.
  std::function<void(const std::vector<ShadingNeeds>&)> onParsed;
  /// Called from the loading thread as the load advances: the fraction done (0..1, never decreasing)
  /// and the stage in words ("parsing", "validating", "converting", "normals").
  std::function<void(float fraction, const char* stage)> onProgress;
  /// Polled during the load; once it reads true the load throws LoadCancelled.
  const std::atomic<bool>* cancel = nullptr;
  /// Threads for the validation and conversion of a file: 0 = choose (two for large models), 1 = the
  /// loading thread alone, 2 = two always. The Scene and any error are the same for every choice.
  unsigned threads = 0;
};

/// What loadScene throws when LoadOptions::cancel was set: not a failure of the file.
struct LoadCancelled : Error {
  using Error::Error;
};

/// Loads `source`: a .gltf/.glb path or builtin:NAME. Throws Error("SOURCE: reason") on any invalid
/// input; never crashes, hangs or allocates from an unchecked count. Skipped content (points, lines,
/// undecodable textures) is reported in Scene::warnings.
Scene loadScene(const std::string& source, const LoadOptions& options = {});

/// A short file-name-safe name for a model source: "builtin:pyramid" -> "pyramid", "a/Duck.glb" -> "Duck".
std::string modelStem(const std::string& source);

/// Parses "WxH" (both 1..maxSize). Returns false on anything else.
bool parseSize(const std::string& text, int maxSize, int& width, int& height);

}  // namespace lightlab
