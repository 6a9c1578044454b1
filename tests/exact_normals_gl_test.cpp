// One answer to "are this model's normals exact?": the accuracy report and the error map read the same
// hasExactNormals, so for every kind of model they measure the same thing (an error against exact
// normals, a difference from a file's normals, or the weightings' disagreement).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "accuracy.hpp"
#include "builtin_models.hpp"
#include "camera.hpp"
#include "error_map_view.hpp"
#include "gl_test_util.hpp"
#include "gltf_export.hpp"
#include "scene_source.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

using Measure = AccuracyOptionReport::Measure;

Measure reportMeasure(const Scene& scene) {
  AccuracyOptions o;
  o.width = 96;
  o.height = 72;
  o.frames = 1;
  o.runs = 1;
  o.msaaChoices = {0};
  return measureAccuracy(scene, Settings{}, o).find(AccuracyOption::Weighting)->measure;
}

ErrorMapMeasure mapMeasure(const Scene& scene) {
  Renderer renderer;
  renderer.setScene(&scene);
  const Settings s;
  ErrorMapView view;
  view.update(scene, 1, renderer, s, cameraMatrices(s.camera, scene.bounds, 4.0f / 3.0f), {96, 72});
  return view.measure();
}

TEST(ExactNormals, TheReportAndTheErrorMapAgreeOnEveryKindOfModel) {
  test::ensureContext();
  const std::string file = test::outputPath("exact_normals", "cube.gltf");
  exportGltf(file, makeBuiltin("cube"), Settings{});
  const std::pair<const char*, Measure> cases[] = {
      {"builtin:pyramid", Measure::Disagreement}, {"builtin:cube", Measure::Error},
      {"builtin:plane", Measure::Error},          {"builtin:sphere:300", Measure::Error},
      {"builtin:torus:500", Measure::Error},      {file.c_str(), Measure::DifferenceFromFile}};
  for (const auto& [source, expected] : cases) {
    SCOPED_TRACE(source);
    const Scene scene = loadScene(source);
    const Measure report = reportMeasure(scene);
    EXPECT_EQ(report, expected);
    const ErrorMapMeasure map = mapMeasure(scene);
    const ErrorMapMeasure same = report == Measure::Error                ? ErrorMapMeasure::Exact
                                 : report == Measure::DifferenceFromFile ? ErrorMapMeasure::FileNormals
                                                                         : ErrorMapMeasure::Disagreement;
    EXPECT_EQ(map, same);
  }
}

// The cube's flat normals are exact: its unwelded vertex normals (four vertices a face) are exactly
// them, and welding the corners with angle weights (each face's corner angle is 90 degrees) bends every
// one onto the corner's diagonal, the angle between a diagonal and an axis away.
TEST(ExactNormals, TheCubesErrorIsZeroUnweldedAndTheCornerAngleWelded) {
  test::ensureContext();
  AccuracyOptions o;
  o.width = 96;
  o.height = 72;
  o.frames = 1;
  o.runs = 1;
  Settings s;
  s.normals.weighting = Weighting::Angle;
  const AccuracyReport r = measureAccuracy(makeBuiltin("cube"), s, o);
  const AccuracyOptionReport* w = r.find(AccuracyOption::Weighting);
  ASSERT_EQ(w->measure, Measure::Error);
  for (const AccuracyChoice& c : w->choices) EXPECT_LT(c.error.max, 1e-4) << c.name;
  const AccuracyOptionReport* weld = r.find(AccuracyOption::Weld);
  ASSERT_EQ(weld->choices.size(), 1u);
  EXPECT_NEAR(weld->choices[0].error.max, glm::degrees(std::acos(1.0 / std::sqrt(3.0))), 1e-3);
}

}  // namespace
}  // namespace lightlab
