// The accuracy figures against independent expectations on the reference surfaces: Max's weights exact
// on a sphere, uniform error falling with the tessellation, per-fragment closer to the exact picture than
// per-vertex, a file's normals reported as a difference, one row per configuration with its cost inside
// its spread, and progress and cancel. (How two measurements' spreads agree is timed in
// tests/bench/accuracy_gl_bench.cpp.)
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "accuracy.hpp"
#include "accuracy_test_util.hpp"
#include "gl_test_util.hpp"
#include "gltf_export.hpp"
#include "reference_surfaces.hpp"
#include "scene_source.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

const AccuracyOptions kSmall = test::smallAccuracy(3);

AccuracyReport measure(const Scene& scene, const Settings& settings = {}, AccuracyOptions o = kSmall) {
  test::ensureContext();
  return measureAccuracy(scene, settings, o);
}

const AccuracyChoice* find(const AccuracyReport& r, AccuracyOption option, const std::string& name) {
  for (const AccuracyChoice& c : r.find(option)->choices)
    if (c.name == name) return &c;
  return nullptr;
}

// Max's weights give the exact normal at a vertex whose neighbours lie on a sphere through it, however
// irregular the triangles: the error is float rounding of the positions (about 1e-7 relative, over
// edges of about 0.02: 3e-4 degrees), while the other weightings are off by tenths of a degree.
TEST(AccuracyMeasures, MaxWeightsAreExactOnTheSphere) {
  for (const char* source :
       {"builtin:icosphere:20000:irregular", "builtin:uvsphere:20000:irregular", "builtin:uvsphere:20000"}) {
    SCOPED_TRACE(source);
    const AccuracyReport r = measure(loadScene(source));
    EXPECT_EQ(r.find(AccuracyOption::Weighting)->measure, AccuracyOptionReport::Measure::Error);
    const AccuracyChoice* max = find(r, AccuracyOption::Weighting, "max");
    ASSERT_TRUE(max && max->error.measured);
    EXPECT_LT(max->error.max, 3e-3);
    if (std::string(source).find("irregular") == std::string::npos) continue;
    for (const char* other : {"uniform", "area", "angle"})
      EXPECT_GT(find(r, AccuracyOption::Weighting, other)->error.max, 30.0 * max->error.max + 0.05) << other;
  }
}

// Smoothing error is first order in the edge length: 4x the triangles halves the edges, so uniform's
// mean error must fall at every step, by well over a quarter.
TEST(AccuracyMeasures, UniformErrorFallsAsTheTessellationGrows) {
  for (const char* kind : {"ellipsoid", "torus", "heightfield"}) {
    SCOPED_TRACE(kind);
    double last = 1e9;
    for (long n : {1000L, 4000L, 16000L, 64000L}) {
      const Scene s =
          makeSurfaceScene(parseSurfaceSpec(std::string(kind) + ":" + std::to_string(n) + ":irregular"));
      const std::vector<float> e = normalDifferenceDeg(
          s.meshes[0], NormalSettings{NormalMode::Vertex, Weighting::Uniform, false, 180.0f});
      double mean = 0.0;
      for (float v : e) mean += v;
      mean /= double(e.size());
      EXPECT_LT(mean, 0.75 * last) << n;
      last = mean;
    }
  }
}

// On a coarse sphere per-vertex shading interpolates colours over big triangles; per-fragment shading
// renormalizes the interpolated normal and lands much nearer the exact picture.
TEST(AccuracyMeasures, PerFragmentIsCloserToTheExactPictureThanPerVertexOnACoarseSphere) {
  Settings s;
  s.light.direction = {0.5f, -0.4f, -0.7f};
  const Scene coarse = loadScene("builtin:uvsphere:300");
  const AccuracyReport fromFragment = measure(coarse, s);
  s.shading = Shading::Vertex;
  const AccuracyReport fromVertex = measure(coarse, s);
  // Each report lists the other shading as its shading row; the current one is an MSAA row.
  const AccuracyChoice* vertex = find(fromFragment, AccuracyOption::Shading, "vertex");
  const AccuracyChoice* fragment = find(fromVertex, AccuracyOption::Shading, "fragment");
  ASSERT_TRUE(fragment && vertex);
  ASSERT_TRUE(fragment->pixelError.measured && vertex->pixelError.measured);
  EXPECT_EQ(fragment->pixelError.samples, vertex->pixelError.samples);
  EXPECT_GT(vertex->pixelError.mean, 1.5 * fragment->pixelError.mean);
  // MSAA rows are judged at the silhouette: 4x is nearer the exact (area-averaged) edge than none.
  EXPECT_LT(find(fromFragment, AccuracyOption::Msaa, "4")->pixelError.mean,
            find(fromFragment, AccuracyOption::Msaa, "0")->pixelError.mean);
  // A loaded file has no exact picture.
  EXPECT_FALSE(
      find(measure(loadScene("builtin:cube")), AccuracyOption::Shading, "vertex")->pixelError.measured);
}

