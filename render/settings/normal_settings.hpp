#pragma once
// How normals are derived: the normal settings on their own, so that Settings need not see the
// normals code.

namespace lightlab {

/// Where a mesh's normals come from: the file, each flat face, or smoothing over the vertices.
enum class NormalMode { File, Face, Vertex };
/// How each triangle's contribution to its corners' vertex normals is weighted.
enum class Weighting { Uniform, Area, Angle, Max };

/// How normals are derived; a change here (and only here) recomputes them.
struct NormalSettings {
  NormalMode mode = NormalMode::File;  ///< File falls back to Vertex for a mesh without normals
  Weighting weighting = Weighting::Uniform;
  bool weld = false;         ///< merge vertices at the same position before smoothing
  float creaseDeg = 180.0f;  ///< edges whose faces meet at more than this stay sharp; 180 = off
  bool operator==(const NormalSettings&) const = default;
};

}  // namespace lightlab
