// Face and vertex normals: accuracy against analytic normals, degenerate input, invariance, welding,
// creasing, threading and the arrow lines.
// Long file: independent cases sharing the analytic meshes at the top; scale invariance is in
// normals_scale_test.
#include "normals.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "builtin_models.hpp"
#include "hard_mesh.hpp"

namespace lightlab {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

double angleRad(const glm::vec3& a, const glm::vec3& b) {
  const glm::dvec3 da(a), db(b);
  return std::atan2(glm::length(glm::cross(da, db)), glm::dot(da, db));
}

bool isUnitFinite(const glm::vec3& n) {
  return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) &&
         std::abs(glm::length(n) - 1.0f) < 1e-5f;
}

struct ErrorStats {
  double maxDeg = 0.0;
  double meanDeg = 0.0;
};

// Angular error against the analytic normals over the first `count` vertices (all if 0).
ErrorStats errors(const std::vector<glm::vec3>& n, const std::vector<glm::vec3>& analytic,
                  std::size_t count = 0) {
  if (count == 0) count = analytic.size();
  ErrorStats s;
  for (std::size_t v = 0; v < count; ++v) {
    const double e = angleRad(n[v], glm::normalize(analytic[v])) * kRadToDeg;
    s.maxDeg = std::max(s.maxDeg, e);
    s.meanDeg += e;
  }
  s.meanDeg /= double(count);
  return s;
}

