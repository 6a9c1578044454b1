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
  // Not valid in float, but valid by the same relative test in double: a triangle whose squared sizes
  // leave float range (huge, tiny, or a needle far thinner than float's range). Its weights come from
  // wideWeights instead.
  bool wide;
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
  // Written so that NaN or infinite positions count as degenerate too; a valid n2 is a normal float, so
  // its square root and the unit normal keep full precision.
  const bool valid = n2 > std::max(kDegenerateSin2 * la * lb, std::numeric_limits<float>::min()) &&
                     n2 <= std::numeric_limits<float>::max();
  return {n, valid ? n2 : -1.0f};
}

// A triangle's geometry in double, where no float position's squares or fourth powers over- or
// underflow, so the degeneracy test is the same relative test at any scale.
struct WideGeometry {
  glm::dvec3 e0, e1, e2;
  double l0, l1, l2;
  glm::dvec3 n;  // the cross product at the largest angle, as in carefulCross
  double len;    // |n|
  bool valid;
};

inline WideGeometry wideGeometry(const glm::vec3* pos, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) {
  const glm::dvec3 p0(pos[i0]), p1(pos[i1]), p2(pos[i2]);
  WideGeometry w;
  // Exact: the difference of two floats always fits a double.
  w.e0 = p1 - p0;
  w.e1 = p2 - p1;
  w.e2 = p0 - p2;
  w.l0 = glm::dot(w.e0, w.e0);
  w.l1 = glm::dot(w.e1, w.e1);
  w.l2 = glm::dot(w.e2, w.e2);
  double la = w.l2, lb = w.l0;
  w.n = glm::cross(w.e2, w.e0);
  if (w.l0 >= w.l1 && w.l0 >= w.l2) {
    w.n = glm::cross(w.e1, w.e2);
    la = w.l1;
    lb = w.l2;
  } else if (w.l2 > w.l1) {
    w.n = glm::cross(w.e0, w.e1);
    la = w.l0;
    lb = w.l1;
  }
  const double n2 = glm::dot(w.n, w.n);
  w.len = std::sqrt(n2);
  w.valid = n2 > double(kDegenerateSin2) * la * lb && n2 <= std::numeric_limits<double>::max();
  return w;
}

// Whether a float careful-path rejection was float's range, not the triangle's shape.
static inline __attribute__((noinline, noclone)) bool wideValid(const glm::vec3* pos, std::uint32_t i0,
                                                                std::uint32_t i1, std::uint32_t i2) {
  return wideGeometry(pos, i0, i1, i2).valid;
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
  t.wide = false;
  // Fast path: corner 0's angle has sin^2 > 1e-4, so its cross product is good to ~1e-5 relative, and
  // n2 is a normal float (below FLT_MIN it loses precision: a tiny mesh takes the careful path).
  // The comparison is false for NaN, which takes the careful path and is rejected there.
  if (__builtin_expect(!(t.n2 > std::max(1e-4f * t.l0 * t.l2, std::numeric_limits<float>::min()) &&
                         t.n2 <= std::numeric_limits<float>::max()),
                       0)) {
    const CarefulCross c = carefulCross(pos, i0, i1, i2);
    t.n = c.n;
    t.n2 = c.n2;
    t.valid = c.n2 >= 0.0f;
    if (!t.valid) t.wide = wideValid(pos, i0, i1, i2);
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
// relative cancellation test), so corners differ only by a scalar. Returns false (Max weights only)
// when the weights leave float's normal range: wideWeights then gives them.
template <Weighting W>
LIGHTLAB_FORCE_INLINE bool faceWeights(const TriangleGeometry& t, glm::vec4& base, float scale[3]) {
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
      // Very small or very large meshes: the triple product leaves float range, the pairs may not.
      const double w0 = 1.0 / (double(t.l0) * t.l2), w1 = 1.0 / (double(t.l0) * t.l1),
                   w2 = 1.0 / (double(t.l1) * t.l2);
      const double lo = std::min({w0, w1, w2}), hi = std::max({w0, w1, w2});
      if (!(lo >= std::numeric_limits<float>::min() && hi <= std::numeric_limits<float>::max())) return false;
      scale[0] = static_cast<float>(w0);
      scale[1] = static_cast<float>(w1);
      scale[2] = static_cast<float>(w2);
    }
    base = glm::vec4(t.n, l1Norm(t.n));
  }
  return true;
}

// Whether every component of v, as a float, is finite and either zero or at least FLT_MIN in size:
// a contribution that float holds faithfully.
inline bool fitsFloat(double v) {
  const double a = std::fabs(v);
  return a <= std::numeric_limits<float>::max() && (a == 0.0 || a >= std::numeric_limits<float>::min());
}

