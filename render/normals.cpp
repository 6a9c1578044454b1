#include "normals.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#if defined(__GNUC__)
#define LIGHTLAB_FORCE_INLINE inline __attribute__((always_inline))
#else
#define LIGHTLAB_FORCE_INLINE inline
#endif

namespace lightlab {
namespace {

// A triangle is degenerate when the sine of its largest angle is at most 1e-4 (sin^2 <= 1e-8). The
// float cross product of edges meeting at angle t has a relative error of about eps/sin(t), so every
// face kept has a normal good to ~6e-4 rad; faces dropped are thinner than ~1e-4 of their length.
constexpr float kDegenerateSin2 = 1e-8f;
// A vertex whose summed contributions are shorter than 1e-5 of their total magnitude has cancelling
// contributions (or rounding noise only) and gets the fallback normal. Uniform weighting compares
// with one unit contribution, as its contributions are unit vectors.
constexpr float kCancelRel2 = 1e-10f;
// Below this many triangles per thread, starting a thread costs more than it saves.
constexpr std::size_t kMinTrianglesPerThread = 100000;
constexpr std::size_t kAutoThreadThreshold = 200000;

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
__attribute__((noinline, noclone)) CarefulCross carefulCross(const glm::vec3* pos, std::uint32_t i0,
                                                             std::uint32_t i1, std::uint32_t i2) {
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

// A contribution to a vertex owned by another thread, applied after the face pass.
struct Spill {
  std::uint32_t v;
  glm::vec4 c;
};

// Sums are (x, y, z, magnitude) so one 16-byte add per corner does both.
struct Accumulator {
  glm::vec4* sum;
  std::uint32_t lo = 0, hi = 0;  // the vertex range this thread owns
  std::vector<Spill>* spill = nullptr;
  std::uint32_t loadLimit = 0;  // corners below this index can be read as 16 bytes (vertexCount - 1)
};

#if defined(__SSE2__)
// Built in registers: assembling the vector through memory would stall store forwarding.
using Packed = __m128;
LIGHTLAB_FORCE_INLINE Packed pack(const glm::vec3& c, float m) {
  return _mm_setr_ps(c.x, c.y, c.z, m);
}
LIGHTLAB_FORCE_INLINE Packed scaled(Packed p, float s) {
  return _mm_mul_ps(p, _mm_set1_ps(s));
}
LIGHTLAB_FORCE_INLINE void add4(glm::vec4& a, Packed b) {
  _mm_storeu_ps(&a.x, _mm_add_ps(_mm_loadu_ps(&a.x), b));
}
LIGHTLAB_FORCE_INLINE glm::vec4 unpack(Packed p) {
  glm::vec4 v;
  _mm_storeu_ps(&v.x, p);
  return v;
}
#else
using Packed = glm::vec4;
LIGHTLAB_FORCE_INLINE Packed pack(const glm::vec3& c, float m) {
  return glm::vec4(c, m);
}
LIGHTLAB_FORCE_INLINE void add4(glm::vec4& a, const Packed& b) {
  a += b;
}
LIGHTLAB_FORCE_INLINE glm::vec4 unpack(const Packed& p) {
  return p;
}
#endif

template <bool kRemap, bool kSplit>
LIGHTLAB_FORCE_INLINE void addCorner(std::uint32_t v, Packed c, const std::uint32_t* remap, glm::vec4* sum,
                                     std::uint32_t lo, std::uint32_t span, Accumulator& acc) {
  const std::uint32_t r = kRemap ? remap[v] : v;
  if (kSplit && r - lo >= span) {
    acc.spill->push_back({r, unpack(c)});
    return;
  }
  add4(sum[r], c);
}

template <Weighting W, bool kRemap, bool kSplit, bool kAllEdges>
LIGHTLAB_FORCE_INLINE void accumulateOne(const glm::vec3* pos, const std::uint32_t* idx,
                                         const std::uint32_t* remap, std::size_t f, glm::vec4* sum,
                                         std::uint32_t lo, std::uint32_t span, Accumulator& acc) {
  const std::uint32_t v0 = idx[3 * f], v1 = idx[3 * f + 1], v2 = idx[3 * f + 2];
  const TriangleGeometry t = triangleGeometry<kAllEdges>(pos, v0, v1, v2);
  if (!t.valid) return;
#if defined(__SSE2__)
  if constexpr (W == Weighting::Uniform) {
    // (n, |n|) / |n| gives the unit normal and the unit count in one division.
    const float len = std::sqrt(t.n2);
    const Packed c4 = _mm_div_ps(_mm_setr_ps(t.n.x, t.n.y, t.n.z, len), _mm_set1_ps(len));
    addCorner<kRemap, kSplit>(v0, c4, remap, sum, lo, span, acc);
    addCorner<kRemap, kSplit>(v1, c4, remap, sum, lo, span, acc);
    addCorner<kRemap, kSplit>(v2, c4, remap, sum, lo, span, acc);
    return;
  }
#endif
  glm::vec4 base;
  float scale[3];
  faceWeights<W>(t, base, scale);
  const Packed b4 = pack(glm::vec3(base), base.w);
  if constexpr (W == Weighting::Uniform || W == Weighting::Area) {
    addCorner<kRemap, kSplit>(v0, b4, remap, sum, lo, span, acc);
    addCorner<kRemap, kSplit>(v1, b4, remap, sum, lo, span, acc);
    addCorner<kRemap, kSplit>(v2, b4, remap, sum, lo, span, acc);
  } else {
    addCorner<kRemap, kSplit>(v0, scaled(b4, scale[0]), remap, sum, lo, span, acc);
    addCorner<kRemap, kSplit>(v1, scaled(b4, scale[1]), remap, sum, lo, span, acc);
    addCorner<kRemap, kSplit>(v2, scaled(b4, scale[2]), remap, sum, lo, span, acc);
  }
}

#if defined(__SSE2__)
// Four triangles (12 corners from ix) in four lanes, for uniform, area and Max weights: the same
// operations in the same order as triangleGeometry's fast path and faceWeights, so the sums are
// bit-identical to the one-triangle path. Returns false, having added nothing, when a corner's
// position cannot be read as 16 bytes or a triangle needs the careful path (or Max's wide range);
// the caller then takes the four one at a time.
template <Weighting W, bool kRemap, bool kSplit>
LIGHTLAB_FORCE_INLINE bool accumulateFour(const glm::vec3* pos, const std::uint32_t* ix,
                                          const std::uint32_t* remap, glm::vec4* sum, std::uint32_t lo,
                                          std::uint32_t span, Accumulator& acc) {
  const __m128i bias = _mm_set1_epi32(std::numeric_limits<std::int32_t>::min());
  const __m128i limit = _mm_xor_si128(_mm_set1_epi32(static_cast<std::int32_t>(acc.loadLimit)), bias);
  const __m128i q0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ix));
  const __m128i q1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ix + 4));
  const __m128i q2 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ix + 8));
  const __m128i inRange = _mm_and_si128(_mm_and_si128(_mm_cmplt_epi32(_mm_xor_si128(q0, bias), limit),
                                                      _mm_cmplt_epi32(_mm_xor_si128(q1, bias), limit)),
                                        _mm_cmplt_epi32(_mm_xor_si128(q2, bias), limit));
  if (_mm_movemask_epi8(inRange) != 0xFFFF) return false;
  // Split without a remap: when all twelve corners are this thread's (all but the groups near a
  // chunk boundary), one test here replaces twelve in addCorner; otherwise the one-face path spills.
  constexpr bool kCornerTests = kSplit && kRemap;
  if constexpr (kSplit && !kRemap) {
    const __m128i base = _mm_set1_epi32(static_cast<std::int32_t>(lo));
    const __m128i width = _mm_xor_si128(_mm_set1_epi32(static_cast<std::int32_t>(span)), bias);
    auto own = [&](__m128i q) { return _mm_cmplt_epi32(_mm_xor_si128(_mm_sub_epi32(q, base), bias), width); };
    if (_mm_movemask_epi8(_mm_and_si128(_mm_and_si128(own(q0), own(q1)), own(q2))) != 0xFFFF) return false;
  }
  auto load = [&](int k) { return _mm_loadu_ps(&pos[ix[k]].x); };
  __m128 ax = load(0), ay = load(3), az = load(6), aw = load(9);
  __m128 bx = load(1), by = load(4), bz = load(7), bw = load(10);
  __m128 cx = load(2), cy = load(5), cz = load(8), cw = load(11);
  _MM_TRANSPOSE4_PS(ax, ay, az, aw);
  _MM_TRANSPOSE4_PS(bx, by, bz, bw);
  _MM_TRANSPOSE4_PS(cx, cy, cz, cw);
  const __m128 e0x = _mm_sub_ps(bx, ax), e0y = _mm_sub_ps(by, ay), e0z = _mm_sub_ps(bz, az);
  const __m128 e2x = _mm_sub_ps(ax, cx), e2y = _mm_sub_ps(ay, cy), e2z = _mm_sub_ps(az, cz);
  auto dot = [](__m128 x0, __m128 y0, __m128 z0, __m128 x1, __m128 y1, __m128 z1) {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(x0, x1), _mm_mul_ps(y0, y1)), _mm_mul_ps(z0, z1));
  };
  const __m128 l0 = dot(e0x, e0y, e0z, e0x, e0y, e0z);
  const __m128 l2 = dot(e2x, e2y, e2z, e2x, e2y, e2z);
  const __m128 nx = _mm_sub_ps(_mm_mul_ps(e2y, e0z), _mm_mul_ps(e2z, e0y));
  const __m128 ny = _mm_sub_ps(_mm_mul_ps(e2z, e0x), _mm_mul_ps(e2x, e0z));
  const __m128 nz = _mm_sub_ps(_mm_mul_ps(e2x, e0y), _mm_mul_ps(e2y, e0x));
  const __m128 n2 = dot(nx, ny, nz, nx, ny, nz);
  const __m128 fltMax = _mm_set1_ps(std::numeric_limits<float>::max());
  __m128 fast = _mm_and_ps(_mm_cmpgt_ps(n2, _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(1e-4f), l0), l2)),
                           _mm_cmple_ps(n2, fltMax));
  __m128 s0, s1, s2;
  if constexpr (W == Weighting::Max) {
    const __m128 e1x = _mm_sub_ps(cx, bx), e1y = _mm_sub_ps(cy, by), e1z = _mm_sub_ps(cz, bz);
    const __m128 l1 = dot(e1x, e1y, e1z, e1x, e1y, e1z);
    const __m128 prod = _mm_mul_ps(_mm_mul_ps(l0, l1), l2);
    fast = _mm_and_ps(fast, _mm_and_ps(_mm_cmpge_ps(prod, _mm_set1_ps(std::numeric_limits<float>::min())),
                                       _mm_cmple_ps(prod, fltMax)));
    const __m128 r = _mm_div_ps(_mm_set1_ps(1.0f), prod);
    s0 = _mm_mul_ps(l1, r);
    s1 = _mm_mul_ps(l2, r);
    s2 = _mm_mul_ps(l0, r);
  }
  if (_mm_movemask_ps(fast) != 0xF) return false;
  __m128 w;
  __m128 ux = nx, uy = ny, uz = nz;
  if constexpr (W == Weighting::Uniform) {
    const __m128 len = _mm_sqrt_ps(n2);
    ux = _mm_div_ps(nx, len);
    uy = _mm_div_ps(ny, len);
    uz = _mm_div_ps(nz, len);
    w = _mm_div_ps(len, len);
  } else {
    const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
    w = _mm_add_ps(_mm_add_ps(_mm_and_ps(nx, absMask), _mm_and_ps(ny, absMask)), _mm_and_ps(nz, absMask));
  }
  _MM_TRANSPOSE4_PS(ux, uy, uz, w);
  const __m128 rows[4] = {ux, uy, uz, w};
  if constexpr (W == Weighting::Max) {
    alignas(16) float t0[4], t1[4], t2[4];
    _mm_store_ps(t0, s0);
    _mm_store_ps(t1, s1);
    _mm_store_ps(t2, s2);
    for (int j = 0; j < 4; ++j) {
      addCorner<kRemap, kCornerTests>(ix[3 * j], scaled(rows[j], t0[j]), remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 1], scaled(rows[j], t1[j]), remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 2], scaled(rows[j], t2[j]), remap, sum, lo, span, acc);
    }
  } else {
    for (int j = 0; j < 4; ++j) {
      addCorner<kRemap, kCornerTests>(ix[3 * j], rows[j], remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 1], rows[j], remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 2], rows[j], remap, sum, lo, span, acc);
    }
  }
  return true;
}
#endif

