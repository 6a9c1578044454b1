// The normal arrows' geometry (render/normals/arrow_lines.cpp): the automatic length from a mesh's edges,
// the density limit, face arrows at the face centres, and the screen-facing shafts and heads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

#include "builtin_models.hpp"
#include "normals.hpp"

namespace lightlab {
namespace {

// Two right triangles making a w x h rectangle: edges w, h and the diagonal, each triangle.
Mesh rectangle(float w, float h) {
  Mesh m;
  m.positions = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST(ArrowLines, MeanEdgeLengthOfKnownEdges) {
  const double diagonal = std::sqrt(3.0 * 3.0 + 4.0 * 4.0);  // 5
  EXPECT_NEAR(meanEdgeLength(rectangle(3, 4), glm::mat4(1.0f)), (3.0 + 4.0 + diagonal) / 3.0, 1e-9);
  // In world units: a node scale of 2 doubles every edge.
  EXPECT_NEAR(meanEdgeLength(rectangle(3, 4), glm::scale(glm::mat4(1.0f), glm::vec3(2.0f))), 8.0, 1e-6);
  EXPECT_EQ(meanEdgeLength(Mesh{}, glm::mat4(1.0f)), 0.0);
  // The default length: 1.5 edges, 1.5 x sqrt(k) edges when every k-th vertex has an arrow.
  EXPECT_NEAR(autoArrowLength(4.0, 1.0), 6.0, 1e-12);
  EXPECT_NEAR(autoArrowLength(4.0, 25.0), 30.0, 1e-12);
  EXPECT_NEAR(surfaceArea(rectangle(3, 4), glm::mat4(1.0f)), 12.0, 1e-9);
}

TEST(ArrowLines, DensityCap) {
  EXPECT_EQ(arrowStride(1999, 2000), 1u);
  EXPECT_EQ(arrowStride(2000, 2000), 1u);
  EXPECT_EQ(arrowStride(2001, 2000), 2u);
  EXPECT_EQ(arrowStride(100000, 2000), 50u);
  EXPECT_EQ(arrowStride(100000, 0), 1u);  // 0: no limit
  // The dense sphere: at most the limit, and not far under it.
  const Scene sphere = makeBuiltin("sphere:200000");
  NormalSettings ns;
  ns.mode = NormalMode::Vertex;
  const ShadedMesh shaded = buildShadedMesh(sphere.meshes[0], ns);
  for (int limit : {2000, 777, 1}) {
    const std::size_t stride = arrowStride(shaded.vertices.size(), limit);
    const auto arrows = normalArrows(shaded, glm::mat4(1.0f), glm::mat3(1.0f), 0.1f, stride);
    EXPECT_LE(arrows.size(), std::size_t(limit));
    EXPECT_GE(arrows.size(), std::size_t(limit) / 2 + 1);
    if (arrows.size() > 1) {
      EXPECT_EQ(arrows[1].base, shaded.vertices[stride].m_pos);  // every stride-th vertex
    }
  }
}

// The mean distance from each foot to its nearest other foot.
double meanNearest(const std::vector<NormalArrow>& arrows) {
  double sum = 0.0;
  for (std::size_t i = 0; i < arrows.size(); ++i) {
    double best = 1e300;
    for (std::size_t j = 0; j < arrows.size(); ++j)
      if (j != i) best = std::min(best, double(glm::length(arrows[i].base - arrows[j].base)));
    sum += best;
  }
  return sum / double(arrows.size());
}

TEST(ArrowLines, DensityCapSpreadOverTheSurface) {
  const Scene sphere = makeBuiltin("sphere:200000");
  NormalSettings ns;
  ns.mode = NormalMode::Vertex;
  const ShadedMesh shaded = buildShadedMesh(sphere.meshes[0], ns);
  const auto all = normalArrows(shaded, glm::mat4(1.0f), glm::mat3(1.0f), 0.1f);
  const double area = surfaceArea(sphere.meshes[0], glm::mat4(1.0f));
  EXPECT_NEAR(area, 4.0 * 3.14159265358979 * std::pow(sphere.bounds.radius(), 2), 0.01 * area);
  for (int limit : {2000, 500}) {
    const auto kept = spreadArrows(all, limit, area);
    EXPECT_LE(kept.size(), std::size_t(limit));
    EXPECT_GE(kept.size(), std::size_t(limit) / 2);
    // Evenly spread: N points evenly on area A stand about sqrt(A / N) apart; every k-th vertex of a
    // ring-by-ring sphere puts feet of neighbouring rings next to each other (0.3 of that at 2000; 0.83
    // spread).
    const double spacing = std::sqrt(area / double(kept.size()));
    EXPECT_GT(meanNearest(kept), 0.7 * spacing) << limit;
    // The measure tells the two apart: the plain stride fails it.
    const auto strided =
        normalArrows(shaded, glm::mat4(1.0f), glm::mat3(1.0f), 0.1f, arrowStride(all.size(), limit));
    if (limit == 2000) {
      EXPECT_LT(meanNearest(strided), 0.6 * std::sqrt(area / double(strided.size())));
    }
    std::printf("limit %d: spread %zu arrows, nearest %.3f of the spacing; every k-th %.3f\n", limit,
                kept.size(), meanNearest(kept) / spacing,
                meanNearest(strided) / std::sqrt(area / double(strided.size())));
  }
  EXPECT_EQ(spreadArrows(all, 0, area).size(), all.size());
}

TEST(ArrowLines, FaceArrowsStartAtCentroids) {
  const Scene cube = makeBuiltin("cube");
  const Mesh& mesh = cube.meshes[0];
  NormalSettings ns;
  ns.mode = NormalMode::Face;
  const ShadedMesh shaded = buildShadedMesh(mesh, ns);
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 0));
  const auto arrows = normalArrows(shaded, world, glm::mat3(1.0f), 0.25f);
  ASSERT_EQ(arrows.size(), mesh.triangleCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    // From the mesh itself, not the shaded streams: the centroid and the face normal.
    const glm::vec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                    c = mesh.positions[mesh.indices[3 * t + 2]];
    const glm::vec3 centroid = (a + b + c) / 3.0f + glm::vec3(5, 0, 0);
    const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
    EXPECT_LT(glm::length(arrows[t].base - centroid), 1e-5f) << "face " << t;
    EXPECT_LT(glm::length(arrows[t].tip - (centroid + 0.25f * normal)), 1e-5f) << "face " << t;
  }
}

TEST(ArrowLines, SceneArrowLengths) {
  ArrowSettings automatic;
  automatic.maxArrows = 0;  // every vertex: 1.5 mean edges
  NormalSettings ns;
  ns.mode = NormalMode::Vertex;
  const Scene sphere = makeBuiltin("sphere:20000");
  const ShadedMesh shaded = buildShadedMesh(sphere.meshes[0], ns);
  auto streams = [&](int) -> const ShadedMesh& { return shaded; };
  const double edge = meanEdgeLength(sphere.meshes[0], sphere.instances[0].world);
  for (const NormalArrow& a : sceneArrows(sphere, automatic, NormalMatrixMode::InverseTranspose, streams))
    ASSERT_NEAR(glm::length(a.tip - a.base), 1.5 * edge, 1e-5 * edge);
  // A fraction of the bounding radius when set.
  ArrowSettings fixed = automatic;
  fixed.length = 0.2f;
  for (const NormalArrow& a : sceneArrows(sphere, fixed, NormalMatrixMode::InverseTranspose, streams))
    ASSERT_NEAR(glm::length(a.tip - a.base), 0.2 * sphere.bounds.radius(), 1e-5);
  // The cube's edges are longer than a quarter of its radius: the ceiling holds.
  const Scene cube = makeBuiltin("cube");
  const ShadedMesh cubeStreams = buildShadedMesh(cube.meshes[0], ns);
  ASSERT_GT(1.5 * meanEdgeLength(cube.meshes[0], cube.instances[0].world), 0.25 * cube.bounds.radius());
  for (const NormalArrow& a : sceneArrows(cube, automatic, NormalMatrixMode::InverseTranspose,
                                          [&](int) -> const ShadedMesh& { return cubeStreams; }))
    ASSERT_NEAR(glm::length(a.tip - a.base), 0.25 * cube.bounds.radius(), 1e-5);
}

// One arrow straight up the screen, from the centre, under an identity view: NDC = world.
std::vector<glm::vec3> upArrow(float widthPx, bool heads) {
  return arrowTriangles({{{0, 0, 0}, {0, 0.5f, 0}}}, glm::mat4(1.0f), {200.0f, 100.0f}, widthPx, heads);
}

float maxAbsX(const std::vector<glm::vec3>& v, std::size_t from, std::size_t to) {
  float m = 0.0f;
  for (std::size_t i = from; i < to; ++i) m = std::max(m, std::abs(v[i].x));
  return m;
}

TEST(ArrowLines, ShaftsHaveTheirWidthAndHeadsAreThere) {
  const float ndcPerPixelX = 2.0f / 200.0f;
  const auto plain = upArrow(4.0f, false);
  ASSERT_EQ(plain.size(), 6u);                                    // one quad
  EXPECT_NEAR(maxAbsX(plain, 0, 6), 2.0f * ndcPerPixelX, 1e-6f);  // 4 px wide: 2 px each side
  const auto headed = upArrow(4.0f, true);
  ASSERT_EQ(headed.size(), 9u);  // a quad and a head triangle
  EXPECT_NEAR(maxAbsX(headed, 0, 6), 2.0f * ndcPerPixelX, 1e-6f);
  EXPECT_NEAR(maxAbsX(headed, 6, 9), kArrowHeadWidths * 2.0f * ndcPerPixelX, 1e-6f);
  // The head ends at the tip and starts where the shaft does.
  float top = -1.0f, headBase = 1.0f;
  for (std::size_t i = 6; i < 9; ++i) {
    top = std::max(top, headed[i].y);
    headBase = std::min(headBase, headed[i].y);
  }
  EXPECT_NEAR(top, 0.5f, 1e-6f);
  EXPECT_NEAR(headBase, 0.5f * (1.0f - kArrowHeadLength), 1e-6f);
  float shaftTop = -1.0f;
  for (std::size_t i = 0; i < 6; ++i) shaftTop = std::max(shaftTop, headed[i].y);
  EXPECT_NEAR(shaftTop, headBase, 1e-6f);
}

TEST(ArrowLines, EndOnIsADotAndBehindTheEyeIsLeftOut) {
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 10.0f);
  // Along the view axis: it projects to a point, drawn as a head-wide square.
  const auto dot = arrowTriangles({{{0, 0, -2}, {0, 0, -1}}}, proj, {100, 100}, 2.0f, true);
  ASSERT_EQ(dot.size(), 6u);
  EXPECT_NEAR(maxAbsX(dot, 0, 6), kArrowHeadWidths * 1.0f * 0.02f, 1e-6f);
  // An end behind the eye (w <= 0) would fold over the screen: left out.
  EXPECT_TRUE(arrowTriangles({{{0, 0, -2}, {0, 0, 1}}}, proj, {100, 100}, 2.0f, true).empty());
}

}  // namespace
}  // namespace lightlab
