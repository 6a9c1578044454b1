#pragma once
// LoadBudget: the most a model file may make a load cost, checked from its declared sizes before
// anything is allocated, so a small file (or a built-in's name) cannot take gigabytes or minutes.
#include <cstdint>
#include <string>

namespace lightlab {

/// Limits on a load; each is a setting (load.*) and an option of lightlab-render (--max-*).
/// The defaults keep a load at or below them under about 2 GB.
struct LoadBudget {
  int textureMB = 512;           ///< decoded texture memory of all images together, in MiB
  int vertices = 1 << 23;        ///< vertices in the scene's meshes, morphed copies included
  int triangles = 1 << 23;       ///< triangles in the scene's meshes, morphed copies included
  int drawnTriangles = 1 << 25;  ///< triangles drawn a frame: every instance of every mesh
  bool operator==(const LoadBudget&) const = default;
};

/// What a load will make: the scene's meshes once each (morphed copies included), and the triangles
/// every instance of them draws a frame.
struct MeshCost {
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  std::uint64_t drawnTriangles = 0;
};

/// Throws Error(source, reason) naming what is over, its count, the limit and how to raise it. The one
/// check for files (from their declared sizes) and built-ins (from the size asked for).
void checkLoadBudget(const std::string& source, const MeshCost& cost, const LoadBudget& budget);

}  // namespace lightlab
