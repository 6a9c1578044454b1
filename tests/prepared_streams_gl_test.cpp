// Streams built off the GL thread (prepareStreams) and handed to Renderer::setScene: the first draw
// uploads them instead of building its own, and only when they are for the settings it draws with.
#include <gtest/gtest.h>

#include "builtin_models.hpp"
#include "gl_test_util.hpp"
#include "prepared_streams.hpp"

namespace lightlab {
namespace {

std::vector<std::uint8_t> drawWith(const Scene& scene, const Settings& s, PreparedStreams* prepared,
                                   RenderCounters* counters, double* normalsMs) {
  test::ensureContext();
  OffscreenTarget target(s.output.width, s.output.height, 0);
  Renderer renderer;
  if (prepared)
    renderer.setScene(&scene, std::move(*prepared));
  else
    renderer.setScene(&scene);
  renderer.draw(s, target.renderTarget());
  *counters = renderer.stats().counters;
  *normalsMs = renderer.stats().normalsMs;
  return target.readRgba();
}

Settings smallSettings() {
  Settings s;
  s.output.width = 160;
  s.output.height = 120;
  s.normals.mode = NormalMode::Vertex;
  s.normals.weighting = Weighting::Area;
  return s;
}

TEST(PreparedStreams, TheFirstDrawUploadsThemAndDrawsTheSamePicture) {
  // A mesh without normals (the smoothing is real work) and two instances of it.
  Scene scene = makeBuiltin("torus");
  for (Mesh& m : scene.meshes) m.normals.clear();
  const Settings s = smallSettings();
  RenderCounters own, fromPrepared;
  double ownMs = 0, preparedMs = 0;
  const auto expected = drawWith(scene, s, nullptr, &own, &ownMs);
  PreparedStreams prepared = prepareStreams(scene, s);
  ASSERT_EQ(prepared.meshes.size(), scene.meshes.size());
  const auto picture = drawWith(scene, s, &prepared, &fromPrepared, &preparedMs);
  EXPECT_EQ(picture, expected);
  EXPECT_EQ(fromPrepared.normalRecomputes, own.normalRecomputes);  // counted, once per mesh
  EXPECT_GT(ownMs, 0.0);
  EXPECT_EQ(preparedMs, 0.0);  // no normals computed on this thread
}

TEST(PreparedStreams, StreamsForOtherSettingsAreNotUsed) {
  Scene scene = makeBuiltin("torus");
  for (Mesh& m : scene.meshes) m.normals.clear();
  Settings other = smallSettings();
  other.normals.weighting = Weighting::Uniform;
  PreparedStreams prepared = prepareStreams(scene, other);
  const Settings s = smallSettings();  // area weighting: other normals
  RenderCounters own, counters;
  double ownMs = 0, ms = 0;
  const auto expected = drawWith(scene, s, nullptr, &own, &ownMs);
  EXPECT_EQ(drawWith(scene, s, &prepared, &counters, &ms), expected);
  EXPECT_GT(ms, 0.0);  // built here, for the settings drawn
}

TEST(PreparedStreams, NoneForViewsThatReadNoNormals) {
  const Scene scene = makeBuiltin("torus");
  Settings s = smallSettings();
  s.view = ViewMode::Ambient;
  EXPECT_TRUE(prepareStreams(scene, s).meshes.empty());
  s = smallSettings();
  s.normals.mode = NormalMode::Face;  // flat from derivatives: positions only
  EXPECT_TRUE(prepareStreams(scene, s).meshes.empty());
  s.shading = Shading::Vertex;  // Gouraud flat shading draws face streams
  EXPECT_EQ(prepareStreams(scene, s).meshes.size(), scene.meshes.size());
}

}  // namespace
}  // namespace lightlab