template <Weighting W, bool kRemap, bool kSplit>
void accumulateFaces(const glm::vec3* pos, const std::uint32_t* idx, const std::uint32_t* remap,
                     std::size_t f0, std::size_t f1, Accumulator& acc) {
  glm::vec4* sum = acc.sum;
  const std::uint32_t lo = acc.lo, span = acc.hi - acc.lo;
  constexpr bool kAllEdges = W == Weighting::Angle || W == Weighting::Max;
  std::size_t f = f0;
#if defined(__SSE2__)
  if constexpr (W != Weighting::Angle) {
    for (; f + 4 <= f1; f += 4) {
      if (__builtin_expect(accumulateFour<W, kRemap, kSplit>(pos, idx + 3 * f, remap, sum, lo, span, acc), 1))
        continue;
      for (std::size_t g = f; g < f + 4; ++g)
        accumulateOne<W, kRemap, kSplit, kAllEdges>(pos, idx, remap, g, sum, lo, span, acc);
    }
  }
#endif
  for (; f < f1; ++f) accumulateOne<W, kRemap, kSplit, kAllEdges>(pos, idx, remap, f, sum, lo, span, acc);
}
using AccumulateFn = void (*)(const glm::vec3*, const std::uint32_t*, const std::uint32_t*, std::size_t,
                              std::size_t, Accumulator&);

