#pragma once
// Internal to the render library: one validated triangle primitive to a LightLab Mesh.
#include <string>
#include <vector>

#include "gltf/load_context.hpp"
#include "gltf/validation.hpp"
#include "internal.hpp"
#include "scene.hpp"

namespace lightlab::gltf {

/// Where a conversion reports: the file for errors, the scene's warnings.
struct ConversionOutput {
  const std::string& path;
  std::vector<std::string>& warnings;
};

/// Converts a triangle primitive that has a POSITION, with its morph targets at `weights` (missing
/// ones count as 0). Takes the primitive's index list out of `validated.checkedIndices` when it is
/// there (the first use of the list), otherwise reads it again. Throws Error when morphing makes a
/// position non-finite, LoadCancelled once the context's flag is set. Large primitives are copied on
/// two threads, to the same result.
Mesh convertPrimitive(ValidatedModel& validated, const tinygltf::Primitive& prim,
                      const std::vector<double>& weights, const std::string& where,
                      const ConversionOutput& out, const LoadContext& context);

}  // namespace lightlab::gltf