const char* name(Weighting w) {
  switch (w) {
    case Weighting::Uniform:
      return "uniform";
    case Weighting::Area:
      return "area";
    case Weighting::Angle:
      return "angle";
    case Weighting::Max:
      return "max";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------------
// Accuracy against the analytic normals of the built-in sphere and torus.
//
// Bounds are 1.5x what this test measured (g++ 12 -O2, x86-64), rounded up; the values measured (max,
// mean, degrees) are in the comment of each row. Max weighting is exact for vertices on a sphere and
// measures as float rounding here, so its bound is set at about 10x the rounding level instead (still
// 1000x below the others). WeightingsRank checks the order on the sphere, so that a swapped weighting
// fails even where another's bound would admit it.
struct Bound {
  Weighting w;
  double maxDeg;
  double meanDeg;
};

void checkAccuracy(const Mesh& mesh, const Bound (&bounds)[4], const char* label) {
  for (const Bound& b : bounds) {
    const std::vector<glm::vec3> n = vertexNormals(mesh.positions, mesh.indices, b.w);
    const ErrorStats e = errors(n, mesh.normals);
    std::printf("%s %-7s max %.6f deg  mean %.6f deg\n", label, name(b.w), e.maxDeg, e.meanDeg);
    EXPECT_LE(e.maxDeg, b.maxDeg) << label << " " << name(b.w);
    EXPECT_LE(e.meanDeg, b.meanDeg) << label << " " << name(b.w);
  }
}

TEST(VertexNormalsAccuracy, SphereCoarse) {
  const Bound bounds[4] = {
      {Weighting::Uniform, 1.8, 0.37},  // measured 1.1745, 0.2440
      {Weighting::Area, 2.9, 1.0},      // 1.9334, 0.6641
      {Weighting::Angle, 0.52, 0.32},   // 0.3436, 0.2121
      {Weighting::Max, 1e-4, 1e-4},     // 1.1e-5, 4e-6: float rounding only
  };
  checkAccuracy(makeUvSphere(16, 32), bounds, "sphere 16x32");
}

TEST(VertexNormalsAccuracy, SphereFine) {
  const Bound bounds[4] = {
      {Weighting::Uniform, 0.22, 0.006},   // measured 0.1407, 0.00399
      {Weighting::Area, 0.36, 0.027},      // 0.2345, 0.01753
      {Weighting::Angle, 0.0083, 0.0053},  // 0.00552, 0.00348
      {Weighting::Max, 3e-4, 1e-4},        // 9.4e-5, 2.8e-5: float rounding only
  };
  checkAccuracy(makeUvSphere(128, 256), bounds, "sphere 128x256");
}

TEST(VertexNormalsAccuracy, TorusCoarse) {
  const Bound bounds[4] = {
      {Weighting::Uniform, 0.25, 0.16},  // measured 0.1648, 0.1042
      {Weighting::Area, 0.47, 0.32},     // 0.3081, 0.2076
      {Weighting::Angle, 0.47, 0.30},    // 0.3116, 0.1972
      {Weighting::Max, 1e-4, 1e-4},      // 2.5e-5, 7e-6: float rounding only
  };
  checkAccuracy(makeTorus(1.0f, 0.4f, 48, 24), bounds, "torus 48x24");
}

TEST(VertexNormalsAccuracy, TorusFine) {
  const Bound bounds[4] = {
      {Weighting::Uniform, 0.0154, 0.0098},  // measured 0.01023, 0.00651
      {Weighting::Area, 0.029, 0.020},       // 0.01935, 0.01311
      {Weighting::Angle, 0.030, 0.019},      // 0.01953, 0.01243
      {Weighting::Max, 3e-4, 1e-4},          // 1.3e-4, 2.4e-5: float rounding only
  };
  checkAccuracy(makeTorus(1.0f, 0.4f, 192, 96), bounds, "torus 192x96");
}

TEST(VertexNormalsAccuracy, WeightingsRankOnTheSphere) {
  // Measured: Max (exact) < angle < uniform < area, in both the largest and the mean error.
  for (int rings : {16, 64}) {
    const Mesh m = makeUvSphere(rings, 2 * rings);
    const ErrorStats u = errors(vertexNormals(m.positions, m.indices, Weighting::Uniform), m.normals);
    const ErrorStats ar = errors(vertexNormals(m.positions, m.indices, Weighting::Area), m.normals);
    const ErrorStats an = errors(vertexNormals(m.positions, m.indices, Weighting::Angle), m.normals);
    const ErrorStats mx = errors(vertexNormals(m.positions, m.indices, Weighting::Max), m.normals);
    EXPECT_LT(an.maxDeg, u.maxDeg) << rings;
    EXPECT_LT(an.meanDeg, u.meanDeg) << rings;
    EXPECT_LT(u.maxDeg, ar.maxDeg) << rings;
    EXPECT_LT(u.meanDeg, ar.meanDeg) << rings;
    EXPECT_LT(mx.maxDeg, 0.01 * an.maxDeg) << rings;
  }
}

// A face normal is the plane's: perpendicular to both of the triangle's edges (to float rounding, 1e-5 of
// the edge length), and on the outside. The direction of the triangle's centre, which is within a few
// degrees of it on a sphere, is not perpendicular to the edges.
TEST(FaceNormals, SphereFacesArePerpendicularToTheirEdgesAndPointOutward) {
  const Mesh m = makeUvSphere(16, 32);
  const std::vector<glm::vec3> fn = faceNormals(m.positions, m.indices);
  ASSERT_EQ(fn.size(), m.triangleCount());
  for (std::size_t f = 0; f < fn.size(); ++f) {
    const glm::dvec3 a(m.positions[m.indices[3 * f]]), b(m.positions[m.indices[3 * f + 1]]),
        c(m.positions[m.indices[3 * f + 2]]), n(fn[f]);
    ASSERT_TRUE(isUnitFinite(fn[f]));
    EXPECT_LT(std::abs(glm::dot(n, b - a)), 1e-5 * glm::length(b - a)) << f;
    EXPECT_LT(std::abs(glm::dot(n, c - a)), 1e-5 * glm::length(c - a)) << f;
    EXPECT_GT(glm::dot(n, a + b + c), 0.0) << f;
  }
}

// ---------------------------------------------------------------------------------------------------
// The 8-vertex cube, with the expected normals derived from its triangulation, not from the code.
struct CubeFace {
  glm::vec3 axis;
  std::uint32_t quad[4];  // counter-clockwise seen from outside
};

std::uint32_t cubeIndex(int x, int y, int z) {
  return std::uint32_t((x > 0) | (y > 0) << 1 | (z > 0) << 2);
}

Mesh cube8(std::vector<CubeFace>& faces) {
  Mesh m;
  m.positions.resize(8);
  for (std::uint32_t i = 0; i < 8; ++i)
    m.positions[i] = glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      // Walk the face's square in the (u, w) plane; (u, w, axis) is right-handed, so this order is
      // counter-clockwise seen from +axis, and reversed for the -axis face.
      const int corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      CubeFace f;
      f.axis = glm::vec3(0.0f);
      f.axis[axis] = float(sign);
      for (int k = 0; k < 4; ++k) {
        int c[3];
        c[axis] = sign;
        c[u] = corners[sign > 0 ? k : 3 - k][0];
        c[w] = corners[sign > 0 ? k : 3 - k][1];
        f.quad[k] = cubeIndex(c[0], c[1], c[2]);
      }
      faces.push_back(f);
      m.indices.insert(m.indices.end(), {f.quad[0], f.quad[1], f.quad[2], f.quad[0], f.quad[2], f.quad[3]});
    }
  }
  return m;
}

TEST(Cube, FaceModeGivesTheAxisNormals) {
  std::vector<CubeFace> faces;
  const Mesh m = cube8(faces);
  const std::vector<glm::vec3> fn = faceNormals(m.positions, m.indices);
  ASSERT_EQ(fn.size(), 12u);
  for (std::size_t f = 0; f < 12; ++f) EXPECT_EQ(fn[f], faces[f / 2].axis) << f;

  NormalSettings s;
  s.mode = NormalMode::Face;
  const ShadedMesh sm = buildShadedMesh(m, s);
  EXPECT_EQ(sm.mode, NormalMode::Face);
  ASSERT_EQ(sm.vertices.size(), 36u);
  ASSERT_EQ(sm.indices.size(), 36u);
  for (std::size_t c = 0; c < 36; ++c) {
    EXPECT_EQ(sm.vertices[sm.indices[c]].m_normal, faces[c / 6].axis);
    EXPECT_EQ(sm.vertices[sm.indices[c]].m_pos, m.positions[m.indices[c]]);
  }
}