template <Weighting W>
AccumulateFn pickAccumulate(bool remap, bool split) {
  if (remap) return split ? accumulateFaces<W, true, true> : accumulateFaces<W, true, false>;
  return split ? accumulateFaces<W, false, true> : accumulateFaces<W, false, false>;
}

AccumulateFn pickAccumulate(Weighting w, bool remap, bool split) {
  switch (w) {
    case Weighting::Uniform:
      return pickAccumulate<Weighting::Uniform>(remap, split);
    case Weighting::Area:
      return pickAccumulate<Weighting::Area>(remap, split);
    case Weighting::Angle:
      return pickAccumulate<Weighting::Angle>(remap, split);
    case Weighting::Max:
      break;
  }
  return pickAccumulate<Weighting::Max>(remap, split);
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

// out[v] = finalizeNormal(acc[remap[v]]) for v in [lo, hi). Four vertices at a time: when all four
// take finalizeNormal's first branch the same operations run in four lanes (identical results);
// otherwise those four go through finalizeNormal itself. Writes nothing outside [lo, hi).
template <bool kRemap>
void finalizeRange(const glm::vec4* acc, const std::uint32_t* remap, glm::vec3* out, std::uint32_t lo,
                   std::uint32_t hi) {
  std::uint32_t v = lo;
#if defined(__SSE2__)
  const __m128 cancel = _mm_set1_ps(kCancelRel2);
  const __m128 tiny = _mm_set1_ps(std::numeric_limits<float>::min());
  const __m128 huge = _mm_set1_ps(std::numeric_limits<float>::max());
  const __m128 one = _mm_set1_ps(1.0f);
  for (; v + 4 <= hi; v += 4) {
    __m128 r0 = _mm_loadu_ps(&acc[kRemap ? remap[v] : v].x);
    __m128 r1 = _mm_loadu_ps(&acc[kRemap ? remap[v + 1] : v + 1].x);
    __m128 r2 = _mm_loadu_ps(&acc[kRemap ? remap[v + 2] : v + 2].x);
    __m128 r3 = _mm_loadu_ps(&acc[kRemap ? remap[v + 3] : v + 3].x);
    __m128 x = r0, y = r1, z = r2, m = r3;
    _MM_TRANSPOSE4_PS(x, y, z, m);
    const __m128 len2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z));
    const __m128 mm = _mm_mul_ps(m, m);
    const __m128 ok =
        _mm_and_ps(_mm_and_ps(_mm_cmpgt_ps(len2, _mm_mul_ps(cancel, mm)), _mm_cmpge_ps(mm, tiny)),
                   _mm_and_ps(_mm_cmpge_ps(len2, tiny), _mm_cmple_ps(len2, huge)));
    if (_mm_movemask_ps(ok) != 0xF) {
      for (std::uint32_t k = 0; k < 4; ++k) {
        const glm::vec4& s = acc[kRemap ? remap[v + k] : v + k];
        out[v + k] = finalizeNormal(glm::vec3(s), s.w);
      }
      continue;
    }
    const __m128 inv = _mm_div_ps(one, _mm_sqrt_ps(len2));
    r0 = _mm_mul_ps(r0, _mm_shuffle_ps(inv, inv, _MM_SHUFFLE(0, 0, 0, 0)));
    r1 = _mm_mul_ps(r1, _mm_shuffle_ps(inv, inv, _MM_SHUFFLE(1, 1, 1, 1)));
    r2 = _mm_mul_ps(r2, _mm_shuffle_ps(inv, inv, _MM_SHUFFLE(2, 2, 2, 2)));
    r3 = _mm_mul_ps(r3, _mm_shuffle_ps(inv, inv, _MM_SHUFFLE(3, 3, 3, 3)));
    // Each 16-byte store spills one float into the next vertex, which the next store overwrites;
    // the last vertex is stored as 8 + 4 bytes.
    float* o = &out[v].x;
    _mm_storeu_ps(o, r0);
    _mm_storeu_ps(o + 3, r1);
    _mm_storeu_ps(o + 6, r2);
    _mm_storel_pi(reinterpret_cast<__m64*>(o + 9), r3);
    _mm_store_ss(o + 11, _mm_movehl_ps(r3, r3));
  }
