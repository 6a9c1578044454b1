#pragma once
// The built-in models: the seed's textured pyramid and procedural shapes with analytic normals.
#include <string>
#include <vector>

#include "scene.hpp"

namespace lightlab {

/// Names accepted after "builtin:".
const std::vector<std::string>& builtinNames();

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
