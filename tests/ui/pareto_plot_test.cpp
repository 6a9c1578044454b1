// The Accuracy plot's logic on hand-made reports: which choices it places, each option's Pareto front,
// hit testing, the words it shows and the settings a click applies.
#include "pareto_plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lightlab {
namespace {

AccuracyChoice choice(const std::string& name, double error, double costMs, const char* unit = "deg") {
  AccuracyChoice c;
  c.name = name;
  c.error.measured = true;
  c.error.mean = error;
  c.error.max = error * 4.0;
  c.costMs = costMs;
  (void)unit;
  return c;
}

AccuracyReport handMadeReport() {
  AccuracyReport r;
  AccuracyOptionReport w;
  w.option = AccuracyOption::Weighting;
  w.errorUnit = "deg";
  // uniform: cheap and worst; area: dearer and better; angle: dearest, best; max: dominated by area
  // (slower and worse).
  w.choices = {choice("uniform", 0.50, 2.0), choice("area", 0.20, 3.0), choice("angle", 0.05, 9.0),
               choice("max", 0.30, 4.0)};
  AccuracyOptionReport m;
  m.option = AccuracyOption::Msaa;
  m.errorUnit = "/255";
  m.choices = {choice("0", 3.0, 10.0), choice("4", 0.8, 25.0)};
  AccuracyChoice unmeasured = choice("8", 0.0, 50.0);
  unmeasured.error.measured = false;
  m.choices.push_back(unmeasured);
  r.options = {w, m};
  return r;
}

TEST(ParetoPlot, TheFrontKeepsExactlyTheUndominatedPoints) {
  // Costs and errors chosen so that a front by error alone or by cost alone would differ.
  const std::vector<glm::dvec2> p = {{2.0, 0.5}, {3.0, 0.2},  {9.0, 0.05},
                                     {4.0, 0.3}, {3.0, 0.25}, {1.0, 0.9}};
  EXPECT_EQ(paretoFront(p), (std::vector<std::size_t>{5, 0, 1, 2}));
  // Of two equal points only the first is on the front; a point equal in cost but worse is off it.
  EXPECT_EQ(paretoFront({{1.0, 1.0}, {1.0, 1.0}, {1.0, 2.0}}), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(paretoFront({}).empty());
}

TEST(ParetoPlot, PointsTakeTheAxisUnitAndMarkEachOptionsFrontSeparately) {
  const AccuracyReport r = handMadeReport();
  Settings s;
  s.normals.weighting = Weighting::Area;
  const std::vector<PlotPoint> deg = plotPoints(r, PlotAxis::Degrees, s);
  ASSERT_EQ(deg.size(), 4u);  // the MSAA rows are in 1/255, not degrees
  EXPECT_TRUE(deg[0].onFront && deg[1].onFront && deg[2].onFront);
  EXPECT_FALSE(deg[3].onFront);  // max: slower and worse than area
  EXPECT_TRUE(deg[1].current);
  EXPECT_FALSE(deg[0].current);

  const std::vector<PlotPoint> px = plotPoints(r, PlotAxis::Pixels, s);
  ASSERT_EQ(px.size(), 2u);  // 8x has no error measured: it is left off
  EXPECT_EQ(px[0].option, 1u);
  // MSAA 0's 3/255 is far above any weighting point, yet it is on MSAA's own front.
  EXPECT_TRUE(px[0].onFront && px[1].onFront);
  EXPECT_EQ(defaultPlotAxis(r), PlotAxis::Degrees);
}

TEST(ParetoPlot, AMeasuredPixelErrorIsPreferredOnThePixelAxis) {
  AccuracyReport r = handMadeReport();
  r.options[0].choices[2].pixelError.measured = true;
  r.options[0].choices[2].pixelError.mean = 1.5;
  EXPECT_EQ(defaultPlotAxis(r), PlotAxis::Pixels);
  const std::vector<PlotPoint> px = plotPoints(r, PlotAxis::Pixels, Settings{});
  ASSERT_EQ(px.size(), 3u);
  EXPECT_DOUBLE_EQ(px[0].error, 1.5);  // angle's pixel error, not its 0.05 degrees
}

TEST(ParetoPlot, MsaaShowsItsErrorAgainstSixteenSamplesNotTheExactSurfacesFacets) {
  // As measured on builtin:torus at 830x720: against 16 samples a pixel no MSAA is off by 8.0 and 4x
  // by 3.2; against the exact surface both by about 20.6, the mesh's facets at the outline.
  AccuracyReport r = handMadeReport();
  AccuracyOptionReport& m = r.options[1];
  m.choices[0].error.mean = 8.0;
  m.choices[1].error.mean = 3.2;
  for (int k = 0; k < 2; ++k) {
    m.choices[std::size_t(k)].pixelError.measured = true;
    m.choices[std::size_t(k)].pixelError.mean = k == 0 ? 20.5 : 20.7;
  }
  EXPECT_FALSE(showsExactPixelError(m, m.choices[0]));
  const std::vector<PlotPoint> px = plotPoints(r, PlotAxis::Pixels, Settings{});
  ASSERT_EQ(px.size(), 2u);
  EXPECT_DOUBLE_EQ(px[0].error, 8.0);
  EXPECT_DOUBLE_EQ(px[1].error, 3.2);
  const std::string tip = pointTooltip(m, m.choices[1], PlotAxis::Pixels);
  EXPECT_NE(tip.find("off by 3.20 of 255"), std::string::npos) << tip;
  EXPECT_NE(tip.find("exact surface 21 of 255"), std::string::npos) << tip;
  // Shading keeps its exact-surface figure on the picture axis: away from the outline it is the error.
  AccuracyOptionReport shading;
  shading.option = AccuracyOption::Shading;
  shading.errorUnit = "/255";
  shading.choices = {choice("vertex", 0.9, 10.0)};
  shading.choices[0].pixelError.measured = true;
  shading.choices[0].pixelError.mean = 1.2;
  EXPECT_TRUE(showsExactPixelError(shading, shading.choices[0]));
  double e = 0.0;
  ASSERT_TRUE(errorOnAxis(shading, shading.choices[0], PlotAxis::Pixels, e));
  EXPECT_DOUBLE_EQ(e, 1.2);
}

TEST(ParetoPlot, CostIsLogScaledAndHitTestingFindsTheNearestPointWithinTheRadius) {
  std::vector<PlotPoint> pts(3);
  pts[0].costMs = pts[0].costMinMs = pts[0].costMaxMs = 0.1;
  pts[1].costMs = pts[1].costMinMs = pts[1].costMaxMs = 10.0;
  pts[1].error = 1.0;
  pts[2].costMs = pts[2].costMinMs = pts[2].costMaxMs = 1.0;
  pts[2].error = 0.5;
  const PlotMapping m = fitMapping(pts, {0.0f, 0.0f}, {300.0f, 115.0f});
  EXPECT_DOUBLE_EQ(m.logCostMin, -2.0);
  EXPECT_DOUBLE_EQ(m.logCostMax, 2.0);
  // 1 ms sits exactly halfway between 0.01 and 100 ms on a log axis (a linear one would put it near 0).
  EXPECT_NEAR(m.toScreen(1.0, 0.0).x, 150.0f, 1e-3f);
  EXPECT_NEAR(m.toScreen(1.0, 0.0).y, 115.0f, 1e-3f);  // error 0 at the bottom
  EXPECT_NEAR(m.toScreen(1.0, 1.15).y, 0.0f, 1e-3f);   // 15% headroom over the largest error
  const glm::vec2 p2 = m.toScreen(1.0, 0.5);
  EXPECT_EQ(hitTest(pts, m, p2 + glm::vec2(3.0f, -2.0f), 6.0f), 2);
  EXPECT_EQ(hitTest(pts, m, p2 + glm::vec2(7.0f, 0.0f), 6.0f), -1);
  // Two points in reach: the nearer wins, whatever the order.
  std::vector<PlotPoint> close = {pts[2], pts[2]};
  close[1].costMs = 1.05;
  const glm::vec2 q = m.toScreen(1.05, 0.5);
  EXPECT_EQ(hitTest(close, m, q, 20.0f), 1);
}

TEST(ParetoPlot, LabelsAreInPlainWordsWithoutFunctionNames) {
  EXPECT_EQ(choiceLabel(AccuracyOption::Weighting, "angle"), "smooth normals weighted by angle");
  EXPECT_EQ(choiceLabel(AccuracyOption::Msaa, "4"), "edge smoothing 4x");
  EXPECT_EQ(choiceLabel(AccuracyOption::Msaa, "0"), "no edge smoothing");
  EXPECT_EQ(choiceLabel(AccuracyOption::Shading, "vertex"), "lighting per corner, blended across");
  AccuracyReport r = handMadeReport();
  AccuracyChoice& c = r.options[0].choices[2];
  c.costMinMs = 8.5;
  c.costMaxMs = 10.26;
  c.error.p99 = 0.126;
  const std::string t = pointTooltip(r.options[0], c, PlotAxis::Degrees);
  EXPECT_EQ(t,
            "smooth normals weighted by angle\nthe normals are off by 0.050 deg on average, 0.20 at worst\n"
            "99% of samples within 0.13 deg\ntakes 9.00 ms (8.50 ms to 10.3 ms over the rounds)");
  r.options[0].measure = AccuracyOptionReport::Measure::DifferenceFromFile;
  EXPECT_NE(pointTooltip(r.options[0], c, PlotAxis::Degrees).find("differs from the file's normals by 0.050"),
            std::string::npos);
  EXPECT_EQ(pointTooltip(r.options[0], c, PlotAxis::Degrees).find("error"), std::string::npos);
  for (const char* name : {"buildShadedMesh", "glFinish", "us", "ns"})
    EXPECT_EQ(t.find(std::string(" ") + name + " "), std::string::npos) << name;
}

TEST(ParetoPlot, AClickAppliesOnlyTheFieldsOfItsOption) {
  Settings now;
  now.normals.mode = NormalMode::Face;
  now.light.ambientIntensity = 0.3f;
  now.output.msaa = 4;
  AccuracyChoice angle = choice("angle", 0.0, 1.0);
  Settings s = applyChoice(now, AccuracyOption::Weighting, angle);
  EXPECT_EQ(s.normals.weighting, Weighting::Angle);
  EXPECT_EQ(s.normals.mode, NormalMode::Vertex);  // weighting means nothing in face mode
  EXPECT_EQ(s.output.msaa, 4);
  EXPECT_FLOAT_EQ(s.light.ambientIntensity, 0.3f);

  s = applyChoice(now, AccuracyOption::Msaa, choice("0", 0.0, 1.0));
  EXPECT_EQ(s.output.msaa, 0);
  EXPECT_EQ(s.normals.mode, NormalMode::Face);
  s = applyChoice(now, AccuracyOption::Shading, choice("vertex", 0.0, 1.0));
  EXPECT_EQ(s.shading, Shading::Vertex);
  s = applyChoice(now, AccuracyOption::NormalMatrix, choice("world", 0.0, 1.0));
  EXPECT_EQ(s.normalMatrix, NormalMatrixMode::World);
  s = applyChoice(now, AccuracyOption::Weld, choice("on", 0.0, 1.0));
  EXPECT_TRUE(s.normals.weld);

  // A choice whose settings the measurement filled: those win over its name ("2" runs as 4x), and
  // the choice's other fields (its light, taken when it was measured) do not leak into the edit.
  AccuracyChoice two = choice("2", 0.0, 1.0);
  two.settings.output.msaa = 4;
  two.settings.light.ambientIntensity = 0.9f;
  now.output.msaa = 0;
  s = applyChoice(now, AccuracyOption::Msaa, two);
  EXPECT_EQ(s.output.msaa, 4);
  EXPECT_FLOAT_EQ(s.light.ambientIntensity, 0.3f);
}

}  // namespace
}  // namespace lightlab