#endif
  for (; v < hi; ++v) {
    const glm::vec4& s = acc[kRemap ? remap[v] : v];
    out[v] = finalizeNormal(glm::vec3(s), s.w);
  }
}

// Working memory kept per thread between calls. A fresh multi-megabyte block costs a page fault per
// 4 KiB on first touch (about as much as the normals themselves at 1M triangles); a recompute after
// a settings change reuses the block instead. It grows to the largest mesh seen and is never shrunk.
class Scratch {
 public:
  void* get(std::size_t bytes) {
    if (bytes > m_size) {
      m_data.reset(new unsigned char[bytes]);
      m_size = bytes;
    }
    return m_data.get();
  }

 private:
  std::unique_ptr<unsigned char[]> m_data;
  std::size_t m_size = 0;
};

thread_local Scratch t_accumulatorScratch;
thread_local Scratch t_weldScratch;

// Spin-then-yield barrier: the phases are milliseconds long, so a condition variable's wake-up
// latency would be the larger cost.
class SpinBarrier {
 public:
  explicit SpinBarrier(unsigned n) : m_count(n) {}
  void arriveAndWait() {
    const unsigned gen = m_generation.load(std::memory_order_acquire);
    if (m_waiting.fetch_add(1, std::memory_order_acq_rel) + 1 == m_count) {
      m_waiting.store(0, std::memory_order_relaxed);
      m_generation.fetch_add(1, std::memory_order_acq_rel);
      return;
    }
    while (m_generation.load(std::memory_order_acquire) == gen) std::this_thread::yield();
  }

 private:
  const unsigned m_count;
  std::atomic<unsigned> m_waiting{0};
  std::atomic<unsigned> m_generation{0};
};

// Worker threads started on first use, parked on a condition variable between calls and joined at
// exit: starting a thread per call cost about as much as a tenth of the work at 1M triangles. One
// call at a time uses the pool (others start threads of their own, as before the pool). The spill
// lists live here too, so their storage is reused from call to call.
class WorkerPool {
 public:
  using Fn = void (*)(void*, unsigned);

