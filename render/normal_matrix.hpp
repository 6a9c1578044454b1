#pragma once
// The normal matrix, in one place for the renderer, the accuracy measure and the CPU pixel probe.
// Header-only and free of GL so the UI's probe and the unit tests use the very same function.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "settings.hpp"

namespace lightlab {

/// The matrix that takes normals to world space in `mode` (the inverse transpose or the seed's world).
/// Scaled so its largest entry is 1 (only the direction matters: the shader renormalizes); finite for
/// any finite `world`, singular ones included (identity only when the matrix is all zero).
inline glm::mat3 normalMatrix(const glm::mat4& world, NormalMatrixMode mode) {
  // In double, then scaled by the largest entry: a float cofactor of a 1e20 scale (1e40) overflows and
  // one of 1e-20 (1e-40) underflows.
  const glm::dmat3 m{glm::mat3(world)};
  // The inverse transpose equals cofactor(m) / det(m). The cofactor matrix alone points every normal
  // the same way up to det's sign, stays finite for singular and extreme scales, and needs no division.
  glm::dmat3 n = m;
  if (mode == NormalMatrixMode::InverseTranspose) {
    glm::dmat3 c;
    c[0] = glm::cross(m[1], m[2]);
    c[1] = glm::cross(m[2], m[0]);
    c[2] = glm::cross(m[0], m[1]);
    const double det = glm::dot(m[0], c[0]);
    n = det < 0.0 ? -c : c;
  }
  double largest = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) largest = std::max(largest, std::abs(n[i][j]));
  return (largest > 0.0 && std::isfinite(largest)) ? glm::mat3(n / largest) : glm::mat3(1.0f);
}

}  // namespace lightlab