TEST(Cube, UniformVertexNormalsFollowTheTriangulation) {
  std::vector<CubeFace> faces;
  const Mesh m = cube8(faces);
  // Each triangle adds its face's axis to its three corners: the quad's first and third corners get
  // it twice (they are in both triangles), the other two once.
  std::vector<glm::dvec3> expected(8, glm::dvec3(0.0));
  for (const CubeFace& f : faces) {
    const int uses[4] = {2, 1, 2, 1};
    for (int k = 0; k < 4; ++k) expected[f.quad[k]] += double(uses[k]) * glm::dvec3(f.axis);
  }
  const std::vector<glm::vec3> n = vertexNormals(m.positions, m.indices, Weighting::Uniform);
  for (std::uint32_t v = 0; v < 8; ++v) {
    const glm::vec3 e(glm::normalize(expected[v]));
    EXPECT_LT(angleRad(n[v], e), 1e-6) << v;
    // Every corner stays in its own octant, i.e. along normalize(+-1, +-1, +-1) up to the weights.
    EXPECT_GT(n[v].x * m.positions[v].x, 0.0f);
    EXPECT_GT(n[v].y * m.positions[v].y, 0.0f);
    EXPECT_GT(n[v].z * m.positions[v].z, 0.0f);
  }
  // Angle weights see pi/2 of every face at every corner, whatever the split: exactly the diagonal.
  const std::vector<glm::vec3> a = vertexNormals(m.positions, m.indices, Weighting::Angle);
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_LT(angleRad(a[v], glm::normalize(m.positions[v])), 1e-6) << v;
}

// ---------------------------------------------------------------------------------------------------
// Degenerate input.

TEST(Degenerate, FaceNormalsFallBack) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1e-7f, 0, 0}};
  const std::vector<std::uint32_t> idx = {
      0, 1, 2,  // collinear
      0, 0, 3,  // repeated index
      3, 3, 3,  // a point
      0, 1, 4,  // collinear with a tiny edge
      0, 1, 3,  // fine
  };
  const std::vector<glm::vec3> fn = faceNormals(p, idx);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(fn[f], kFallbackNormal) << f;
  EXPECT_EQ(fn[4], glm::vec3(0, 0, 1));
}

TEST(Degenerate, WellShapedNeedleKeepsAnAccurateNormal) {
  // A right triangle of aspect 1e6 is thin but not degenerate: its largest angle is 90 degrees, so its
  // normal is well defined whichever vertex comes first, and must not depend on that.
  const glm::vec3 o(0.3f, 0.7f, 0.2f);
  const glm::vec3 tri[3] = {o, o + glm::vec3(1, 0, 0), o + glm::vec3(0, 1e-6f, 0)};
  for (int r = 0; r < 3; ++r) {
    const std::vector<glm::vec3> p = {tri[r], tri[(r + 1) % 3], tri[(r + 2) % 3]};
    const std::vector<glm::vec3> fn = faceNormals(p, {0, 1, 2});
    EXPECT_LT(angleRad(fn[0], glm::vec3(0, 0, 1)), 1e-5) << r;
  }
}

TEST(Degenerate, CollinearSliverIsDropped) {
  // Aspect 1e6 with the largest angle close to 180 degrees: no usable normal.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1e-6f, 0}};
  EXPECT_EQ(faceNormals(p, {0, 1, 2})[0], kFallbackNormal);
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    for (const glm::vec3& n : vertexNormals(p, {0, 1, 2}, w)) EXPECT_EQ(n, kFallbackNormal) << name(w);
  }
}

TEST(Degenerate, AddingDegenerateTrianglesChangesNothingElse) {
  const Mesh base = makeUvSphere(16, 32);
  Mesh m = base;
  const auto V = static_cast<std::uint32_t>(base.positions.size());
  // Repeated index, edge-midpoint crack filler, collinear sliver of aspect 1e6, isolated vertex.
  m.indices.insert(m.indices.end(), {5, 5, 6});
  m.positions.push_back(0.5f * (base.positions[10] + base.positions[11]));
  m.indices.insert(m.indices.end(), {10, V, 11});
  const glm::vec3 a = base.positions[40], b = base.positions[41];
  m.positions.push_back(0.5f * (a + b) + glm::normalize(a) * glm::length(b - a) * 1e-6f);
  m.indices.insert(m.indices.end(), {40, 41, V + 1});
  m.positions.push_back(glm::vec3(3.0f));
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> n0 = vertexNormals(base.positions, base.indices, w);
    const std::vector<glm::vec3> n1 = vertexNormals(m.positions, m.indices, w);
    ASSERT_EQ(n1.size(), m.positions.size());
    for (std::uint32_t v = 0; v < V; ++v) EXPECT_EQ(n1[v], n0[v]) << name(w) << " " << v;
    for (std::uint32_t v = V; v < V + 3; ++v) EXPECT_EQ(n1[v], kFallbackNormal) << name(w) << " " << v;
  }
}

