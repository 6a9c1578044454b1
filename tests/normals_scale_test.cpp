// Normals at any finite scale: random meshes with degenerate and sliver triangles, scaled by 10^k for
// k in -30..30 (positions or offsets), give the normals they have at unit scale; tiny file normals
// renormalise to unit length; vertices whose normal fell back are counted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/glm.hpp>
#include <random>
#include <vector>

#include "builtin_models.hpp"
#include "normals.hpp"
#include "unit_vector.hpp"

namespace lightlab {
namespace {

// A bumpy open surface on a jittered grid, with a seam of duplicated vertices (for weld), plus the
// troublesome triangles: repeated indices, exactly collinear triples, needles (one edge 1/40 of the
// others: rounding the scaled positions, 6e-8 of the mesh's size, turns a needle's normal by about
// 6e-8 / its short side, so a thinner one would differ by its input's rounding, not by the code) and caps
// flatter than the degeneracy threshold (apex 1e-7 off the base, so they stay degenerate after any rounding
// of the scaled positions).
Mesh randomMesh(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  std::uniform_real_distribution<float> bump(-0.4f, 0.4f);
  const int n = 9;
  Mesh m;
  const float a = bump(rng), b = bump(rng);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = (float(i) + jitter(rng)) / float(n - 1) * 2.0f - 1.0f;
      const float y = (float(j) + jitter(rng)) / float(n - 1) * 2.0f - 1.0f;
      m.positions.push_back({x, y, a * std::sin(3.0f * x) + b * std::cos(2.0f * y) + 0.05f * jitter(rng)});
    }
  auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * n + i); };
  // Column 4 duplicated: triangles right of it use the copies, so only welding joins the two sides.
  std::vector<std::uint32_t> copy(n);
  for (int j = 0; j < n; ++j) {
    copy[j] = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back(m.positions[at(4, j)]);
  }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      auto v = [&](int ii, int jj) { return (ii == 4 && i >= 4) ? copy[jj] : at(ii, jj); };
      m.indices.insert(m.indices.end(), {v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  std::uniform_int_distribution<int> pick(0, n * n - 1);
  for (int k = 0; k < 12; ++k) {
    const auto p = static_cast<std::uint32_t>(pick(rng)), q = static_cast<std::uint32_t>(pick(rng));
    if (p == q) continue;
    const glm::vec3 pp = m.positions[p], pq = m.positions[q];
    const auto extra = static_cast<std::uint32_t>(m.positions.size());
    switch (k % 4) {
      case 0:  // repeated index
        m.indices.insert(m.indices.end(), {p, p, q});
        break;
      case 1:  // collinear: the midpoint
        m.positions.push_back(0.5f * (pp + pq));
        m.indices.insert(m.indices.end(), {p, extra, q});
        break;
      case 2: {  // needle: the apex 1/40 of |pq| beside q
        const glm::vec3 side = glm::normalize(glm::cross(pq - pp, glm::vec3(0.3f, 0.5f, 0.8f)));
        m.positions.push_back(pq + side * (glm::length(pq - pp) * 0.025f));
        m.indices.insert(m.indices.end(), {p, q, extra});
        break;
      }
      default: {  // cap: the apex 1e-7 of |pq| off the midpoint
        const glm::vec3 side = glm::normalize(glm::cross(pq - pp, glm::vec3(0.3f, 0.5f, 0.8f)));
        m.positions.push_back(0.5f * (pp + pq) + side * (glm::length(pq - pp) * 1e-7f));
        m.indices.insert(m.indices.end(), {p, q, extra});
        break;
      }
    }
  }
  return m;
}

Mesh scaled(const Mesh& m, double scale, double offset) {
  Mesh s = m;
  for (glm::vec3& p : s.positions) p = glm::vec3((glm::dvec3(p) + glm::dvec3(offset)) * scale);
  return s;
}

// The normal each corner is drawn with.
std::vector<glm::vec3> cornerNormals(const ShadedMesh& s) {
  std::vector<glm::vec3> out;
  for (std::uint32_t i : s.indices) out.push_back(s.vertices[i].m_normal);
  return out;
}

double largestDifference(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const glm::dvec3 d = glm::dvec3(a[i]) - glm::dvec3(b[i]);
    worst = std::max({worst, std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    if (!std::isfinite(d.x + d.y + d.z)) return INFINITY;
  }
  return worst;
}

std::vector<NormalSettings> everySetting() {
  std::vector<NormalSettings> all;
  NormalSettings face;
  face.mode = NormalMode::Face;
  all.push_back(face);
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max})
    for (bool weld : {false, true})
      for (float crease : {180.0f, 40.0f}) {
        NormalSettings s;
        s.mode = NormalMode::Vertex;
        s.weighting = w;
        s.weld = weld;
        s.creaseDeg = crease;
        all.push_back(s);
      }
  return all;
}

