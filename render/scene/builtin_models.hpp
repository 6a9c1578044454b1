#pragma once
// The built-in models: the seed's textured pyramid and procedural shapes with analytic normals.
#include <string>
#include <vector>

#include "scene.hpp"

namespace lightlab {

/// Names accepted after "builtin:".
const std::vector<std::string>& builtinNames();

/// Whether the scene's own normals are exact, so that differences from them are errors: a built-in
/// whose normals are its surface's analytic ones (every built-in but the pyramid, which has none: the
/// cube's and the plane's flat normals are exact), every mesh with its normals. A file's NORMAL is only
/// what its exporter computed. The accuracy report and the error map both ask this.
bool hasExactNormals(const Scene& scene);

/// What builtin:SPEC asks for, known before anything is made: the triangles its count names, drawn
/// once, and half as many vertices (each built-in has about one vertex per two triangles: V = F/2 + 2 for
/// the closed ones, (n+1)^2 for 2n^2 on the grids). Zero without a count (the default sizes are small)
/// or with a malformed one (makeBuiltin refuses it).
MeshCost builtinRequest(const std::string& spec);

/// Makes builtin:NAME or builtin:NAME:TRIANGLES (the procedural shapes at about that many triangles).
/// Throws Error for an unknown name or an unreasonable triangle count.
Scene makeBuiltin(const std::string& spec);

/// A closed, indexed UV sphere of radius 1: one vertex per pole, seam welded, analytic normals,
/// 2 * segments * (rings - 1) triangles.
Mesh makeUvSphere(int rings, int segments);

/// A torus around +Z (facing the default camera) with radii R (ring) and r (tube), analytic normals,
/// 2 * major * minor triangles.
Mesh makeTorus(float R, float r, int major, int minor);

}  // namespace lightlab