TEST(Degenerate, CancellingFacesGiveTheFallback) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 1};
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> n = vertexNormals(p, idx, w);
    ASSERT_EQ(n.size(), 4u);
    for (const glm::vec3& v : n) EXPECT_EQ(v, kFallbackNormal) << name(w);
  }
}

TEST(Degenerate, EmptyAndNonFiniteInput) {
  EXPECT_TRUE(vertexNormals({}, {}, Weighting::Angle).empty());
  EXPECT_TRUE(faceNormals({}, {}).empty());
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {inf, 0, 0}, {nan, 0, 0}};
  const std::vector<std::uint32_t> idx = {0, 1, 3, 0, 4, 2};
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    for (const glm::vec3& n : vertexNormals(p, idx, w)) EXPECT_EQ(n, kFallbackNormal) << name(w);
  }
  for (const glm::vec3& n : faceNormals(p, idx)) EXPECT_EQ(n, kFallbackNormal);
}

TEST(Degenerate, HardSphere) {
  const Mesh base = makeUvSphere(64, 128);
  const Mesh m = test::makeHardMesh(base);
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> n = vertexNormals(m.positions, m.indices, w);
    for (const glm::vec3& v : n) ASSERT_TRUE(isUnitFinite(v)) << name(w);
    if (w == Weighting::Angle) {
      const ErrorStats e = errors(n, m.normals, base.positions.size());
      EXPECT_LT(e.maxDeg, 0.1);
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Scale, offset and mirror invariance.

// Area-weighted normals in double from the same float positions: what exact arithmetic gives.
std::vector<glm::dvec3> exactAreaNormals(const Mesh& m) {
  std::vector<glm::dvec3> n(m.positions.size(), glm::dvec3(0.0));
  for (std::size_t f = 0; f < m.triangleCount(); ++f) {
    const glm::dvec3 a(m.positions[m.indices[3 * f]]), b(m.positions[m.indices[3 * f + 1]]),
        c(m.positions[m.indices[3 * f + 2]]);
    const glm::dvec3 fn = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) n[m.indices[3 * f + k]] += fn;
  }
  for (glm::dvec3& v : n) v = glm::normalize(v);
  return n;
}

Mesh transformed(const Mesh& m, float scale, float offset) {
  Mesh t = m;
  for (glm::vec3& p : t.positions) p = p * scale + glm::vec3(offset);
  return t;
}

TEST(Invariance, ScaleAndOffset) {
  const Mesh unit = makeUvSphere(24, 48);
  const Mesh small = transformed(unit, 1e-3f, 0.0f);
  const Mesh far = transformed(unit, 1e4f, 1e5f);
  double minEdge = 1e30;
  for (std::size_t c = 0; c < unit.indices.size(); ++c) {
    const std::size_t next = c % 3 == 2 ? c - 2 : c + 1;
    minEdge = std::min(
        minEdge, double(glm::length(unit.positions[unit.indices[c]] - unit.positions[unit.indices[next]])));
  }
  // Rounding the far mesh's coordinates (|x| < 2^17, so half an ulp is 2^-8) moves a vertex by up to
  // sqrt(3) * 2^-8 against edges of at least 1e4 * minEdge; a normal turns by at most a few times that.
  const double farTol = 4.0 * std::sqrt(3.0) * std::ldexp(1.0, -8) / (1e4 * minEdge);
  // At the origin only the relative rounding of the scaling (2^-24) enters, over the same edges.
  const double smallTol = 4.0 * std::sqrt(3.0) * std::ldexp(1.0, -24) / minEdge;
  std::printf("minEdge %.4f, tolerance at the origin %.3g rad, far %.3g rad\n", minEdge, smallTol, farTol);
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> n0 = vertexNormals(unit.positions, unit.indices, w);
    const std::vector<glm::vec3> ns = vertexNormals(small.positions, small.indices, w);
    const std::vector<glm::vec3> nf = vertexNormals(far.positions, far.indices, w);
    double worstSmall = 0, worstFar = 0;
    for (std::size_t v = 0; v < n0.size(); ++v) {
      worstSmall = std::max(worstSmall, angleRad(ns[v], n0[v]));
      worstFar = std::max(worstFar, angleRad(nf[v], ns[v]));
    }
    EXPECT_LE(worstSmall, smallTol) << name(w);
    EXPECT_LE(worstFar, farTol) << name(w);
  }
  // Against exact arithmetic on the far mesh's own float positions the only error left is float
  // rounding in the cross products (the edges are exact by Sterbenz's lemma): a few float epsilons.
  const std::vector<glm::dvec3> exact = exactAreaNormals(far);
  const std::vector<glm::vec3> nf = vertexNormals(far.positions, far.indices, Weighting::Area);
  double worst = 0;
  for (std::size_t v = 0; v < nf.size(); ++v) worst = std::max(worst, angleRad(nf[v], glm::vec3(exact[v])));
  EXPECT_LE(worst, 2e-6);
  const std::vector<glm::vec3> fs = faceNormals(small.positions, small.indices);
  const std::vector<glm::vec3> ff = faceNormals(far.positions, far.indices);
  for (std::size_t f = 0; f < fs.size(); ++f) ASSERT_LE(angleRad(fs[f], ff[f]), farTol) << f;
}

