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
// The direction of `n` with its largest entry 1; identity when it has none.
template <typename M>
glm::mat3 scaledByLargest(const M& n) {
  typename M::value_type largest = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) largest = std::max(largest, std::abs(n[i][j]));
  return (largest > 0 && std::isfinite(largest)) ? glm::mat3(n / largest) : glm::mat3(1.0f);
}

// The inverse transpose equals cofactor(m) / det(m). The cofactor matrix alone points every normal
// the same way up to det's sign, stays finite for singular and extreme scales, and needs no division.
template <typename M>
M cofactorOrWorld(const M& m, NormalMatrixMode mode) {
  if (mode != NormalMatrixMode::InverseTranspose) return m;
  M c;
  c[0] = glm::cross(m[1], m[2]);
  c[1] = glm::cross(m[2], m[0]);
  c[2] = glm::cross(m[0], m[1]);
  return glm::dot(m[0], c[0]) < 0 ? -c : c;
}

/// The matrix that takes normals to world space in `mode` (the inverse transpose or the seed's world).
/// Scaled so its largest entry is 1 (only the direction matters: the shader renormalizes); finite for
/// any finite `world`, singular ones included (identity only when the matrix is all zero).
inline glm::mat3 normalMatrix(const glm::mat4& world, NormalMatrixMode mode) {
  const glm::mat3 m(world);
  float largest = 0.0f;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) largest = std::max(largest, std::abs(m[i][j]));
  // Ordinary scales in float, as always; beyond 2^+-16 in double, where a float cofactor of a 1e20
  // scale (1e40) overflows and one of 1e-20 (1e-40) underflows.
  if (largest >= 0x1p-16f && largest <= 0x1p16f) return scaledByLargest(cofactorOrWorld(m, mode));
  return scaledByLargest(cofactorOrWorld(glm::dmat3(m), mode));
}

}  // namespace lightlab