  static WorkerPool& instance() {
    static WorkerPool pool;
    return pool;
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_stop = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_workers) t.join();
  }

  /// Whether the calling thread may use the pool; if so it must call run() and then release().
  bool acquire() { return m_inUse.try_lock(); }
  void release() { m_inUse.unlock(); }
  std::vector<std::vector<Spill>>& spills(unsigned n) {
    if (m_spills.size() < n) m_spills.resize(n);
    return m_spills;
  }
  /// fn(ctx, t) for t in [0, n): t = 0 on the caller, the others on workers; returns when all are done.
  void run(unsigned n, Fn fn, void* ctx) {
    while (m_workers.size() + 1 < n) {
      const unsigned id = static_cast<unsigned>(m_workers.size()) + 1;
      m_workers.emplace_back([this, id] { loop(id); });
    }
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_fn = fn;
      m_ctx = ctx;
      m_n = n;
      m_pending.store(static_cast<unsigned>(m_workers.size()), std::memory_order_relaxed);
      ++m_generation;
    }
    m_wake.notify_all();
    fn(ctx, 0);
    // The workers finish within microseconds of the caller (the work is split evenly), so waiting
    // on a futex would add its wake-up latency to every call.
    while (m_pending.load(std::memory_order_acquire) != 0) std::this_thread::yield();
  }

 private:
  void loop(unsigned id) {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(m_mutex);
    for (;;) {
      m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
      if (m_stop) return;
      seen = m_generation;
      const Fn fn = m_fn;
      void* const ctx = m_ctx;
      const unsigned n = m_n;
      lock.unlock();
      if (id < n) fn(ctx, id);
      lock.lock();
      m_pending.fetch_sub(1, std::memory_order_acq_rel);
    }
  }

  std::mutex m_inUse;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::vector<std::thread> m_workers;
  std::vector<std::vector<Spill>> m_spills;
  Fn m_fn = nullptr;
  void* m_ctx = nullptr;
  unsigned m_n = 0;
  std::atomic<unsigned> m_pending{0};
  std::uint64_t m_generation = 0;
  bool m_stop = false;
};

unsigned chooseThreads(std::size_t triangles, unsigned requested) {
  unsigned t = requested;
  if (t == 0) {
    if (triangles < kAutoThreadThreshold) return 1;
    t = std::max(1u, std::thread::hardware_concurrency());
    t = std::min<std::size_t>(t, std::max<std::size_t>(1, triangles / kMinTrianglesPerThread));
  }
  // Never more threads than chunks of a reasonable size, and never absurd counts.
  t = static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(1, triangles / 4096)));
  return std::min(t, 64u);
}

// Vertex ranges owned by each thread, derived from the vertices the triangle chunks touch. Returns
// false if the index order has too little locality for the split to pay (most corners would spill).
bool splitVertexRanges(const std::uint32_t* idx, const std::uint32_t* remap, std::size_t triangles,
                       std::uint32_t vertexCount, unsigned threads, std::vector<std::uint32_t>& bounds) {
  auto vert = [&](std::size_t corner) { return remap ? remap[idx[corner]] : idx[corner]; };
  bounds.assign(threads + 1, 0);
  bounds[threads] = vertexCount;
  for (unsigned t = 1; t < threads; ++t) {
    const std::size_t end = triangles * t / threads;
    const std::size_t begin = end > 32 ? end - 32 : 0;
    std::uint32_t hi = 0;
    for (std::size_t c = 3 * begin; c < 3 * end; ++c) hi = std::max(hi, vert(c));
    bounds[t] = std::min(vertexCount, std::max(bounds[t - 1], hi + 1));
  }
  std::size_t outside = 0, sampled = 0;
  for (unsigned t = 0; t < threads; ++t) {
    const std::size_t f0 = triangles * t / threads, f1 = triangles * (t + 1) / threads;
    const std::size_t step = std::max<std::size_t>(1, (f1 - f0) / 256);
    for (std::size_t f = f0; f < f1; f += step) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = vert(3 * f + k);
        outside += v < bounds[t] || v >= bounds[t + 1];
        ++sampled;
      }
    }
  }
  return outside * 20 <= sampled;  // at most 5% of corners spill
}

// Vertex normals, optionally accumulated over welded groups (remap[v] = the group's representative,
// remap[r] == r); every vertex gets its representative's normal.
void smoothNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                   const std::uint32_t* remap, Weighting weighting, unsigned requestedThreads,
                   std::vector<glm::vec3>& out) {
  const std::size_t vertexCount = positions.size();
  const std::size_t triangles = indices.size() / 3;
  if (vertexCount == 0) {
    out.clear();
    return;
  }
  const auto V = static_cast<std::uint32_t>(vertexCount);
  // Not value-initialised: each thread zeroes the range it owns, so the first touch is its own.
  glm::vec4* const acc = static_cast<glm::vec4*>(t_accumulatorScratch.get(sizeof(glm::vec4) * vertexCount));

  unsigned threads = chooseThreads(triangles, requestedThreads);
  std::vector<std::uint32_t> bounds;
  if (threads > 1 && !splitVertexRanges(indices.data(), remap, triangles, V, threads, bounds)) threads = 1;
  if (threads == 1) bounds = {0, V};

  const AccumulateFn accumulate = pickAccumulate(weighting, remap != nullptr, threads > 1);
  WorkerPool* pool = nullptr;
  if (threads > 1 && WorkerPool::instance().acquire()) pool = &WorkerPool::instance();
  std::vector<std::vector<Spill>> localSpills;
  if (threads > 1 && !pool) localSpills.resize(threads);
  std::vector<std::vector<Spill>>& spills = pool ? pool->spills(threads) : localSpills;
  SpinBarrier barrier(threads);

  auto work = [&](unsigned t) {
    // Zeroing (and page-faulting) a new result overlaps the other threads' face passes; they touch
    // it only after the barrier.
    if (t == 0) out.resize(vertexCount);
    const std::uint32_t lo = bounds[t], hi = bounds[t + 1];
    std::memset(static_cast<void*>(acc + lo), 0, sizeof(glm::vec4) * (hi - lo));
    Accumulator a{acc, lo, hi, threads > 1 ? &spills[t] : nullptr, V - 1};
    if (threads > 1) {
      spills[t].clear();
      spills[t].reserve(4096);
    }
    accumulate(positions.data(), indices.data(), remap, triangles * t / threads,
               triangles * (t + 1) / threads, a);
    if (threads > 1) {
      barrier.arriveAndWait();
      // In thread order, so the result does not depend on scheduling.
      for (unsigned s = 0; s < threads; ++s) {
        if (s == t) continue;
        for (const Spill& sp : spills[s]) {
          if (sp.v >= lo && sp.v < hi) acc[sp.v] += sp.c;
        }
      }
      // A welded vertex may read a representative in another thread's range.
      if (remap) barrier.arriveAndWait();
    }
    if (remap)
      finalizeRange<true>(acc, remap, out.data(), lo, hi);
    else
      finalizeRange<false>(acc, remap, out.data(), lo, hi);
  };

  if (threads == 1) {
    work(0);
    return;
  }
  if (pool) {
    pool->run(
        threads, [](void* w, unsigned t) { (*static_cast<decltype(work)*>(w))(t); }, &work);
    pool->release();
    return;
  }
  std::vector<std::thread> started;
  started.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) started.emplace_back(work, t);
  work(0);
  for (std::thread& th : started) th.join();
}