TEST(Invariance, BelowFloatResolutionEveryNormalIsTheFallback) {
  // A 1e-3 sphere at 1e5 is below float resolution there: the spacing is 2^-7 and 1e5 is on the grid, so
  // every vertex rounds to the same point and every triangle is degenerate. Each normal must then be the
  // defined fallback, not merely some unit vector.
  const Mesh tiny = transformed(makeUvSphere(16, 32), 1e-3f, 1e5f);
  for (const glm::vec3& p : tiny.positions) ASSERT_EQ(p, glm::vec3(1e5f));
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    for (const glm::vec3& n : vertexNormals(tiny.positions, tiny.indices, w))
      ASSERT_EQ(n, kFallbackNormal) << name(w);
  }
}

TEST(Invariance, CoarselyQuantizedSphereStillFollowsTheAnalyticNormals) {
  // Radius 0.25 at 1e5: 32 grid steps of 2^-7, so each vertex moves by up to sqrt(3) * 2^-8 against edges
  // about 6 steps long. The normals turn by that rounding, a few degrees, and no further (all +Z would be
  // 90 degrees off on average): bounds 1.5x those measured.
  const Mesh unit = makeUvSphere(16, 32);
  const Mesh coarse = transformed(unit, 0.25f, 1e5f);
  const Bound bounds[4] = {
      {Weighting::Uniform, 7.5, 3.6},  // measured 4.9394, 2.3550
      {Weighting::Area, 6.7, 3.3},     // 4.4094, 2.1928
      {Weighting::Angle, 7.4, 3.6},    // 4.9265, 2.3929
      {Weighting::Max, 7.7, 3.8},      // 5.0823, 2.4793
  };
  for (const Bound& b : bounds) {
    const ErrorStats e = errors(vertexNormals(coarse.positions, coarse.indices, b.w), unit.normals);
    std::printf("quantized %-7s max %.4f deg  mean %.4f deg\n", name(b.w), e.maxDeg, e.meanDeg);
    EXPECT_LE(e.maxDeg, b.maxDeg) << name(b.w);
    EXPECT_LE(e.meanDeg, b.meanDeg) << name(b.w);
  }
}

