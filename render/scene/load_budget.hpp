#pragma once
// LoadBudget: the most a model file may make a load cost, checked from its declared sizes before
// anything is allocated, so a small file cannot take gigabytes or minutes.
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

}  // namespace lightlab