inline std::uint32_t canonicalBits(float f) {
  // +0 and -0 weld; every other value compares by its bit pattern.
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b == 0x80000000u ? 0u : b;
}

inline std::uint32_t hashPosition(const glm::vec3& p) {
  std::uint32_t h = canonicalBits(p.x) * 0x9E3779B1u;
  h ^= canonicalBits(p.y) * 0x85EBCA77u;
  h = (h << 13) | (h >> 19);
  h ^= canonicalBits(p.z) * 0xC2B2AE3Du;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  return h;
}

inline bool samePosition(const glm::vec3& a, const glm::vec3& b) {
  return canonicalBits(a.x) == canonicalBits(b.x) && canonicalBits(a.y) == canonicalBits(b.y) &&
         canonicalBits(a.z) == canonicalBits(b.z);
}

// Normals per corner with a crease angle: each corner sums the contributions of the faces around its
// (welded) vertex whose normal is within the crease angle of its own face's.
template <Weighting W>
void creasedCornerNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                          const std::vector<std::uint32_t>& rep, float cosCrease,
                          std::vector<glm::vec3>& cornerNormal) {
  const std::size_t triangles = indices.size() / 3;
  const std::size_t corners = 3 * triangles;
  std::vector<glm::vec3> unit(triangles, glm::vec3(0.0f));
  std::vector<glm::vec3> contrib(corners, glm::vec3(0.0f));
  std::vector<float> contribMag(corners, 0.0f);
  std::vector<unsigned char> valid(triangles, 0);
  for (std::size_t f = 0; f < triangles; ++f) {
    const TriangleGeometry t =
        triangleGeometry<true>(positions.data(), indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]);
    if (!t.valid) continue;
    valid[f] = 1;
    unit[f] = t.n * (1.0f / std::sqrt(t.n2));
    glm::vec4 base;
    float scale[3];
    faceWeights<W>(t, base, scale);
    for (int k = 0; k < 3; ++k) {
      contrib[3 * f + k] = glm::vec3(base) * scale[k];
      contribMag[3 * f + k] = base.w * scale[k];
    }
  }
  // Corners around each representative vertex, in corner order (CSR).
  std::vector<std::uint32_t> start(positions.size() + 1, 0);
  for (std::size_t c = 0; c < corners; ++c) ++start[rep[indices[c]] + 1];
  for (std::size_t v = 0; v < positions.size(); ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::uint32_t> around(corners);
  for (std::size_t c = 0; c < corners; ++c) around[fill[rep[indices[c]]]++] = static_cast<std::uint32_t>(c);

  cornerNormal.resize(corners);
  for (std::size_t r = 0; r < positions.size(); ++r) {
    // Faces with (within 1e-6 rad) the same normal select the same neighbours, so a run of them (a
    // flat fan, a cylinder cap) is summed once: linear instead of quadratic in the fan size. The
    // reused set differs from the exact one at most by a face lying within 1e-6 rad of the crease
    // angle, and equal normals then deduplicate into one vertex.
    bool haveLast = false;
    glm::vec3 lastUnit(0.0f), lastNormal(0.0f);
    for (std::uint32_t k = start[r]; k < start[r + 1]; ++k) {
      const std::uint32_t c = around[k];
      const std::size_t f = c / 3;
      const glm::vec3 d = unit[f] - lastUnit;
      if (haveLast && valid[f] && dot3(d, d) <= 1e-12f && dot3(unit[f], lastUnit) >= cosCrease) {
        cornerNormal[c] = lastNormal;
        continue;
      }
      glm::vec3 s(0.0f);
      float m = 0.0f;
      for (std::uint32_t k2 = start[r]; k2 < start[r + 1]; ++k2) {
        const std::uint32_t c2 = around[k2];
        const std::size_t g = c2 / 3;
        // A degenerate face has no direction of its own: its corners take the full smooth normal.
        if (valid[f] && g != f && dot3(unit[f], unit[g]) < cosCrease) continue;
        s += contrib[c2];
        m += contribMag[c2];
      }
      cornerNormal[c] = finalizeNormal(s, m);
      haveLast = valid[f];
      lastUnit = unit[f];
      lastNormal = cornerNormal[c];
    }
  }
}

