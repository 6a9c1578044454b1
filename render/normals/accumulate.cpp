#include "accumulate.hpp"

#include <limits>

#include "triangle_weights.hpp"

namespace lightlab::normals_detail {
namespace {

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

template <Weighting W, bool kRemap, bool kSplit>
LIGHTLAB_FORCE_INLINE void addCorners(std::uint32_t v0, std::uint32_t v1, std::uint32_t v2,
                                      const glm::vec4& base, const float scale[3], const std::uint32_t* remap,
                                      glm::vec4* sum, std::uint32_t lo, std::uint32_t span,
                                      Accumulator& acc) {
  const Packed b4 = pack(glm::vec3(base), base.w);
  if constexpr (W == Weighting::Uniform || W == Weighting::Area) {
    if (W == Weighting::Uniform || scale[0] == 1.0f) {
      addCorner<kRemap, kSplit>(v0, b4, remap, sum, lo, span, acc);
      addCorner<kRemap, kSplit>(v1, b4, remap, sum, lo, span, acc);
      addCorner<kRemap, kSplit>(v2, b4, remap, sum, lo, span, acc);
      return;
    }
  }
  addCorner<kRemap, kSplit>(v0, scaled(b4, scale[0]), remap, sum, lo, span, acc);
  addCorner<kRemap, kSplit>(v1, scaled(b4, scale[1]), remap, sum, lo, span, acc);
  addCorner<kRemap, kSplit>(v2, scaled(b4, scale[2]), remap, sum, lo, span, acc);
}

// A triangle the float path could not take (wide, or Max weights out of float range); off the hot path.
template <Weighting W, bool kRemap, bool kSplit>
__attribute__((noinline)) void accumulateWide(std::uint32_t v0, std::uint32_t v1, std::uint32_t v2,
                                              const glm::vec3* pos, const std::uint32_t* remap,
                                              glm::vec4* sum, std::uint32_t lo, std::uint32_t span,
                                              Accumulator& acc) {
  glm::vec4 base;
  float scale[3];
  if (wideWeights<W>(pos, v0, v1, v2, base, scale))
    addCorners<W, kRemap, kSplit>(v0, v1, v2, base, scale, remap, sum, lo, span, acc);
  else
    acc.unfaithful = true;
}

template <Weighting W, bool kRemap, bool kSplit, bool kAllEdges>
LIGHTLAB_FORCE_INLINE void accumulateOne(const glm::vec3* pos, const std::uint32_t* idx,
                                         const std::uint32_t* remap, std::size_t f, glm::vec4* sum,
                                         std::uint32_t lo, std::uint32_t span, Accumulator& acc) {
  const std::uint32_t v0 = idx[3 * f], v1 = idx[3 * f + 1], v2 = idx[3 * f + 2];
  const TriangleGeometry t = triangleGeometry<kAllEdges>(pos, v0, v1, v2);
  if (__builtin_expect(!t.valid, 0)) {
    if (t.wide) accumulateWide<W, kRemap, kSplit>(v0, v1, v2, pos, remap, sum, lo, span, acc);
    return;
  }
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
  if (!faceWeights<W>(t, base, scale)) {
    accumulateWide<W, kRemap, kSplit>(v0, v1, v2, pos, remap, sum, lo, span, acc);
    return;
  }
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
// Whether four triangles' twelve corners (from ix) can all be read as 16 bytes (index below
// loadLimit) and, with kOwnTest, all lie in this thread's range [lo, lo + span).
template <bool kOwnTest>
LIGHTLAB_FORCE_INLINE bool fourCornersFit(const std::uint32_t* ix, std::uint32_t loadLimit, std::uint32_t lo,
                                          std::uint32_t span) {
  const __m128i bias = _mm_set1_epi32(std::numeric_limits<std::int32_t>::min());
  const __m128i limit = _mm_xor_si128(_mm_set1_epi32(static_cast<std::int32_t>(loadLimit)), bias);
  const __m128i q0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ix));
  const __m128i q1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ix + 4));
  const __m128i q2 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ix + 8));
  const __m128i inRange = _mm_and_si128(_mm_and_si128(_mm_cmplt_epi32(_mm_xor_si128(q0, bias), limit),
                                                      _mm_cmplt_epi32(_mm_xor_si128(q1, bias), limit)),
                                        _mm_cmplt_epi32(_mm_xor_si128(q2, bias), limit));
  if (_mm_movemask_epi8(inRange) != 0xFFFF) return false;
  if constexpr (kOwnTest) {
    const __m128i base = _mm_set1_epi32(static_cast<std::int32_t>(lo));
    const __m128i width = _mm_xor_si128(_mm_set1_epi32(static_cast<std::int32_t>(span)), bias);
    auto own = [&](__m128i q) { return _mm_cmplt_epi32(_mm_xor_si128(_mm_sub_epi32(q, base), bias), width); };
    if (_mm_movemask_epi8(_mm_and_si128(_mm_and_si128(own(q0), own(q1)), own(q2))) != 0xFFFF) return false;
  }
  return true;
}