TEST(NormalsScale, RandomMeshesHaveTheirUnitScaleNormalsAtEveryPowerOfTen) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Mesh unit = randomMesh(seed);
    for (const NormalSettings& settings : everySetting()) {
      const std::vector<glm::vec3> expected = cornerNormals(buildShadedMesh(unit, settings));
      for (int k = -30; k <= 30; ++k) {
        const Mesh m = scaled(unit, std::pow(10.0, k), 0.0);
        const ShadedMesh s = buildShadedMesh(m, settings);
        ASSERT_EQ(s.indices.size(), unit.indices.size());
        EXPECT_LE(largestDifference(cornerNormals(s), expected), 1e-5)
            << "seed " << seed << " scale 1e" << k << " mode " << int(settings.mode) << " weighting "
            << int(settings.weighting) << " weld " << settings.weld << " crease " << settings.creaseDeg;
      }
    }
  }
}

TEST(NormalsScale, TwoThreadsAgreeWithOneAtExtremeScales) {
  // Large enough for the threaded split; the local-frame rerun must keep threads and ranges right.
  Mesh big = randomMesh(7);
  const Mesh tile = big;
  for (int c = 1; c < 400; ++c) {
    const auto base = static_cast<std::uint32_t>(big.positions.size());
    for (const glm::vec3& p : tile.positions)
      big.positions.push_back(p + glm::vec3(2.5f * float(c % 20), 2.5f * float(c / 20), 0.0f));
    for (std::uint32_t i : tile.indices) big.indices.push_back(base + i);
  }
  // Powers of two scale exactly (the local frame's re-centring still rounds, within 1e-5 for the
  // needles); at 10^k one and two threads must agree.
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    const std::vector<glm::vec3> expected = vertexNormals(big.positions, big.indices, w, 1);
    for (int k : {-120, -70, 70, 120}) {
      const Mesh m = scaled(big, std::ldexp(1.0, k), 0.0);
      EXPECT_LE(largestDifference(vertexNormals(m.positions, m.indices, w, 2), expected), 1e-5)
          << int(w) << " " << k;
    }
    for (int k : {-30, 30}) {
      const Mesh m = scaled(big, std::pow(10.0, k), 0.0);
      EXPECT_LE(largestDifference(vertexNormals(m.positions, m.indices, w, 2),
                                  vertexNormals(m.positions, m.indices, w, 1)),
                1e-6)
          << int(w) << " " << k;
    }
  }
}

TEST(NormalsScale, FaceNormalOfAHugeAndATinyTriangleIsItsAnalyticNormal) {
  // The right triangle (0,0,0), (s,0,0), (0,s,0) faces +Z at any s; (0,0,0), (s,0,0), (0,0,s) faces -Y.
  for (double s : {1e-38, 1e-30, 1e-20, 1e-12, 1.0, 1e12, 1e20, 1e30, 1e38}) {
    const float f = float(s);
    const std::vector<glm::vec3> pos = {{0, 0, 0}, {f, 0, 0}, {0, f, 0}, {0, 0, f}};
    const std::vector<glm::vec3> n = faceNormals(pos, {0, 1, 2, 0, 1, 3});
    EXPECT_EQ(n[0], glm::vec3(0, 0, 1)) << s;
    EXPECT_EQ(n[1], glm::vec3(0, -1, 0)) << s;
  }
}

TEST(NormalsScale, PositionsAtTheEdgesOfFloatRangeGiveTheAnalyticNormal) {
  // +-3e38 edges overflow a float subtraction (6e38 > FLT_MAX); the double path still sees +Z.
  const float h = 3e38f;
  const std::vector<glm::vec3> pos = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    for (const glm::vec3& n : vertexNormals(pos, idx, w, 1)) EXPECT_EQ(n, glm::vec3(0, 0, 1)) << int(w);
  }
  for (const glm::vec3& n : faceNormals(pos, idx)) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(NormalsScale, TinyAndHugeFileNormalsRenormaliseToUnitLength) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.indices = {0, 1, 2, 1, 3, 2};
  m.normals = {{1e-22f, 0, 0}, {0, 3e-23f, 4e-23f}, {3e38f, 3e38f, 3e38f}, {1e-45f, -1e-45f, 0}};
  NormalSettings s;
  s.mode = NormalMode::File;
  const ShadedMesh out = buildShadedMesh(m, s);
  const float r = 1.0f / std::sqrt(3.0f), h = 1.0f / std::sqrt(2.0f);
  const glm::vec3 expected[4] = {{1, 0, 0}, {0, 0.6f, 0.8f}, {r, r, r}, {h, -h, 0}};
  for (int v = 0; v < 4; ++v) {
    const glm::vec3 n = out.vertices[v].m_normal;
    EXPECT_NEAR(glm::length(glm::dvec3(n)), 1.0, 1e-6) << v;
    EXPECT_LE(glm::length(n - expected[v]), 1e-6f) << v;
  }
  EXPECT_EQ(out.fallbackNormals, 0u);
}