glm::vec2 texcoordOf(const Mesh& mesh, std::uint32_t v) {
  return mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[v];
}

void copyIndexedStreams(const Mesh& mesh, const std::vector<glm::vec3>& normals, ShadedMesh& out) {
  // Reserved and appended rather than resized: a resize would zero 32 bytes per vertex first.
  out.vertices.reserve(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    out.vertices.push_back({mesh.positions[v], texcoordOf(mesh, static_cast<std::uint32_t>(v)), normals[v]});
  }
  out.colors = mesh.colors;
  out.indices = mesh.indices;
}

}  // namespace

std::vector<glm::vec3> faceNormals(const std::vector<glm::vec3>& positions,
                                   const std::vector<std::uint32_t>& indices) {
  const std::size_t triangles = indices.size() / 3;
  std::vector<glm::vec3> out(triangles);
  for (std::size_t f = 0; f < triangles; ++f) {
    const TriangleGeometry t =
        triangleGeometry<true>(positions.data(), indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]);
    out[f] = t.valid ? t.n * (1.0f / std::sqrt(t.n2)) : kFallbackNormal;
  }
  return out;
}

void vertexNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                   Weighting weighting, std::vector<glm::vec3>& out, unsigned threads) {
  smoothNormals(positions, indices, nullptr, weighting, threads, out);
}

std::vector<glm::vec3> vertexNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<std::uint32_t>& indices, Weighting weighting,
                                     unsigned threads) {
  std::vector<glm::vec3> out;
  vertexNormals(positions, indices, weighting, out, threads);
  return out;
}

void weldedVertexNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                         Weighting weighting, std::vector<glm::vec3>& out, unsigned threads) {
  const std::vector<std::uint32_t> rep = weldMap(positions);
  smoothNormals(positions, indices, rep.data(), weighting, threads, out);
}

std::vector<glm::vec3> weldedVertexNormals(const std::vector<glm::vec3>& positions,
                                           const std::vector<std::uint32_t>& indices, Weighting weighting,
                                           unsigned threads) {
  std::vector<glm::vec3> out;
  weldedVertexNormals(positions, indices, weighting, out, threads);
  return out;
}

