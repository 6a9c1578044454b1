#pragma once
// Internal to the render library: what a validated model's meshes will cost once converted, from the
// declared counts alone, against the load budget.
#include <cstdint>
#include <string>

#include "gltf/validation.hpp"
#include "internal.hpp"
#include "load_budget.hpp"

namespace lightlab::gltf {

/// About the bytes the conversion and the first frame's vertex streams take for `cost`.
std::uint64_t costBytes(const MeshCost& cost);

/// The converted scene's size from the declared counts: every mesh once, plus a morphed copy for each
/// distinct set of node weights, and what the default scene's instances draw.
MeshCost meshCost(const ValidatedModel& validated);

}  // namespace lightlab::gltf
