#pragma once
// Private to lightlab_render (render/normals*): one triangle's geometry, its weighted contribution to
// each corner under the four weightings, and the normal made from a vertex's summed contributions.
// Inline here because the accumulation kernels, creasing and faceNormals all need them inlined.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>

#include "internal.hpp"
#include "normals.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#if defined(__GNUC__)
#define LIGHTLAB_FORCE_INLINE inline __attribute__((always_inline))
#else
#define LIGHTLAB_FORCE_INLINE inline
#endif

namespace lightlab::normals_detail {

// A triangle is degenerate when the sine of its largest angle is at most 1e-4 (sin^2 <= 1e-8). The
// float cross product of edges meeting at angle t has a relative error of about eps/sin(t), so every
// face kept has a normal good to ~6e-4 rad; faces dropped are thinner than ~1e-4 of their length.
constexpr float kDegenerateSin2 = 1e-8f;
// A vertex whose summed contributions are shorter than 1e-5 of their total magnitude has cancelling
// contributions (or rounding noise only) and gets the fallback normal. Uniform weighting compares
// with one unit contribution, as its contributions are unit vectors.
constexpr float kCancelRel2 = 1e-10f;

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfPi = 1.57079632679490f;

// Edges, squared lengths and the cross product of one triangle. When corner 0 is sharp the cross
// product is taken at the corner opposite the longest edge instead: that corner has the largest angle
// and so the largest sine, which keeps the float cross product accurate for needles whatever their
// vertex order, and makes the degeneracy test a test of the triangle, not of its first corner.
struct TriangleGeometry {
  glm::vec3 e0, e1, e2;  // p1 - p0, p2 - p1, p0 - p2
  float l0, l1, l2;      // their squared lengths
  glm::vec3 n;           // twice the area times the unit normal
  float n2;
  bool valid;
};

inline float dot3(const glm::vec3& a, const glm::vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline glm::vec3 cross3(const glm::vec3& a, const glm::vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Off the hot path: the cross product at the largest angle and the degeneracy test; n2 < 0 means
// degenerate. Small enough to come back in registers.
struct CarefulCross {
  glm::vec3 n;
  float n2;
};

// Takes the triangle by index so the fast path need not keep its corners in memory for the call.
// Static, so each file that calls it has its own copy: the compiler then knows which registers the
// call leaves alone, and the kernels' register allocation stays what it was in one file (an out-of-line
// definition in a .cpp cost the kernels about 20 instructions each).
static inline __attribute__((noinline, noclone)) CarefulCross carefulCross(const glm::vec3* pos,
                                                                           std::uint32_t i0, std::uint32_t i1,
                                                                           std::uint32_t i2) {
  const glm::vec3 p0 = pos[i0], p1 = pos[i1], p2 = pos[i2];
  const glm::vec3 e0 = p1 - p0, e1 = p2 - p1, e2 = p0 - p2;
  const float l0 = dot3(e0, e0), l1 = dot3(e1, e1), l2 = dot3(e2, e2);
  glm::vec3 n = cross3(e2, e0);
  float la = l2, lb = l0;
  if (l0 >= l1 && l0 >= l2) {
    n = cross3(e1, e2);
    la = l1;
    lb = l2;
  } else if (l2 > l1) {
    n = cross3(e0, e1);
    la = l0;
    lb = l1;
  }
  const float n2 = dot3(n, n);
  // Written so that NaN or infinite positions count as degenerate too.
  const bool valid = n2 > kDegenerateSin2 * la * lb && n2 <= std::numeric_limits<float>::max();
  return {n, valid ? n2 : -1.0f};
}

// kAllEdges: also e1 and l1 (angle and Max weights need them).
template <bool kAllEdges>
LIGHTLAB_FORCE_INLINE TriangleGeometry triangleGeometry(const glm::vec3* pos, std::uint32_t i0,
                                                        std::uint32_t i1, std::uint32_t i2) {
  const glm::vec3 p0 = pos[i0], p1 = pos[i1], p2 = pos[i2];
  TriangleGeometry t;
  // Subtracting first keeps the result independent of the distance from the origin (and exact by
  // Sterbenz's lemma when the vertices are within a factor of two of each other per coordinate).
  t.e0 = p1 - p0;
  t.e2 = p0 - p2;
  t.l0 = dot3(t.e0, t.e0);
  t.l2 = dot3(t.e2, t.e2);
  if (kAllEdges) {
    t.e1 = p2 - p1;
    t.l1 = dot3(t.e1, t.e1);
  }
  t.n = cross3(t.e2, t.e0);
  t.n2 = dot3(t.n, t.n);
  t.valid = true;
  // Fast path: corner 0's angle has sin^2 > 1e-4, so its cross product is good to ~1e-5 relative.
  // The comparison is false for NaN, which takes the careful path and is rejected there.
  if (__builtin_expect(!(t.n2 > 1e-4f * t.l0 * t.l2 && t.n2 <= std::numeric_limits<float>::max()), 0)) {
    const CarefulCross c = carefulCross(pos, i0, i1, i2);
    t.n = c.n;
    t.n2 = c.n2;
    t.valid = c.n2 >= 0.0f;
  }
  return t;
}

inline float l1Norm(const glm::vec3& v) {
  return std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z);
}

// atan2(y, x) for y >= 0 without a library call: one division, Abramowitz & Stegun 4.4.49 on [0, 1]
// (|error| <= 2e-8 rad in exact arithmetic) and octant reflection. Evaluated in float, measured
// against double atan2 over [0, pi]: at most 2.9e-7 rad absolute (the rounding of pi - a), 1.7e-7
// relative, so the angle weights are as good as acosf's.
LIGHTLAB_FORCE_INLINE float atan2Positive(float y, float x) {
  const float ax = std::fabs(x);
  const float lo = std::min(ax, y);
  const float hi = std::max(ax, y);
  const float t = hi > 0.0f ? lo / hi : 0.0f;
  const float z = t * t;
  float p = 0.0028662257f;
  p = p * z - 0.0161657367f;
  p = p * z + 0.0429096138f;
  p = p * z - 0.0752896400f;
  p = p * z + 0.1065626393f;
  p = p * z - 0.1420889944f;
  p = p * z + 0.1999355085f;
  p = p * z - 0.3333314528f;
  float a = t + t * z * p;
  if (y > ax) a = kHalfPi - a;
  if (x < 0.0f) a = kPi - a;
  return a;
}

#if defined(__SSE2__)
// The three corner angles at once: atan2(y, x[i]) for y > 0, the same polynomial as atan2Positive
// in four lanes (the fourth unused).
LIGHTLAB_FORCE_INLINE void cornerAngles(float y, float x0, float x1, float x2, float out[4]) {
  const __m128 x = _mm_set_ps(1.0f, x2, x1, x0);
  const __m128 vy = _mm_set1_ps(y);
  const __m128 ax = _mm_andnot_ps(_mm_set1_ps(-0.0f), x);
  const __m128 t = _mm_div_ps(_mm_min_ps(ax, vy), _mm_max_ps(ax, vy));
  const __m128 z = _mm_mul_ps(t, t);
  __m128 p = _mm_set1_ps(0.0028662257f);
  p = _mm_sub_ps(_mm_mul_ps(p, z), _mm_set1_ps(0.0161657367f));
  p = _mm_add_ps(_mm_mul_ps(p, z), _mm_set1_ps(0.0429096138f));
  p = _mm_sub_ps(_mm_mul_ps(p, z), _mm_set1_ps(0.0752896400f));
  p = _mm_add_ps(_mm_mul_ps(p, z), _mm_set1_ps(0.1065626393f));
  p = _mm_sub_ps(_mm_mul_ps(p, z), _mm_set1_ps(0.1420889944f));
  p = _mm_add_ps(_mm_mul_ps(p, z), _mm_set1_ps(0.1999355085f));
  p = _mm_sub_ps(_mm_mul_ps(p, z), _mm_set1_ps(0.3333314528f));
  __m128 a = _mm_add_ps(t, _mm_mul_ps(_mm_mul_ps(t, z), p));
  const __m128 swap = _mm_cmpgt_ps(vy, ax);
  a = _mm_or_ps(_mm_and_ps(swap, _mm_sub_ps(_mm_set1_ps(kHalfPi), a)), _mm_andnot_ps(swap, a));
  const __m128 neg = _mm_cmplt_ps(x, _mm_setzero_ps());
  a = _mm_or_ps(_mm_and_ps(neg, _mm_sub_ps(_mm_set1_ps(kPi), a)), _mm_andnot_ps(neg, a));
  _mm_storeu_ps(out, a);
}
#else
LIGHTLAB_FORCE_INLINE void cornerAngles(float y, float x0, float x1, float x2, float out[4]) {
  out[0] = atan2Positive(y, x0);
  out[1] = atan2Positive(y, x1);
  out[2] = atan2Positive(y, x2);
}
#endif

// The weighted contribution of a valid triangle to its corner k is base * scale[k]: base holds a
// direction (unit or not) and its magnitude (an upper bound within sqrt(3), used only for the
// relative cancellation test), so corners differ only by a scalar.
template <Weighting W>
LIGHTLAB_FORCE_INLINE void faceWeights(const TriangleGeometry& t, glm::vec4& base, float scale[3]) {
  if constexpr (W == Weighting::Uniform) {
    const float len = std::sqrt(t.n2);
    // Divided, not multiplied by 1 / len: the same rounding as the packed path in accumulateFaces.
    base = glm::vec4(t.n.x / len, t.n.y / len, t.n.z / len, 1.0f);
    scale[0] = scale[1] = scale[2] = 1.0f;
  } else if constexpr (W == Weighting::Area) {
    base = glm::vec4(t.n, l1Norm(t.n));
    scale[0] = scale[1] = scale[2] = 1.0f;
  } else if constexpr (W == Weighting::Angle) {
    const float len = std::sqrt(t.n2);
    base = glm::vec4(t.n * (1.0f / len), 1.0f);
    // The corner angle is atan2(|a x b|, a . b); |a x b| is the same at all three corners.
    float a[4];
    cornerAngles(len, -dot3(t.e0, t.e2), -dot3(t.e0, t.e1), -dot3(t.e1, t.e2), a);
    scale[0] = a[0];
    scale[1] = a[1];
    scale[2] = a[2];
  } else {
    // Max: n / (|a|^2 |b|^2) with a, b the corner's edges; one reciprocal serves all three corners.
    const float prod = t.l0 * t.l1 * t.l2;
    if (prod >= std::numeric_limits<float>::min() && prod <= std::numeric_limits<float>::max()) {
      const float r = 1.0f / prod;
      scale[0] = t.l1 * r;
      scale[1] = t.l2 * r;
      scale[2] = t.l0 * r;
    } else {
      // Very small or very large meshes: the triple product leaves float range, the pairs do not.
      scale[0] = static_cast<float>(1.0 / (double(t.l0) * t.l2));
      scale[1] = static_cast<float>(1.0 / (double(t.l0) * t.l1));
      scale[2] = static_cast<float>(1.0 / (double(t.l1) * t.l2));
    }
    base = glm::vec4(t.n, l1Norm(t.n));
  }
}

// m is the summed magnitude of the contributions (the count for uniform weighting, whose contributions
// are unit, so there m = 1 stands for "at least one").
inline glm::vec3 finalizeNormal(const glm::vec3& s, float m) {
  const float len2 = dot3(s, s);
  const float mm = m * m;
  if (len2 > kCancelRel2 * mm && mm >= std::numeric_limits<float>::min() &&
      len2 >= std::numeric_limits<float>::min() && len2 <= std::numeric_limits<float>::max()) {
    return s * (1.0f / std::sqrt(len2));
  }
  // Tiny or huge meshes: dividing by the magnitude first keeps the test free of underflow.
  if (!(m > 0.0f)) return kFallbackNormal;
  const glm::vec3 u = s * (1.0f / m);
  const float ulen2 = dot3(u, u);
  if (!(ulen2 > kCancelRel2) || !(ulen2 <= std::numeric_limits<float>::max())) return kFallbackNormal;
  return u * (1.0f / std::sqrt(ulen2));
}

}  // namespace lightlab::normals_detail
