#pragma once
// Surfaces whose normals are known exactly, tessellated regularly or irregularly at any size, with a
// ray test against the analytic surface: the references the accuracy figures are measured against.
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "enum_names.hpp"
#include "scene.hpp"

namespace lightlab {

/// The analytic surfaces.
enum class SurfaceKind { UvSphere, Icosphere, Torus, Ellipsoid, HeightField, Cylinder };

/// One tessellation of one surface: what builtin:NAME:TRIANGLES[:irregular] names.
struct SurfaceSpec {
  SurfaceKind kind = SurfaceKind::UvSphere;
  long triangles = 20000;  ///< about this many (each surface rounds to its own grid)
  bool irregular = false;  ///< jittered vertices (on the surface) and random diagonal flips
  std::uint64_t seed = 1;  ///< irregular tessellations are the same for the same seed
};

/// Where a ray meets the analytic surface first, in world space.
struct SurfaceHit {
  double t = 0.0;
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  ///< unit, the exact outward normal
};

/// The kinds' table (enum_names.hpp): names as after "builtin:", in the order the report lists them.
EnumTable<SurfaceKind> enumNames(SurfaceKind);
/// Every kind, in the table's order.
const std::vector<SurfaceKind>& surfaceKinds();
/// "uvsphere", "icosphere", "torus", "ellipsoid", "heightfield", "cylinder".
const char* toString(SurfaceKind kind);

/// The mesh: every vertex on the surface, with its exact normal as its NORMAL (the cylinder's rim
/// vertices twice, once per side of the crease). Deterministic for a spec.
Mesh makeSurfaceMesh(const SurfaceSpec& spec);

/// A scene of the mesh at the origin, its source "builtin:NAME:N[:irregular]".
Scene makeSurfaceScene(const SurfaceSpec& spec);

/// The surface a source names, for builtin:uvsphere|icosphere|torus|ellipsoid|heightfield|cylinder[:N]
/// [:irregular] and builtin:sphere[:N] (the UV sphere); nothing for any other source (files, the cube).
std::optional<SurfaceSpec> surfaceForSource(const std::string& source);

/// Whether `name` (the part after "builtin:" up to a colon) is a reference surface makeSurfaceScene
/// builds; builtin_models delegates those.
bool isSurfaceName(const std::string& name);
/// Parses "NAME[:N][:irregular|:regular]"; throws Error on a bad count or suffix.
SurfaceSpec parseSurfaceSpec(const std::string& spec);

/// The first hit of origin + t * dir (t > 0) on the analytic surface, or nothing.
std::optional<SurfaceHit> intersectSurface(SurfaceKind kind, const glm::dvec3& origin, const glm::dvec3& dir);

}  // namespace lightlab