TEST(NormalsScale, ScaleSafeNormalizeTakesAnyFiniteNonZeroVector) {
  glm::vec3 u;
  ASSERT_TRUE(scaleSafeNormalize(glm::vec3(0, 0, -1e-30f), u));
  EXPECT_EQ(u, glm::vec3(0, 0, -1));
  ASSERT_TRUE(scaleSafeNormalize(glm::vec3(3e38f), u));
  EXPECT_NEAR(u.x, 1.0 / std::sqrt(3.0), 1e-7);
  EXPECT_EQ(u.x, u.z);
  ASSERT_TRUE(scaleSafeNormalize(glm::vec3(1e-45f, 0, 0), u));
  EXPECT_EQ(u, glm::vec3(1, 0, 0));
  EXPECT_FALSE(scaleSafeNormalize(glm::vec3(0.0f), u));
  EXPECT_FALSE(scaleSafeNormalize(glm::vec3(0, INFINITY, 0), u));
  EXPECT_FALSE(scaleSafeNormalize(glm::vec3(0, NAN, 1), u));
}

TEST(NormalsScale, VerticesWhoseNormalFellBackAreCounted) {
  // A quad (4 vertices), vertex 4 used only by a zero-area triangle, vertex 5 used by nothing.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 2, 2}, {5, 5, 5}};
  m.indices = {0, 1, 2, 0, 2, 3, 4, 4, 1};
  NormalSettings s;
  s.mode = NormalMode::Vertex;
  for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    s.weighting = w;
    for (bool weld : {false, true}) {
      s.weld = weld;
      s.creaseDeg = 180.0f;
      EXPECT_EQ(buildShadedMesh(m, s).fallbackNormals, 1u) << int(w);
      s.creaseDeg = 30.0f;
      EXPECT_EQ(buildShadedMesh(m, s).fallbackNormals, 1u) << int(w) << " creased";
    }
  }
  s.mode = NormalMode::Face;
  EXPECT_EQ(buildShadedMesh(m, s).fallbackNormals, 3u);  // the degenerate triangle's corners
  // A flat +Z quad is +Z by right, not by fallback.
  m.indices = {0, 1, 2, 0, 2, 3};
  s.mode = NormalMode::Vertex;
  EXPECT_EQ(buildShadedMesh(m, s).fallbackNormals, 0u);
  // File normals: a zero one is repaired from the computed normal, which for vertex 4 falls back.
  m.indices = {0, 1, 2, 0, 2, 3, 4, 4, 1};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 0, 1}};
  s.mode = NormalMode::File;
  const ShadedMesh f = buildShadedMesh(m, s);
  EXPECT_EQ(f.fallbackNormals, 1u);
  EXPECT_EQ(f.vertices[3].m_normal, glm::vec3(0, 0, 1));
}

TEST(NormalsScale, PrecisionFarFromTheOriginFollowsFloatSpacing) {
  // A unit sphere (32 x 64: edges about 0.05) baked at offset D in float positions: each position is
  // rounded by up to D * 2^-24, so a normal turns by at most about D * 6e-8 / 0.05 rad on top of the
  // mesh's own discretisation error (uniform weights against the analytic normals, 0.06 degrees).
  // Vertices fall back only once the rounding reaches the edge length (D = 1e7 here).
  const Mesh unit = makeUvSphere(32, 64);
  std::printf("offset  mean deg  max deg  fallbacks\n");
  double baseline = 0.0;
  for (int e = 0; e <= 7; ++e) {
    const double d = std::pow(10.0, e);
    Mesh m = unit;
    for (glm::vec3& p : m.positions) p = glm::vec3(glm::dvec3(p) + glm::dvec3(d, 0.5 * d, 0.0));
    NormalSettings s;
    s.mode = NormalMode::Vertex;
    const ShadedMesh out = buildShadedMesh(m, s);
    double sum = 0.0, worst = 0.0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      const glm::dvec3 a(out.vertices[v].m_normal), b(unit.normals[v]);
      const double deg = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 57.29577951308232;
      sum += deg;
      worst = std::max(worst, deg);
    }
    const double mean = sum / double(m.positions.size());
    std::printf("1e%d  %9.4f  %7.2f  %zu\n", e, mean, worst, out.fallbackNormals);
    if (e == 0) baseline = mean;
    EXPECT_LE(mean, baseline + d * 6e-8 / 0.05 * 57.29577951308232) << "offset 1e" << e;
    if (e <= 6) {
      EXPECT_EQ(out.fallbackNormals, 0u) << "offset 1e" << e;
    } else {
      EXPECT_GT(out.fallbackNormals, 0u) << "offset 1e" << e;
    }
  }
  EXPECT_LT(baseline, 0.1);
}

}  // namespace
}  // namespace lightlab
