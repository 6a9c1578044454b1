#pragma once
// Internal to the render library: what a validated model's meshes will cost once converted, from the
// declared counts alone, against the load budget.
#include <cstdint>
#include <string>

#include "gltf/validation.hpp"
#include "internal.hpp"
#include "load_budget.hpp"

namespace lightlab::gltf {

/// The converted scene's size: every mesh once, plus a morphed copy for each distinct set of node
/// weights, and what the default scene's instances draw.
struct MeshCost {
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  std::uint64_t drawnTriangles = 0;
  /// About the bytes the conversion and the first frame's vertex streams take.
  std::uint64_t bytes() const;
};

MeshCost meshCost(const ValidatedModel& validated);

/// Throws Error(path, reason) naming what is over and its limit.
void checkBudget(const std::string& path, const MeshCost& cost, const LoadBudget& budget);

}  // namespace lightlab::gltf