TEST(Invariance, Mirror) {
  const Mesh m = makeTorus(1.0f, 0.4f, 32, 16);
  Mesh mirrored = m;
  for (glm::vec3& p : mirrored.positions) p.x = -p.x;
  Mesh rewound = mirrored;
  for (std::size_t f = 0; f < rewound.triangleCount(); ++f)
    std::swap(rewound.indices[3 * f + 1], rewound.indices[3 * f + 2]);
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> n = vertexNormals(m.positions, m.indices, w);
    const std::vector<glm::vec3> nm = vertexNormals(mirrored.positions, mirrored.indices, w);
    const std::vector<glm::vec3> nr = vertexNormals(rewound.positions, rewound.indices, w);
    for (std::size_t v = 0; v < n.size(); ++v) {
      const glm::vec3 reflected(-n[v].x, n[v].y, n[v].z);
      // Mirroring alone turns the surface inside out; mirroring and rewinding reflects the normals.
      EXPECT_LT(angleRad(nm[v], -reflected), 1e-6) << name(w) << " " << v;
      EXPECT_LT(angleRad(nr[v], reflected), 1e-6) << name(w) << " " << v;
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Welding and creasing.

TEST(Weld, MapKeepsTheFirstIndexAndJoinsSignedZeros) {
  const std::vector<glm::vec3> p = {{1, 2, 3},     {0.0f, 1, 1},       {1, 2, 3},
                                    {-0.0f, 1, 1}, {1, 2, 3.0000002f}, {1, 2, 3}};
  const std::vector<std::uint32_t> map = weldMap(p);
  EXPECT_EQ(map, (std::vector<std::uint32_t>{0, 1, 0, 1, 4, 0}));
  EXPECT_TRUE(weldMap({}).empty());
}

TEST(Weld, SeamSplitSphereWeldsBack) {
  const Mesh base = makeUvSphere(24, 48);
  const auto V = static_cast<std::uint32_t>(base.positions.size());
  // Every vertex duplicated; triangles on the x < 0 side use the copies, which splits the sphere
  // along a whole meridian circle.
  Mesh split = base;
  split.positions.insert(split.positions.end(), base.positions.begin(), base.positions.end());
  split.normals.insert(split.normals.end(), base.normals.begin(), base.normals.end());
  split.texcoords.resize(2 * V);
  for (std::uint32_t v = 0; v < 2 * V; ++v) split.texcoords[v] = glm::vec2(float(v), 0.5f);
  for (std::size_t f = 0; f < split.triangleCount(); ++f) {
    const glm::vec3 c = base.positions[base.indices[3 * f]] + base.positions[base.indices[3 * f + 1]] +
                        base.positions[base.indices[3 * f + 2]];
    if (c.x < 0.0f)
      for (int k = 0; k < 3; ++k) split.indices[3 * f + k] += V;
  }
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> reference = vertexNormals(base.positions, base.indices, w);
    // Unwelded, the seam shows: vertices on it see only half their faces.
    const std::vector<glm::vec3> unwelded = vertexNormals(split.positions, split.indices, w);
    double worst = 0;
    for (std::uint32_t v = 0; v < V; ++v) worst = std::max(worst, angleRad(unwelded[v], reference[v]));
    EXPECT_GT(worst * kRadToDeg, 1.0) << name(w);

    const std::vector<glm::vec3> welded = weldedVertexNormals(split.positions, split.indices, w);
    for (std::uint32_t v = 0; v < 2 * V; ++v) EXPECT_LT(angleRad(welded[v], reference[v % V]), 1e-6);

    NormalSettings s;
    s.mode = NormalMode::Vertex;
    s.weighting = w;
    s.weld = true;
    const ShadedMesh sm = buildShadedMesh(split, s);
    ASSERT_EQ(sm.vertices.size(), 2u * V);
    EXPECT_EQ(sm.indices, split.indices);
    for (std::uint32_t v = 0; v < 2 * V; ++v) {
      EXPECT_LT(angleRad(sm.vertices[v].m_normal, reference[v % V]), 1e-6) << name(w) << " " << v;
      EXPECT_EQ(sm.vertices[v].m_tex, split.texcoords[v]);
      EXPECT_EQ(sm.vertices[v].m_pos, split.positions[v]);
    }
  }
}

// A cube with 24 vertices (4 per face), as glTF exporters write it.
Mesh cube24() {
  std::vector<CubeFace> faces;
  const Mesh c8 = cube8(faces);
  Mesh m;
  for (const CubeFace& f : faces) {
    const auto b = static_cast<std::uint32_t>(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      m.positions.push_back(c8.positions[f.quad[k]]);
      m.normals.push_back(f.axis);
      m.texcoords.push_back(glm::vec2(k & 1, k >> 1));
    }
    m.indices.insert(m.indices.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
  }
  return m;
}

TEST(Crease, CubeStaysFlatAt30Degrees) {
  std::vector<CubeFace> faces;
  for (const Mesh& m : {cube8(faces), cube24()}) {
    for (bool weld : {false, true}) {
      NormalSettings s;
      s.mode = NormalMode::Vertex;
      s.weighting = Weighting::Angle;
      s.weld = weld;
      s.creaseDeg = 30.0f;
      const ShadedMesh sm = buildShadedMesh(m, s);
      // Every corner's normal is its face's axis; identical (vertex, normal) pairs are shared, so each
      // cube corner becomes 3 vertices.
      EXPECT_EQ(sm.vertices.size(), 24u);
      ASSERT_EQ(sm.indices.size(), 36u);
      for (std::size_t c = 0; c < 36; ++c) {
        const glm::vec3 axis = faces[c / 6].axis;
        EXPECT_LT(angleRad(sm.vertices[sm.indices[c]].m_normal, axis), 1e-6) << c;
        EXPECT_EQ(sm.vertices[sm.indices[c]].m_pos, m.positions[m.indices[c]]);
      }
    }
  }
}

TEST(Crease, At180DegreesTheCubeIsSmooth) {
  std::vector<CubeFace> faces;
  const Mesh c8 = cube8(faces);
  NormalSettings s;
  s.mode = NormalMode::Vertex;
  s.weighting = Weighting::Angle;
  s.creaseDeg = 180.0f;
  const ShadedMesh sm8 = buildShadedMesh(c8, s);
  ASSERT_EQ(sm8.vertices.size(), 8u);
  for (std::uint32_t v = 0; v < 8; ++v)
    EXPECT_LT(angleRad(sm8.vertices[v].m_normal, glm::normalize(c8.positions[v])), 1e-6);
  // 24 vertices welded: smooth corners, vertex order and texture coordinates kept.
  const Mesh c24 = cube24();
  s.weld = true;
  const ShadedMesh sm24 = buildShadedMesh(c24, s);
  ASSERT_EQ(sm24.vertices.size(), 24u);
  for (std::uint32_t v = 0; v < 24; ++v) {
    EXPECT_LT(angleRad(sm24.vertices[v].m_normal, glm::normalize(c24.positions[v])), 1e-6);
    EXPECT_EQ(sm24.vertices[v].m_tex, c24.texcoords[v]);
  }
  // A crease just under 180 degrees keeps the cube smooth (its edges are at 90) and matches.
  s.creaseDeg = 179.0f;
  const ShadedMesh creased = buildShadedMesh(c24, s);
  ASSERT_EQ(creased.indices.size(), 36u);
  for (std::size_t c = 0; c < 36; ++c)
    EXPECT_LT(angleRad(creased.vertices[creased.indices[c]].m_normal, sm24.vertices[c24.indices[c]].m_normal),
              1e-6);
}

TEST(Crease, SmoothSphereIsUnchangedByAWideCrease) {
  const Mesh m = makeUvSphere(16, 32);
  NormalSettings s;
  s.mode = NormalMode::Vertex;
  s.weighting = Weighting::Area;
  const ShadedMesh smooth = buildShadedMesh(m, s);
  s.creaseDeg = 60.0f;
  const ShadedMesh creased = buildShadedMesh(m, s);
  EXPECT_EQ(creased.vertices.size(), smooth.vertices.size());
  for (std::size_t c = 0; c < m.indices.size(); ++c)
    EXPECT_LT(angleRad(creased.vertices[creased.indices[c]].m_normal, smooth.vertices[m.indices[c]].m_normal),
              1e-6);
}

TEST(Crease, LargeFlatFanStaysFastAndFlat) {
  // A disc of 100k triangles around one centre vertex (a cylinder cap): every corner at the centre
  // sees the whole fan, which must not cost time quadratic in the fan size.
  const int n = 100000;
  Mesh m;
  m.positions.push_back(glm::vec3(0.0f));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / n;
    m.positions.push_back(glm::vec3(float(std::cos(a)), float(std::sin(a)), 0.0f));
  }
  for (int i = 0; i < n; ++i) m.indices.insert(m.indices.end(), {0u, 1u + i, 1u + (i + 1) % n});
  NormalSettings s;
  s.mode = NormalMode::Vertex;
  s.weighting = Weighting::Angle;
  s.creaseDeg = 30.0f;
  const ShadedMesh sm = buildShadedMesh(m, s);
  EXPECT_EQ(sm.vertices.size(), m.positions.size());
  for (const Vertex& v : sm.vertices) EXPECT_LT(angleRad(v.m_normal, glm::vec3(0, 0, 1)), 1e-6);
}

// ---------------------------------------------------------------------------------------------------
// Threads.

TEST(Threads, OneAndTwoThreadsAgree) {
  // 300k triangles, above the automatic threshold. Chunk boundaries change the order in which a few
  // vertices' contributions are summed, so those may differ by float rounding (far below 1e-6 rad);
  // all others are bit-identical.
  const Mesh m = makeUvSphere(301, 500);
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> one = vertexNormals(m.positions, m.indices, w, 1);
    for (unsigned t : {0u, 2u, 3u}) {
      const std::vector<glm::vec3> many = vertexNormals(m.positions, m.indices, w, t);
      ASSERT_EQ(many.size(), one.size());
      std::size_t differ = 0;
      double worst = 0;
      for (std::size_t v = 0; v < one.size(); ++v) {
        differ += !(one[v] == many[v]);
        worst = std::max(worst, angleRad(one[v], many[v]));
      }
      std::printf("%s threads %u: %zu of %zu vertices differ, by at most %.3g rad\n", name(w), t, differ,
                  one.size(), worst);
      EXPECT_LE(worst, 1e-6) << name(w) << " threads " << t;
      EXPECT_LE(differ, one.size() / 100) << name(w) << " threads " << t;
    }
  }
}

