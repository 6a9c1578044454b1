// The reference surfaces and the exact picture: every vertex on its analytic surface with its exact
// normal, deterministic, about the asked size; and the CPU picture matching a far finer GPU render
// within 1/255 away from the silhouette, which is what makes it a reference for the pixel errors.
#include <gtest/gtest.h>

#include <cmath>

#include "accuracy.hpp"
#include "accuracy_exact.hpp"
#include "builtin_models.hpp"
#include "error.hpp"
#include "gl_test_util.hpp"
#include "reference_surfaces.hpp"

namespace lightlab {
namespace {

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

// The analytic surface seen along each vertex's own normal from outside: a ray from p + 0.01 n back
// along -n hits at p with the vertex's normal, for every vertex of every surface, both tessellations.
TEST(ReferenceSurfaces, VerticesLieOnTheSurfaceWithItsExactNormal) {
  for (SurfaceKind kind : surfaceKinds())
    for (bool irregular : {false, true}) {
      SCOPED_TRACE(std::string(toString(kind)) + (irregular ? " irregular" : " regular"));
      const Mesh m = makeSurfaceMesh({kind, 4000, irregular, 7});
      ASSERT_EQ(m.normals.size(), m.positions.size());
      EXPECT_GT(m.triangleCount(), 3000u);
      EXPECT_LT(m.triangleCount(), 5500u);
      double worstAngle = 0.0, worstDistance = 0.0;
      for (std::size_t v = 0; v < m.positions.size(); v += 7) {
        const glm::dvec3 p(m.positions[v]), n(m.normals[v]);
        // The height field's border is where its box ends: a ray from just outside it starts off the field.
        if (kind == SurfaceKind::HeightField && std::max(std::abs(p.x), std::abs(p.y)) > 0.999) continue;
        // The cylinder's rim (radius 0.6, half height 0.8: 1 from the centre) is on the crease itself.
        if (kind == SurfaceKind::Cylinder && std::abs(glm::length(p) - 1.0) < 1e-5) continue;
        EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
        const auto hit = intersectSurface(kind, p + 1e-3 * n, -n);
        ASSERT_TRUE(hit.has_value()) << v;
        worstDistance = std::max(worstDistance, glm::length(hit->point - p));
        worstAngle = std::max(worstAngle, angleDeg(hit->normal, n));
      }
      EXPECT_LT(worstDistance, 1e-5);  // float positions
      EXPECT_LT(worstAngle, 1e-3);
    }
}

TEST(ReferenceSurfaces, TrianglesFaceOutwardAndIrregularIsDeterministicAndDifferent) {
  for (SurfaceKind kind : surfaceKinds()) {
    SCOPED_TRACE(toString(kind));
    const Mesh a = makeSurfaceMesh({kind, 2000, true, 3}), b = makeSurfaceMesh({kind, 2000, true, 3});
    const Mesh c = makeSurfaceMesh({kind, 2000, true, 4}), r = makeSurfaceMesh({kind, 2000, false, 3});
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_NE(a.positions, c.positions);
    EXPECT_NE(a.positions, r.positions);
    for (std::size_t t = 0; t < a.indices.size(); t += 3) {
      const glm::dvec3 p0(a.positions[a.indices[t]]), p1(a.positions[a.indices[t + 1]]),
          p2(a.positions[a.indices[t + 2]]);
      const glm::dvec3 n = glm::dvec3(a.normals[a.indices[t]]) + glm::dvec3(a.normals[a.indices[t + 1]]) +
                           glm::dvec3(a.normals[a.indices[t + 2]]);
      ASSERT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), n), 0.0) << t;
    }
  }
}

