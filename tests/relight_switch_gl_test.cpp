// Face <-> vertex switches on the relight path: smooth targets keep the face normal too, so a switch
// relights; started flat, the first switch to smooth rasterises once. A model's first picture drawn
// straight, its targets the draw after. Each against a full redraw of its mode.
#include <gtest/gtest.h>

#include "relight_test_util.hpp"

namespace lightlab {
namespace {

using namespace relight_test;

TEST(RelightCounters, FaceVertexSwitchRecomputesNothing) {
  const Scene scene = makeBuiltin("sphere:20000");
  Viewport v(scene);
  Settings s = small();
  s.normals.mode = NormalMode::Vertex;
  v.draw(s);
  const RenderCounters before = v.counters();
  for (int i = 0; i < 6; ++i) {
    s.normals.mode = i % 2 == 0 ? NormalMode::Face : NormalMode::Vertex;
    EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1);
  }
  // The smooth rasterisation kept the face normals too: every switch is a relight pass (and the face
  // view's relight program was built with the targets).
  expectOnlyRelit(v.counters() - before, 6);
}

// Started flat, the targets hold no smooth normals: the first switch to smooth rasterises (and computes
// the vertex normals) once; from then on both kinds are cached and the switches only relight.
TEST(RelightCounters, FaceFirstRasterisesOnceForSmooth) {
  const Scene scene = makeBuiltin("sphere:20000");
  Viewport v(scene);
  Settings s = small();
  s.normals.mode = NormalMode::Face;
  v.draw(s);
  EXPECT_EQ(v.counters().normalRecomputes, 0u);
  RenderCounters before = v.counters();
  s.normals.mode = NormalMode::Vertex;
  EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1);
  RenderCounters d = v.counters() - before;
  EXPECT_EQ(d.rasterizations, 1u);
  EXPECT_EQ(d.normalRecomputes, 1u);
  before = v.counters();
  for (int i = 0; i < 4; ++i) {
    s.normals.mode = i % 2 == 0 ? NormalMode::Face : NormalMode::Vertex;
    EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1) << i;
  }
  d = v.counters() - before;
  EXPECT_EQ(d.rasterizations, 0u);
  EXPECT_EQ(d.normalRecomputes, 0u);
  // Other smooth settings are other normals: those rasterise again.
  s.normals.weighting = Weighting::Angle;
  before = v.counters();
  EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1);
  EXPECT_EQ((v.counters() - before).rasterizations, 1u);
}

// A model's first picture drawn straight (drawNextDirect), its targets made by the draw after: the
// same picture both times, and from then on a light change only relights.
TEST(RelightCounters, DirectFirstPictureThenTargets) {
  const Scene scene = makeBuiltin("sphere:20000");
  Viewport v(scene);
  Settings s = small();
  v.renderer.drawNextDirect();
  const Pixels first = v.draw(s);
  EXPECT_EQ(maxDifference(first, fullRedraw(scene, s)), 0);
  EXPECT_EQ(v.counters().rasterizations, 1u);
  EXPECT_EQ(v.counters().relightPasses, 0u);
  EXPECT_TRUE(v.renderer.targetsPending());
  EXPECT_FALSE(v.renderer.sampleSurface(80, 60).hit);  // no targets yet
  const Pixels second = v.draw(s);
  EXPECT_LE(maxDifference(second, first), 1);
  EXPECT_FALSE(v.renderer.targetsPending());
  EXPECT_EQ(v.counters().rasterizations, 2u);
  EXPECT_EQ(v.counters().relightPasses, 0u);  // the rasterisation shaded its own picture
  EXPECT_TRUE(v.renderer.sampleSurface(80, 60).hit);
  s.light.direction = {0.3f, -0.5f, -0.8f};
  v.draw(s);
  EXPECT_EQ(v.counters().rasterizations, 2u);
  EXPECT_EQ(v.counters().relightPasses, 1u);
  // Per-vertex shading never makes targets: nothing is left pending.
  s.shading = Shading::Vertex;
  v.renderer.drawNextDirect();
  v.draw(s);
  EXPECT_FALSE(v.renderer.targetsPending());
}

// Each golden scene drawn smooth, then switched to flat and back: both relit from the one rasterisation,
// each equal to a full redraw of its mode (mirrored, stretched and double-sided scenes among them).
TEST(RelightPictures, FaceVertexSwitchEqualsFullRedrawOnEveryGoldenScene) {
  for (const SceneCase& c : kGoldenScenes) {
    Settings s = loadSettingsFile(
        (std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / (std::string(c.golden) + ".png")).string());
    if (s.shading != Shading::Fragment) continue;
    const Scene scene = sceneOf(c);
    Viewport v(scene, {}, s.output.width, s.output.height);
    s.normals.mode = NormalMode::File;
    v.draw(s);
    const RenderCounters before = v.counters();
    for (NormalMode mode : {NormalMode::Face, NormalMode::File}) {
      s.normals.mode = mode;
      EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1) << c.golden << " mode " << int(mode);
    }
    EXPECT_EQ((v.counters() - before).rasterizations, 0u) << c.golden;
  }
}

// Switched to flat from smooth targets, a sample gives the face normal: the one a renderer that
// rasterised flat from the start reads, not the smooth normal beside it.
TEST(RelightSurface, SampleAfterASwitchToFacesGivesTheFaceNormal) {
  const Scene scene = makeBuiltin("sphere:200");  // coarse: face and smooth normals differ visibly
  Settings s = small();
  s.normals.mode = NormalMode::File;
  Viewport switched(scene, {}, 200, 200), flat(scene, {}, 200, 200);
  switched.draw(s);
  s.normals.mode = NormalMode::Face;
  switched.draw(s);
  flat.draw(s);
  int compared = 0, differFromSmooth = 0;
  for (int y = 10; y < 200; y += 17)
    for (int x = 10; x < 200; x += 17) {
      const SurfaceSample a = switched.renderer.sampleSurface(x, y), b = flat.renderer.sampleSurface(x, y);
      ASSERT_EQ(a.hit, b.hit);
      if (!a.hit) continue;
      ++compared;
      EXPECT_GT(glm::dot(a.normal, b.normal), 0.99999f) << x << "," << y;
      differFromSmooth += glm::dot(a.normal, glm::normalize(a.position)) < 0.9995f;
    }
  EXPECT_GT(compared, 20);
  EXPECT_GT(differFromSmooth, compared / 2);  // the coarse facets really are off the sphere
}

}  // namespace
}  // namespace lightlab
