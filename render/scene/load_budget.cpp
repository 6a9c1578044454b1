#include "load_budget.hpp"

#include "error.hpp"

namespace lightlab {
namespace {

std::string over(const std::string& what, std::uint64_t value, int limit, const char* flag,
                 const char* setting) {
  return what + " " + std::to_string(value) + " is over the budget of " + std::to_string(limit) +
         " (raise it with " + flag + " or the setting " + setting + ")";
}

}  // namespace

void checkLoadBudget(const std::string& source, const MeshCost& cost, const LoadBudget& budget) {
  if (cost.vertices > std::uint64_t(budget.vertices)) {
    throw Error(source, over("the meshes' vertex count (morphed copies included)", cost.vertices,
                             budget.vertices, "--max-vertices", "load.vertices"));
  }
  if (cost.triangles > std::uint64_t(budget.triangles)) {
    throw Error(source, over("the meshes' triangle count (morphed copies included)", cost.triangles,
                             budget.triangles, "--max-triangles", "load.triangles"));
  }
  if (cost.drawnTriangles > std::uint64_t(budget.drawnTriangles)) {
    throw Error(source, over("the triangles drawn a frame (every instance counted)", cost.drawnTriangles,
                             budget.drawnTriangles, "--max-drawn-triangles", "load.drawnTriangles"));
  }
}

}  // namespace lightlab