// Adds rows[j] (triangle j's contribution) to triangle j's three corners, scaled per corner by
// s0[j], s1[j], s2[j] when kScaled.
template <bool kScaled, bool kRemap, bool kCornerTests>
LIGHTLAB_FORCE_INLINE void addFour(const std::uint32_t* ix, const __m128 rows[4], const float* s0,
                                   const float* s1, const float* s2, const std::uint32_t* remap,
                                   glm::vec4* sum, std::uint32_t lo, std::uint32_t span, Accumulator& acc) {
  for (int j = 0; j < 4; ++j) {
    if constexpr (kScaled) {
      addCorner<kRemap, kCornerTests>(ix[3 * j], scaled(rows[j], s0[j]), remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 1], scaled(rows[j], s1[j]), remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 2], scaled(rows[j], s2[j]), remap, sum, lo, span, acc);
    } else {
      addCorner<kRemap, kCornerTests>(ix[3 * j], rows[j], remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 1], rows[j], remap, sum, lo, span, acc);
      addCorner<kRemap, kCornerTests>(ix[3 * j + 2], rows[j], remap, sum, lo, span, acc);
    }
  }
}

// Four triangles (12 corners from ix) in four lanes, for uniform, area and Max weights: the same
// operations in the same order as triangleGeometry's fast path and faceWeights, so the sums are
// bit-identical to the one-triangle path. Returns false, having added nothing, when a corner's
// position cannot be read as 16 bytes or a triangle needs the careful path (or Max's wide range);
// the caller then takes the four one at a time.
template <Weighting W, bool kRemap, bool kSplit>
LIGHTLAB_FORCE_INLINE bool accumulateFour(const glm::vec3* pos, const std::uint32_t* ix,
                                          const std::uint32_t* remap, glm::vec4* sum, std::uint32_t lo,
                                          std::uint32_t span, Accumulator& acc) {
  // Split without a remap: when all twelve corners are this thread's (all but the groups near a
  // chunk boundary), one test here replaces twelve in addCorner; otherwise the one-face path spills.
  constexpr bool kOwnTest = kSplit && !kRemap;
  if (!fourCornersFit<kOwnTest>(ix, acc.loadLimit, lo, span)) return false;
  constexpr bool kCornerTests = kSplit && kRemap;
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
  const __m128 floor = _mm_max_ps(_mm_mul_ps(_mm_mul_ps(_mm_set1_ps(1e-4f), l0), l2),
                                  _mm_set1_ps(std::numeric_limits<float>::min()));
  __m128 fast = _mm_and_ps(_mm_cmpgt_ps(n2, floor), _mm_cmple_ps(n2, fltMax));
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
    addFour<true, kRemap, kCornerTests>(ix, rows, t0, t1, t2, remap, sum, lo, span, acc);
  } else {
    addFour<false, kRemap, kCornerTests>(ix, rows, nullptr, nullptr, nullptr, remap, sum, lo, span, acc);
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

template <Weighting W>
AccumulateFn pickAccumulate(bool remap, bool split) {
  if (remap) return split ? accumulateFaces<W, true, true> : accumulateFaces<W, true, false>;
  return split ? accumulateFaces<W, false, true> : accumulateFaces<W, false, false>;
}

}  // namespace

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

// out[v] = finalizeNormal(acc[remap[v]]) for v in [lo, hi). Four vertices at a time: when all four
// take finalizeNormal's first branch the same operations run in four lanes (identical results);
// otherwise those four go through finalizeNormal itself. Writes nothing outside [lo, hi).
template <bool kRemap>
void finalizeRange(const glm::vec4* acc, const std::uint32_t* remap, glm::vec3* out, std::uint32_t lo,
                   std::uint32_t hi, std::vector<std::uint32_t>& fellBack) {
  auto finalizeOne = [&](std::uint32_t v) {
    const glm::vec4& s = acc[kRemap ? remap[v] : v];
    bool fb;
    out[v] = finalizeNormal(glm::vec3(s), s.w, fb);
    if (fb) fellBack.push_back(v);
  };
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
      for (std::uint32_t k = 0; k < 4; ++k) finalizeOne(v + k);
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
  for (; v < hi; ++v) finalizeOne(v);
}

template void finalizeRange<true>(const glm::vec4*, const std::uint32_t*, glm::vec3*, std::uint32_t,
                                  std::uint32_t, std::vector<std::uint32_t>&);
template void finalizeRange<false>(const glm::vec4*, const std::uint32_t*, glm::vec3*, std::uint32_t,
                                   std::uint32_t, std::vector<std::uint32_t>&);

}  // namespace lightlab::normals_detail