TEST(ReferenceSurfaces, BuiltinNamesOpenThem) {
  const Scene e = makeBuiltin("ellipsoid:20000");
  EXPECT_NEAR(double(e.meshes[0].triangleCount()), 20000.0, 1000.0);
  EXPECT_EQ(e.source, "builtin:ellipsoid:20000");
  const Scene h = makeBuiltin("heightfield:20000:irregular");
  EXPECT_EQ(surfaceForSource(h.source)->kind, SurfaceKind::HeightField);
  EXPECT_TRUE(surfaceForSource(h.source)->irregular);
  EXPECT_TRUE(surfaceForSource("builtin:sphere:500").has_value());
  EXPECT_FALSE(surfaceForSource("builtin:cube").has_value());
  EXPECT_FALSE(surfaceForSource("/tmp/sphere.gltf").has_value());
  EXPECT_THROW(makeBuiltin("cylinder:abc"), Error);
  EXPECT_THROW(makeBuiltin("torus:100:bumpy"), Error);
  // The old built-ins are unchanged.
  EXPECT_EQ(makeBuiltin("sphere:2000").meshes[0].positions, makeUvSphere(22, 44).positions);
}

// The exact picture against the GPU's per-fragment render of a 1.3M-triangle tessellation with analytic
// normals (file mode): the camera, the pixel centres, the lighting and the rounding agree, so away from
// the silhouette every pixel is within 1/255. The same comparison at 500 triangles is clearly off, so the
// check can tell a coarse render from the limit.
TEST(ExactImage, MatchesAFarFinerRenderWithin1Over255) {
  test::ensureContext();
  Settings s;
  s.output.width = 160;
  s.output.height = 120;
  s.light.direction = {0.6f, -0.5f, -0.6f};
  for (const char* name : {"uvsphere", "ellipsoid", "torus", "cylinder", "heightfield"}) {
    SCOPED_TRACE(name);
    const SurfaceSpec fine = parseSurfaceSpec(std::string(name) + ":1300000");
    const Scene scene = makeSurfaceScene(fine);
    const auto exact = exactImage(scene, s, 160, 120);
    ASSERT_TRUE(exact.has_value());
    const std::vector<std::uint8_t> gpu = test::render(scene, s);
    // The GPU's coverage from its alpha over a transparent background, not from its colours: a covered
    // pixel drawn black (a lost normal, a dropped light) is an error the comparison must count.
    const std::vector<std::uint8_t> covered = test::coverageMask(scene, s, gpu);
    // The cylinder's rim is a crease: its pixels are silhouettes of a kind too.
    const auto interior = interiorMask(exact->covered, covered, 160, 120, 2);
    const ErrorStat e = pixelErrorStat(gpu, exact->rgba, interior);
    EXPECT_GT(e.samples, 2000u);
    EXPECT_LE(e.max, 1.0);
    // Both coverages agree away from the silhouette: the interior is most of what either covers.
    std::size_t exactCovered = 0;
    for (const auto c : exact->covered) exactCovered += c != 0;
    EXPECT_GT(double(e.samples), 0.8 * double(exactCovered));
  }
  const Scene coarse = makeSurfaceScene(parseSurfaceSpec("uvsphere:200"));
  const auto exact = exactImage(coarse, s, 160, 120);
  s.shading = Shading::Vertex;
  const std::vector<std::uint8_t> gpu = test::render(coarse, s);
  const std::vector<std::uint8_t> covered = test::coverageMask(coarse, s, gpu);
  EXPECT_GT(pixelErrorStat(gpu, exact->rgba, interiorMask(exact->covered, covered, 160, 120, 2)).max, 4.0);
}

TEST(ExactImage, StatisticsAreMeanP99AndMax) {
  // 100 pixels: 98 off by 1, one by 10, one by 50.
  std::vector<std::uint8_t> a(400, 100), b(400, 100), mask(100, 1);
  for (int p = 0; p < 100; ++p) b[std::size_t(p) * 4] = 101;
  b[4 * 10 + 1] = 110;
  b[4 * 20 + 2] = 150;
  const ErrorStat e = pixelErrorStat(a, b, mask);
  EXPECT_EQ(e.samples, 100u);
  EXPECT_DOUBLE_EQ(e.max, 50.0);
  EXPECT_DOUBLE_EQ(e.p99, 10.0);
  EXPECT_NEAR(e.mean, (98.0 + 10.0 + 50.0) / 100.0, 1e-12);
}

}  // namespace
}  // namespace lightlab