TEST(Threads, ResultDoesNotDependOnScheduling) {
  // The threads finish their face passes in a different order from run to run; the spills are merged
  // in thread order, so the bits must not change.
  const Mesh m = makeUvSphere(301, 500);
  const std::vector<glm::vec3> first = vertexNormals(m.positions, m.indices, Weighting::Angle, 2);
  for (int run = 0; run < 20; ++run) {
    const std::vector<glm::vec3> again = vertexNormals(m.positions, m.indices, Weighting::Angle, 2);
    ASSERT_TRUE(again == first) << "run " << run;
  }
}

TEST(Threads, ScatteredTriangleOrderStillAgrees) {
  // Triangles in a scrambled order defeat the vertex-range split (it then runs on one thread); the
  // result must agree either way.
  Mesh m = makeUvSphere(301, 500);
  const std::size_t triangles = m.triangleCount();
  std::vector<std::uint32_t> scrambled(m.indices.size());
  for (std::size_t f = 0; f < triangles; ++f) {
    const std::size_t g = (f * 7919) % triangles;  // 7919 is prime and does not divide 300000
    for (int k = 0; k < 3; ++k) scrambled[3 * f + k] = m.indices[3 * g + k];
  }
  m.indices = scrambled;
  const std::vector<glm::vec3> one = vertexNormals(m.positions, m.indices, Weighting::Area, 1);
  const std::vector<glm::vec3> two = vertexNormals(m.positions, m.indices, Weighting::Area, 2);
  double worst = 0;
  for (std::size_t v = 0; v < one.size(); ++v) worst = std::max(worst, angleRad(one[v], two[v]));
  EXPECT_LE(worst, 1e-6);
}

// ---------------------------------------------------------------------------------------------------
// buildShadedMesh's file mode and streams.