std::vector<std::uint32_t> weldMap(const std::vector<glm::vec3>& positions) {
  const std::size_t n = positions.size();
  std::vector<std::uint32_t> map(n);
  if (n == 0) return map;
  std::size_t cap = 16;
  while (cap < 2 * n) cap *= 2;
  const std::size_t mask = cap - 1;
  // Slots hold (hash, index + 1) so most probes settle without touching the positions.
  struct Slot {
    std::uint32_t hash;
    std::uint32_t index1;
  };
  Slot* const table = static_cast<Slot*>(t_weldScratch.get(sizeof(Slot) * cap));
  std::memset(static_cast<void*>(table), 0, sizeof(Slot) * cap);
  // Hashes are computed a few vertices ahead so each slot's cache line is prefetched before use.
  constexpr std::size_t kAhead = 16;
  std::uint32_t ring[kAhead];
  for (std::size_t i = 0; i < std::min(n, kAhead); ++i) {
    ring[i] = hashPosition(positions[i]);
    __builtin_prefetch(&table[ring[i] & mask]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t h = ring[i % kAhead];
    if (i + kAhead < n) {
      const std::uint32_t ha = hashPosition(positions[i + kAhead]);
      ring[(i + kAhead) % kAhead] = ha;
      __builtin_prefetch(&table[ha & mask]);
    }
    std::size_t s = h & mask;
    for (;;) {
      Slot& slot = table[s];
      if (slot.index1 == 0) {
        slot = {h, static_cast<std::uint32_t>(i + 1)};
        map[i] = static_cast<std::uint32_t>(i);
        break;
      }
      if (slot.hash == h && samePosition(positions[slot.index1 - 1], positions[i])) {
        map[i] = slot.index1 - 1;
        break;
      }
      s = (s + 1) & mask;
    }
  }
  return map;
}

ShadedMesh buildShadedMesh(const Mesh& mesh, const NormalSettings& settings) {
  ShadedMesh out;
  NormalMode mode = settings.mode;
  if (mode == NormalMode::File && mesh.normals.size() != mesh.positions.size()) mode = NormalMode::Vertex;
  out.mode = mode;

  if (mode == NormalMode::File) {
    // Renormalized straight into the streams; a zero or non-finite normal is marked zero and repaired
    // from the computed vertex normal, which is computed only if there is one.
    out.vertices.reserve(mesh.positions.size());
    bool repair = false;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3 n = mesh.normals[v];
      const float len2 = dot3(n, n);
      const bool usable = len2 > 0.0f && len2 <= std::numeric_limits<float>::max();
      repair |= !usable;
      out.vertices.push_back({mesh.positions[v], texcoordOf(mesh, static_cast<std::uint32_t>(v)),
                              usable ? n * (1.0f / std::sqrt(len2)) : glm::vec3(0.0f)});
    }
    if (repair) {
      const std::vector<glm::vec3> computed = vertexNormals(mesh.positions, mesh.indices, settings.weighting);
      for (std::size_t v = 0; v < out.vertices.size(); ++v)
        if (out.vertices[v].m_normal == glm::vec3(0.0f)) out.vertices[v].m_normal = computed[v];
    }
    out.colors = mesh.colors;
    out.indices = mesh.indices;
    return out;
  }

  if (mode == NormalMode::Face) {
    const std::vector<glm::vec3> fn = faceNormals(mesh.positions, mesh.indices);
    const std::size_t corners = mesh.indices.size();
    out.vertices.resize(corners);
    out.indices.resize(corners);
    if (!mesh.colors.empty()) out.colors.resize(corners);
    for (std::size_t c = 0; c < corners; ++c) {
      const std::uint32_t v = mesh.indices[c];
      out.vertices[c] = {mesh.positions[v], texcoordOf(mesh, v), fn[c / 3]};
      if (!mesh.colors.empty()) out.colors[c] = mesh.colors[v];
      out.indices[c] = static_cast<std::uint32_t>(c);
    }
    return out;
  }

  std::vector<std::uint32_t> rep;
  if (settings.weld) rep = weldMap(mesh.positions);
  if (!(settings.creaseDeg < 180.0f)) {
    std::vector<glm::vec3> normals;
    smoothNormals(mesh.positions, mesh.indices, settings.weld ? rep.data() : nullptr, settings.weighting, 0,
                  normals);
    copyIndexedStreams(mesh, normals, out);
    return out;
  }

  if (rep.empty()) {
    rep.resize(mesh.positions.size());
    for (std::size_t v = 0; v < rep.size(); ++v) rep[v] = static_cast<std::uint32_t>(v);
  }
  const float cosCrease = std::cos(std::max(0.0f, settings.creaseDeg) * (kPi / 180.0f));
  std::vector<glm::vec3> cornerNormal;
  switch (settings.weighting) {
    case Weighting::Uniform:
      creasedCornerNormals<Weighting::Uniform>(mesh.positions, mesh.indices, rep, cosCrease, cornerNormal);
      break;
    case Weighting::Area:
      creasedCornerNormals<Weighting::Area>(mesh.positions, mesh.indices, rep, cosCrease, cornerNormal);
      break;
    case Weighting::Angle:
      creasedCornerNormals<Weighting::Angle>(mesh.positions, mesh.indices, rep, cosCrease, cornerNormal);
      break;
    case Weighting::Max:
      creasedCornerNormals<Weighting::Max>(mesh.positions, mesh.indices, rep, cosCrease, cornerNormal);
      break;
  }
  // One output vertex per distinct (input vertex, normal) pair, in order of first use; corners that
  // share a vertex and summed the same faces have bit-identical normals.
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> head(mesh.positions.size(), kNone);
  std::vector<std::uint32_t> next;
  std::vector<std::uint32_t> source;
  const std::size_t corners = mesh.indices.size();
  out.indices.resize(corners);
  out.vertices.reserve(mesh.positions.size());
  for (std::size_t c = 0; c < corners; ++c) {
    const std::uint32_t v = mesh.indices[c];
    const glm::vec3& n = cornerNormal[c];
    std::uint32_t found = kNone;
    for (std::uint32_t o = head[v]; o != kNone; o = next[o]) {
      if (std::memcmp(&out.vertices[o].m_normal, &n, sizeof n) == 0) {
        found = o;
        break;
      }
    }
    if (found == kNone) {
      found = static_cast<std::uint32_t>(out.vertices.size());
      out.vertices.push_back({mesh.positions[v], texcoordOf(mesh, v), n});
      source.push_back(v);
      next.push_back(head[v]);
      head[v] = found;
    }
    out.indices[c] = found;
  }
  if (!mesh.colors.empty()) {
    out.colors.resize(source.size());
    for (std::size_t o = 0; o < source.size(); ++o) out.colors[o] = mesh.colors[source[o]];
  }
  return out;
}

std::vector<glm::vec3> normalArrowLines(const ShadedMesh& shaded, const glm::mat4& world,
                                        const glm::mat3& normalMatrix, float length) {
  std::vector<glm::vec3> lines;
  auto arrow = [&](const glm::vec3& p, const glm::vec3& n) {
    const glm::vec3 base = glm::vec3(world * glm::vec4(p, 1.0f));
    glm::vec3 d = normalMatrix * n;
    const float len2 = dot3(d, d);
    d = (len2 > 0.0f && len2 <= std::numeric_limits<float>::max()) ? d * (1.0f / std::sqrt(len2))
                                                                   : kFallbackNormal;
    lines.push_back(base);
    lines.push_back(base + d * length);
  };
  if (shaded.mode == NormalMode::Face) {
    const std::size_t triangles = shaded.indices.size() / 3;
    lines.reserve(2 * triangles);
    for (std::size_t f = 0; f < triangles; ++f) {
      const Vertex& a = shaded.vertices[shaded.indices[3 * f]];
      const Vertex& b = shaded.vertices[shaded.indices[3 * f + 1]];
      const Vertex& c = shaded.vertices[shaded.indices[3 * f + 2]];
      arrow((a.m_pos + b.m_pos + c.m_pos) * (1.0f / 3.0f), a.m_normal);
    }
  } else {
    lines.reserve(2 * shaded.vertices.size());
    for (const Vertex& v : shaded.vertices) arrow(v.m_pos, v.m_normal);
  }
  return lines;
}

}  // namespace lightlab