// faceWeights for a wide triangle (see TriangleGeometry::wide), computed in double. Uniform and angle
// weights are scale-free and always fit; area and Max weights grow with the mesh's size squared or
// shrink with it, and false means they do not fit a float: the caller then sees a mesh beyond float's
// range (smoothNormals reruns it in a local frame) and drops the contribution.
template <Weighting W>
static inline __attribute__((noinline)) bool wideWeights(const glm::vec3* pos, std::uint32_t i0,
                                                         std::uint32_t i1, std::uint32_t i2, glm::vec4& base,
                                                         float scale[3]) {
  const WideGeometry g = wideGeometry(pos, i0, i1, i2);
  if (!g.valid) return false;
  const glm::dvec3 u = g.n / g.len;
  const glm::vec3 uf(u);
  base = glm::vec4(uf, 1.0f);
  scale[0] = scale[1] = scale[2] = 1.0f;
  if constexpr (W == Weighting::Angle) {
    scale[0] = static_cast<float>(std::atan2(g.len, -glm::dot(g.e0, g.e2)));
    scale[1] = static_cast<float>(std::atan2(g.len, -glm::dot(g.e0, g.e1)));
    scale[2] = static_cast<float>(std::atan2(g.len, -glm::dot(g.e1, g.e2)));
  } else if constexpr (W == Weighting::Area) {
    base = glm::vec4(uf, l1Norm(uf));
    scale[0] = scale[1] = scale[2] = static_cast<float>(g.len);
    return fitsFloat(g.len) && g.len > 0.0;
  } else if constexpr (W == Weighting::Max) {
    base = glm::vec4(uf, l1Norm(uf));
    const double w[3] = {g.len / (g.l0 * g.l2), g.len / (g.l0 * g.l1), g.len / (g.l1 * g.l2)};
    for (int k = 0; k < 3; ++k) {
      if (!fitsFloat(w[k]) || !(w[k] > 0.0)) return false;
      scale[k] = static_cast<float>(w[k]);
    }
  }
  return true;
}

// The contribution of a triangle through whichever of faceWeights and wideWeights applies; false when
// there is none (degenerate) and `unfaithful` set when there would be one that float cannot hold.
template <Weighting W>
LIGHTLAB_FORCE_INLINE bool anyWeights(const glm::vec3* pos, std::uint32_t i0, std::uint32_t i1,
                                      std::uint32_t i2, const TriangleGeometry& t, glm::vec4& base,
                                      float scale[3], bool& unfaithful) {
  if (t.valid && faceWeights<W>(t, base, scale)) return true;
  if (!t.valid && !t.wide) return false;
  if (wideWeights<W>(pos, i0, i1, i2, base, scale)) return true;
  unfaithful = true;
  return false;
}

// A triangle's unit normal (valid or wide), or the fallback.
inline glm::vec3 unitFaceNormal(const glm::vec3* pos, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2,
                                const TriangleGeometry& t) {
  if (t.valid) return t.n * (1.0f / std::sqrt(t.n2));
  if (!t.wide) return kFallbackNormal;
  const WideGeometry g = wideGeometry(pos, i0, i1, i2);
  return glm::vec3(g.n / g.len);
}

// m is the summed magnitude of the contributions (the count for uniform weighting, whose contributions
// are unit, so there m = 1 stands for "at least one").
// fellBack tells whether the result is kFallbackNormal for want of a usable sum (a sum that is +Z
// itself does not count).
inline glm::vec3 finalizeNormal(const glm::vec3& s, float m, bool& fellBack) {
  const float len2 = dot3(s, s);
  const float mm = m * m;
  fellBack = false;
  if (len2 > kCancelRel2 * mm && mm >= std::numeric_limits<float>::min() &&
      len2 >= std::numeric_limits<float>::min() && len2 <= std::numeric_limits<float>::max()) {
    return s * (1.0f / std::sqrt(len2));
  }
  // Tiny or huge meshes: dividing by the magnitude first keeps the test free of underflow.
  fellBack = true;
  if (!(m > 0.0f)) return kFallbackNormal;
  const glm::vec3 u = s * (1.0f / m);
  const float ulen2 = dot3(u, u);
  if (!(ulen2 > kCancelRel2) || !(ulen2 <= std::numeric_limits<float>::max())) return kFallbackNormal;
  fellBack = false;
  return u * (1.0f / std::sqrt(ulen2));
}
inline glm::vec3 finalizeNormal(const glm::vec3& s, float m) {
  bool fellBack;
  return finalizeNormal(s, m, fellBack);
}

}  // namespace lightlab::normals_detail
