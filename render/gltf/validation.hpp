#pragma once
// Internal to the render library: every check of a parsed model that its conversion relies on.
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "gltf/accessors.hpp"
#include "gltf/load_context.hpp"
#include "internal.hpp"

namespace lightlab::gltf {

/// A parsed model that passed validation: every reference is in range, every accessor's bytes lie in its
/// buffer (read them through `accessors`), the node graph is a forest of bounded depth, and every float
/// is finite except NORMALs (which conversion warns about). Conversion may still fail on what only its
/// arithmetic shows: morphed positions, node transforms, the number of morphed copies.
/// Points into `model`, which must outlive it.
struct ValidatedModel {
  const tinygltf::Model* model = nullptr;
  std::vector<AccessorView> accessors;   // one per model accessor
  std::vector<std::string> accessorUse;  // the first use of each accessor, for messages
  std::vector<int> parent;               // each node's parent, -1 for a root
  // Index lists read and range-checked against their primitive's vertex count, by accessor; the
  // conversion takes them instead of reading them again.
  std::unordered_map<std::size_t, std::vector<std::uint32_t>> checkedIndices;

  /// "accessor N (its first use)", as messages name an accessor.
  std::string accessorLabel(std::size_t i) const;
};

/// Validates `model`, parsed from context.path(); throws Error(path, reason) at the first problem (the
/// same one whether it runs on one thread or two), LoadCancelled once the context's flag is set.
ValidatedModel validateModel(const tinygltf::Model& model, LoadContext& context);

}  // namespace lightlab::gltf