// The sphere written with area-weighted normals and read back: its NORMAL is what the exporter
// computed, so the figures are a difference from the file (area's is 0, Max's is not), never an error.
TEST(AccuracyMeasures, ExportedSphereReportsDifferenceFromTheFile) {
  Settings s;
  s.normals.mode = NormalMode::Vertex;
  s.normals.weighting = Weighting::Area;
  const std::string path = test::outputPath("accuracy", "area_sphere.gltf");
  exportGltf(path, loadScene("builtin:uvsphere:2000:irregular"), s);
  const AccuracyReport r = measure(loadScene(path));
  const AccuracyOptionReport* w = r.find(AccuracyOption::Weighting);
  EXPECT_EQ(w->measure, AccuracyOptionReport::Measure::DifferenceFromFile);
  EXPECT_NE(w->reference.find("file's own normals"), std::string::npos);
  EXPECT_LT(find(r, AccuracyOption::Weighting, "area")->error.max, 1e-3);
  EXPECT_GT(find(r, AccuracyOption::Weighting, "max")->error.max, 0.05);
  const auto j = nlohmann::json::parse(accuracyToJson(r));
  EXPECT_EQ(j["options"][0]["measure"], "difference-from-file");
  EXPECT_EQ(j["options"][0]["measure_label"], "difference from the file's normals");
  // The same sphere built in: exact normals, and there Max is the one near 0.
  const AccuracyReport built = measure(loadScene("builtin:uvsphere:2000:irregular"));
  EXPECT_EQ(built.find(AccuracyOption::Weighting)->measure, AccuracyOptionReport::Measure::Error);
  EXPECT_LT(find(built, AccuracyOption::Weighting, "max")->error.max, 1e-2);
}

// Every row stands for its own configuration: in each group that times the same work (the normals
// builds; the frames) no two rows share their settings, and a requested MSAA the driver rounds is the
// row of what runs. Each row's cost is a median inside its measured [min, max].
TEST(AccuracyMeasures, OneRowPerConfigurationEachCostInsideItsSpread) {
  Settings s;
  s.output.msaa = 2;
  AccuracyOptions o = kSmall;
  o.msaaChoices = {0, 2, 4, 8};
  o.frames = 3;  // rounds enough for a spread: min, median and max of three
  o.runs = 3;
  const Scene scene = loadScene("builtin:torus:20000:irregular");
  const AccuracyReport a = measure(scene, s, o);
  for (const auto& group : {std::vector<AccuracyOption>{AccuracyOption::Weighting, AccuracyOption::Weld},
                            std::vector<AccuracyOption>{AccuracyOption::Shading, AccuracyOption::Msaa}}) {
    std::vector<const AccuracyChoice*> rows;
    for (AccuracyOption opt : group)
      for (const AccuracyChoice& c : a.find(opt)->choices) rows.push_back(&c);
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = i + 1; j < rows.size(); ++j)
        EXPECT_FALSE(rows[i]->settings == rows[j]->settings) << rows[i]->name << " and " << rows[j]->name;
  }
  // Exactly one row is the current MSAA, and it says 2x runs as 4x.
  int current = 0;
  for (const AccuracyChoice& c : a.find(AccuracyOption::Msaa)->choices) {
    current += c.current;
    EXPECT_NE(c.name, "2");
    EXPECT_NE(c.name, "8");
  }
  EXPECT_EQ(current, 1);
  const AccuracyChoice* four = find(a, AccuracyOption::Msaa, "4");
  ASSERT_TRUE(four);
  EXPECT_TRUE(four->current);
  EXPECT_EQ(four->settings.output.msaa, 2);
  EXPECT_NE(four->note.find("2x"), std::string::npos);
  for (const AccuracyOptionReport& o1 : a.options)
    for (const AccuracyChoice& c : o1.choices) {
      EXPECT_LE(c.costMinMs, c.costMs) << c.name;
      EXPECT_GE(c.costMaxMs, c.costMs) << c.name;
      EXPECT_GT(c.costMinMs, 0.0) << c.name;
      EXPECT_TRUE(std::isfinite(c.costMaxMs)) << c.name;
    }
}

TEST(AccuracyMeasures, ReportsProgressAndCancels) {
  AccuracyOptions o = kSmall;
  std::vector<float> seen;
  o.onProgress = [&](float f) { seen.push_back(f); };
  measure(loadScene("builtin:ellipsoid:2000"), {}, o);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_FLOAT_EQ(seen.back(), 1.0f);
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  o.onProgress = [&](float f) {
    if (f > 0.3f) cancel = true;
  };
  EXPECT_THROW(measure(loadScene("builtin:ellipsoid:2000"), {}, o), MeasureCancelled);
}

}  // namespace
}  // namespace lightlab