TEST(ShadedMesh, FileNormalsRenormalizedAndRepaired) {
  Mesh m = makeUvSphere(8, 16);
  const std::vector<glm::vec3> computed = vertexNormals(m.positions, m.indices, Weighting::Angle);
  m.normals[3] *= 5.0f;
  m.normals[4] = glm::vec3(0.0f);
  m.normals[5] = glm::vec3(std::numeric_limits<float>::quiet_NaN(), 0, 0);
  m.normals[6] = glm::vec3(std::numeric_limits<float>::infinity(), 0, 0);
  m.colors.assign(m.positions.size(), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
  NormalSettings s;
  s.weighting = Weighting::Angle;
  const ShadedMesh sm = buildShadedMesh(m, s);
  EXPECT_EQ(sm.mode, NormalMode::File);
  ASSERT_EQ(sm.vertices.size(), m.positions.size());
  EXPECT_EQ(sm.colors, m.colors);
  EXPECT_EQ(sm.indices, m.indices);
  EXPECT_LT(angleRad(sm.vertices[3].m_normal, glm::normalize(m.normals[3])), 1e-6);
  for (int v : {4, 5, 6}) EXPECT_EQ(sm.vertices[v].m_normal, computed[v]) << v;
  for (const Vertex& v : sm.vertices) {
    EXPECT_TRUE(isUnitFinite(v.m_normal));
    EXPECT_EQ(v.m_tex, glm::vec2(0.0f));
  }
}

TEST(ShadedMesh, FileWithoutNormalsFallsBackToVertex) {
  Mesh m = makeUvSphere(8, 16);
  m.normals.clear();
  NormalSettings s;
  s.weighting = Weighting::Max;
  const ShadedMesh sm = buildShadedMesh(m, s);
  EXPECT_EQ(sm.mode, NormalMode::Vertex);
  const std::vector<glm::vec3> n = vertexNormals(m.positions, m.indices, Weighting::Max);
  for (std::size_t v = 0; v < n.size(); ++v) EXPECT_EQ(sm.vertices[v].m_normal, n[v]);
}

TEST(ShadedMesh, FaceModeCopiesColorsAndTexcoords) {
  Mesh m = cube24();
  m.colors.resize(m.positions.size());
  for (std::size_t v = 0; v < m.colors.size(); ++v) m.colors[v] = glm::vec4(float(v));
  NormalSettings s;
  s.mode = NormalMode::Face;
  const ShadedMesh sm = buildShadedMesh(m, s);
  ASSERT_EQ(sm.colors.size(), 36u);
  for (std::size_t c = 0; c < 36; ++c) {
    EXPECT_EQ(sm.colors[sm.indices[c]], m.colors[m.indices[c]]);
    EXPECT_EQ(sm.vertices[sm.indices[c]].m_tex, m.texcoords[m.indices[c]]);
  }
}

// ---------------------------------------------------------------------------------------------------
// Arrow lines.

TEST(Arrows, CountsLengthsAndDirections) {
  const Mesh m = cube24();
  const glm::mat4 world = glm::mat4{{2, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0.5f, 0}, {1, 2, 3, 1}};
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
  NormalSettings s;
  s.mode = NormalMode::Vertex;
  s.weighting = Weighting::Angle;
  s.weld = true;
  const ShadedMesh sv = buildShadedMesh(m, s);
  const std::vector<glm::vec3> lv = normalArrowLines(sv, world, normalMatrix, 0.25f);
  ASSERT_EQ(lv.size(), 2 * sv.vertices.size());
  for (std::size_t v = 0; v < sv.vertices.size(); ++v) {
    const glm::vec3 base = glm::vec3(world * glm::vec4(sv.vertices[v].m_pos, 1.0f));
    EXPECT_LT(glm::length(lv[2 * v] - base), 1e-5f);
    EXPECT_NEAR(glm::length(lv[2 * v + 1] - lv[2 * v]), 0.25f, 1e-5f);
    const glm::vec3 dir = glm::normalize(normalMatrix * sv.vertices[v].m_normal);
    EXPECT_LT(angleRad(lv[2 * v + 1] - lv[2 * v], dir), 1e-5);
  }
  s.mode = NormalMode::Face;
  const ShadedMesh sf = buildShadedMesh(m, s);
  const std::vector<glm::vec3> lf = normalArrowLines(sf, world, normalMatrix, 2.0f);
  ASSERT_EQ(lf.size(), 2 * m.triangleCount());
  for (std::size_t f = 0; f < m.triangleCount(); ++f) {
    glm::vec3 c(0.0f);
    for (int k = 0; k < 3; ++k) c += m.positions[m.indices[3 * f + k]] / 3.0f;
    EXPECT_LT(glm::length(lf[2 * f] - glm::vec3(world * glm::vec4(c, 1.0f))), 1e-5f);
    EXPECT_NEAR(glm::length(lf[2 * f + 1] - lf[2 * f]), 2.0f, 1e-5f);
  }
  // A zero normal (a hand-made ShadedMesh) still gives a finite arrow of the asked length.
  ShadedMesh bad;
  bad.vertices.push_back({glm::vec3(0.0f), glm::vec2(0.0f), glm::vec3(0.0f)});
  const std::vector<glm::vec3> lb = normalArrowLines(bad, glm::mat4(1.0f), glm::mat3(1.0f), 1.0f);
  ASSERT_EQ(lb.size(), 2u);
  EXPECT_NEAR(glm::length(lb[1] - lb[0]), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace lightlab
