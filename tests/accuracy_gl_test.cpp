// The accuracy measurements against expectations computed here: the analytic sphere for the normal
// weightings, the normal-matrix formula by hand and the ellipsoid's analytic normals, MSAA converging on
// a scene with edges, the two shading modes agreeing where the lighting is constant and parting by the
// computed amount where the normal varies. Each cost is checked as measured (finite, positive); what the
// costs say against each other is timed in tests/bench/accuracy_gl_bench.cpp.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "accuracy.hpp"
#include "accuracy_test_util.hpp"
#include "builtin_models.hpp"
#include "gl_test_util.hpp"
#include "normal_disagreement.hpp"

namespace lightlab {
namespace {

const AccuracyOptions kSmall = test::smallAccuracy(2);

AccuracyReport measure(const Scene& scene, const Settings& settings = {}) {
  test::ensureContext();
  return measureAccuracy(scene, settings, kSmall);
}

const AccuracyChoice& choice(const AccuracyReport& r, AccuracyOption option, const std::string& name) {
  const AccuracyOptionReport* o = r.find(option);
  EXPECT_NE(o, nullptr) << toString(option);
  for (const AccuracyChoice& c : o->choices)
    if (c.name == name) return c;
  ADD_FAILURE() << toString(option) << " has no choice " << name;
  static const AccuracyChoice kNone;
  return kNone;
}

void expectSane(const AccuracyReport& r) {
  EXPECT_EQ(r.options.size(), 5u);
  for (const AccuracyOptionReport& o : r.options) {
    EXPECT_FALSE(o.choices.empty()) << toString(o.option);
    for (const AccuracyChoice& c : o.choices) {
      SCOPED_TRACE(std::string(toString(o.option)) + " " + c.name);
      EXPECT_TRUE(std::isfinite(c.costMs));
      EXPECT_GT(c.costMs, 0.0);
      if (!c.error.measured) continue;
      EXPECT_TRUE(std::isfinite(c.error.mean) && std::isfinite(c.error.max));
      EXPECT_GE(c.error.mean, 0.0);
      EXPECT_GE(c.error.max, c.error.mean);
      EXPECT_GT(c.error.samples, 0u);
    }
  }
}

Scene withWorld(Scene scene, const glm::mat4& world) {
  scene.instances[0].world = world;
  scene.bounds = computeWorldBounds(scene);
  return scene;
}

TEST(Accuracy, SphereAngleWeightingBeatsUniformAgainstTheAnalyticNormals) {
  const AccuracyReport r = measure(makeBuiltin("sphere"));
  expectSane(r);
  const AccuracyChoice& uniform = choice(r, AccuracyOption::Weighting, "uniform");
  const AccuracyChoice& angle = choice(r, AccuracyOption::Weighting, "angle");
  ASSERT_TRUE(uniform.error.measured && angle.error.measured);
  EXPECT_LT(angle.error.max, uniform.error.max);
  // The figures worked out here in double: each vertex's unit face normals summed with weight 1 or with
  // the triangle's angle at the vertex, against the analytic normal (the position), largest angle over
  // the vertices. The measurement works in float: within 1e-3 degrees.
  const Scene sphere = makeBuiltin("sphere");
  const Mesh& m = sphere.meshes[0];
  std::vector<glm::dvec3> sumUniform(m.positions.size(), glm::dvec3(0.0)), sumAngle = sumUniform;
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[t + std::size_t(k)];
      const glm::dvec3 p(m.positions[v]), a(m.positions[m.indices[t + std::size_t((k + 1) % 3)]]),
          b(m.positions[m.indices[t + std::size_t((k + 2) % 3)]]);
      const glm::dvec3 n = glm::normalize(glm::cross(a - p, b - p));
      sumUniform[v] += n;
      sumAngle[v] += std::acos(glm::dot(glm::normalize(a - p), glm::normalize(b - p))) * n;
    }
  double worstUniform = 0.0, worstAngle = 0.0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::dvec3 e(m.normals[v]);
    auto deg = [&](const glm::dvec3& n) {
      return glm::degrees(std::atan2(glm::length(glm::cross(n, e)), glm::dot(n, e)));
    };
    worstUniform = std::max(worstUniform, deg(sumUniform[v]));
    worstAngle = std::max(worstAngle, deg(sumAngle[v]));
  }
  EXPECT_GT(worstUniform, 0.01);  // smoothing a 32-ring sphere is close to, not equal to, the analytic
  EXPECT_NEAR(uniform.error.max, worstUniform, 1e-3);
  EXPECT_NEAR(angle.error.max, worstAngle, 1e-3);
  EXPECT_EQ(uniform.error.samples, m.positions.size());
  EXPECT_TRUE(uniform.current);  // the default weighting
  // Default settings use the file's normals, so weighting is measured but not in use.
  EXPECT_FALSE(r.find(AccuracyOption::Weighting)->inUse);
}

// The pyramid has no normals of its own: nothing is an "error"; each weighting's row is its largest
// angle to the others, and the option's disagreement is at least the angle between the uniform and the
// area-weighted normal at the apex, computed here from the four faces.
TEST(Accuracy, PyramidReportsDisagreementNotError) {
  const Scene pyramid = makeBuiltin("pyramid");
  const AccuracyReport r = measure(pyramid);
  expectSane(r);
  for (AccuracyOption o : {AccuracyOption::Weighting, AccuracyOption::Weld}) {
    const AccuracyOptionReport* rep = r.find(o);
    ASSERT_NE(rep, nullptr);
    EXPECT_TRUE(rep->inUse);  // no file normals: vertex normals are what it draws
    EXPECT_EQ(rep->measure, AccuracyOptionReport::Measure::Disagreement);
    EXPECT_NE(rep->reference.find("no reference"), std::string::npos);
  }
  const Mesh& m = pyramid.meshes[0];
  glm::dvec3 uniform(0.0), area(0.0);
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
        c(m.positions[m.indices[t + 2]]);
    if (m.indices[t] != 3 && m.indices[t + 1] != 3 && m.indices[t + 2] != 3) continue;  // apex is vertex 3
    const glm::dvec3 n = glm::cross(b - a, c - a);
    uniform += glm::normalize(n);
    area += n;
  }
  const double apex = glm::degrees(std::acos(glm::dot(glm::normalize(uniform), glm::normalize(area))));
  const AccuracyOptionReport* w = r.find(AccuracyOption::Weighting);
  ASSERT_TRUE(w->disagreement.measured);
  EXPECT_GE(w->disagreement.max, apex - 1e-3);
  const std::vector<float> perVertex = weightingDisagreementDeg(m, false);
  ASSERT_EQ(perVertex.size(), 4u);
  EXPECT_GE(perVertex[3], apex - 1e-3);
  // One answer: the report's disagreement is the per-vertex one the error map shows.
  EXPECT_EQ(double(*std::max_element(perVertex.begin(), perVertex.end())), w->disagreement.max);
  const auto j = nlohmann::json::parse(accuracyToJson(r));
  EXPECT_EQ(j["options"][0]["measure"], "disagreement");
  EXPECT_EQ(j["options"][0]["measure_label"], "disagreement between the weightings");
  EXPECT_EQ(j["options"].size(), 5u);
}

// The world matrix diag(3,1,1) against its inverse transpose diag(1/3,1,1), by hand over the
// sphere's analytic normals (the normals the default file mode draws).
TEST(Accuracy, WorldNormalMatrixErrorUnderNonUniformScaleMatchesTheFormula) {
  const Scene scene = withWorld(makeBuiltin("sphere"), glm::scale(glm::mat4(1.0f), glm::vec3(3, 1, 1)));
  const AccuracyReport r = measure(scene);
  double expected = 0.0;
  for (const glm::vec3& n : scene.meshes[0].normals) {
    const glm::dvec3 a(n.x / 3.0, n.y, n.z), b(3.0 * n.x, n.y, n.z);
    const double c = glm::dot(a, b) / (glm::length(a) * glm::length(b));
    expected = std::max(expected, glm::degrees(std::acos(std::min(1.0, c))));
  }
  // The continuous maximum is atan(3) - atan(1/3) = 53.13 degrees, at 45 degrees to the X axis.
  EXPECT_NEAR(expected, 53.13, 1.5);
  const AccuracyChoice& world = choice(r, AccuracyOption::NormalMatrix, "world");
  EXPECT_NEAR(world.error.max, expected, 0.5);
  EXPECT_FALSE(world.current);
  EXPECT_EQ(world.error.samples, scene.meshes[0].normals.size());
  const AccuracyChoice& it = choice(r, AccuracyOption::NormalMatrix, "inverse-transpose");
  EXPECT_TRUE(it.reference && it.current);
  // The reference itself is right: the stretched sphere is the ellipsoid (x/3)^2 + y^2 + z^2 = 1, whose
  // analytic normal at the image of the unit sphere's point p is the gradient, along (p.x / 3, p.y, p.z).
  const glm::mat3 nm = normalMatrix(scene.instances[0].world, NormalMatrixMode::InverseTranspose);
  double worst = 0.0;
  for (const glm::vec3& p : scene.meshes[0].positions) {
    const glm::dvec3 got(nm * p), want(p.x / 3.0, p.y, p.z);
    worst =
        std::max(worst, glm::degrees(std::atan2(glm::length(glm::cross(got, want)), glm::dot(got, want))));
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(Accuracy, WorldNormalMatrixIsExactUnderRotationAndUniformScale) {
  const glm::mat4 rot = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
  for (const glm::mat4& world : {rot, glm::scale(rot, glm::vec3(2.5f))}) {
    const AccuracyReport r = measure(withWorld(makeBuiltin("sphere:200"), world));
    // Float rounding of the cofactors only: far below anything visible.
    EXPECT_LT(choice(r, AccuracyOption::NormalMatrix, "world").error.max, 1e-3);
  }
}

TEST(Accuracy, MsaaErrorDoesNotGrowWithMoreSamples) {
  // The cube seen at an angle: long straight silhouette edges across the frame.
  Settings s;
  s.camera.automatic = false;
  s.camera.eye = {2.5f, 2.0f, 3.5f};
  s.light.direction = -s.camera.eye;  // a headlamp: every visible face bright against the black
  const AccuracyReport r = measure(makeBuiltin("cube"), s);
  expectSane(r);
  const AccuracyOptionReport* msaa = r.find(AccuracyOption::Msaa);
  ASSERT_NE(msaa, nullptr);
  // llvmpipe runs 2x and 8x as 4x: those are the one 4x row, not rows of their own.
  ASSERT_GE(msaa->choices.size(), 2u);
  double last = 1e9;
  for (const AccuracyChoice& c : msaa->choices) {
    ASSERT_TRUE(c.error.measured) << c.name;
    EXPECT_LE(c.error.mean, last + 1e-9) << c.name;
    last = c.error.mean;
  }
  // Without MSAA the edges are staircases: clearly off the reference.
  EXPECT_GT(msaa->choices[0].error.max, 64.0);
  EXPECT_GT(msaa->choices[0].error.mean, msaa->choices.back().error.mean);
  EXPECT_TRUE(msaa->choices[0].current);
}

// Covered pixels of `scene` at the measurement's size, counted from the colour buffer's alpha over a
// transparent background (the measurement counts them from depth).
std::size_t coveredPixels(const Scene& scene, Settings s) {
  s.output.width = kSmall.width;
  s.output.height = kSmall.height;
  s.output.background = {0, 0, 0, 0};
  const std::vector<std::uint8_t> img = test::render(scene, s);
  std::size_t n = 0;
  for (std::size_t i = 3; i < img.size(); i += 4) n += img[i] == 255;
  return n;
}

TEST(Accuracy, VertexShadingEqualsFragmentShadingOnAUniformlyLitQuadOnly) {
  Settings s;
  s.light.direction = {0.3f, -0.4f, -1.0f};
  const Scene plane = makeBuiltin("plane");
  const AccuracyReport flat = measure(plane, s);
  const AccuracyChoice& v = choice(flat, AccuracyOption::Shading, "vertex");
  ASSERT_TRUE(v.error.measured);
  EXPECT_LE(v.error.max, 1.0);
  // Both are taken over exactly the covered pixels.
  const std::size_t covered = coveredPixels(plane, s);
  EXPECT_GT(covered, std::size_t(kSmall.width * kSmall.height / 4));
  EXPECT_EQ(v.error.samples, covered);
  // The current fragment shading is the MSAA row "0", measured once; the shading option lists the other.
  EXPECT_EQ(flat.find(AccuracyOption::Shading)->choices.size(), 1u);
  EXPECT_TRUE(choice(flat, AccuracyOption::Msaa, "0").current);
  EXPECT_FALSE(v.reference || v.current);

  // A coarse sphere: Gouraud interpolates colours across big triangles, so the two differ.
  const AccuracyReport coarse = measure(makeBuiltin("sphere:60"), s);
  const AccuracyChoice& cv = choice(coarse, AccuracyOption::Shading, "vertex");
  ASSERT_TRUE(cv.error.measured);
  EXPECT_GT(cv.error.max, 0.0);
  EXPECT_GT(cv.error.mean, 0.0);
}

// A square whose left edge's normals are turned by -theta about Y and right edge's by +theta, lit head
// on: per fragment the cosine of the renormalized interpolated normal, sqrt-shaped across the square;
// per vertex cos theta throughout. Their difference, computed here along t, is what the measurement
// must report: largest at the centre, 0.8 * 255 * (1 - cos theta), and its mean over t.
TEST(Accuracy, ShadingErrorOnVaryingNormalsIsTheComputedDifference) {
  const float theta = glm::radians(40.0f);
  const glm::vec3 left(-std::sin(theta), 0, std::cos(theta)), right(std::sin(theta), 0, std::cos(theta));
  Scene scene;
  Mesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.normals = {left, right, right, left};
  m.indices = {0, 1, 2, 0, 2, 3};
  scene.meshes.push_back(m);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  scene.bounds = computeWorldBounds(scene);
  Settings s;
  s.light.direction = {0, 0, -1};
  s.light.ambientIntensity = 0.1f;
  s.light.diffuseIntensity = 0.8f;

  double maxDiff = 0.0, sum = 0.0;
  constexpr int kSteps = 10000;
  for (int k = 0; k <= kSteps; ++k) {
    const double u = 2.0 * k / kSteps - 1.0;  // 2t - 1
    const double fragment =
        std::cos(theta) / std::sqrt(std::pow(std::cos(theta), 2) + std::pow(u * std::sin(theta), 2));
    const double d = 0.8 * 255.0 * (fragment - std::cos(theta));
    maxDiff = std::max(maxDiff, d);
    sum += d;
  }
  EXPECT_NEAR(maxDiff, 0.8 * 255.0 * (1.0 - std::cos(theta)), 1e-9);  // 47.7
  const AccuracyReport r = measure(scene, s);
  const AccuracyChoice& v = choice(r, AccuracyOption::Shading, "vertex");
  ASSERT_TRUE(v.error.measured);
  EXPECT_EQ(v.error.samples, coveredPixels(scene, s));
  // Each pixel's difference is of two rounded values: within a level of the exact one.
  EXPECT_NEAR(v.error.max, maxDiff, 1.5);
  EXPECT_NEAR(v.error.mean, sum / (kSteps + 1), 1.0);
}

// What is bound when the measurement ends, read back from GL: the draw and read framebuffers and the
// viewport.
struct Bound {
  GLuint draw = 0, read = 0;
  glm::ivec4 viewport{0};
};
Bound bound() {
  GLint draw = 0, read = 0, vp[4] = {};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
  glGetIntegerv(GL_VIEWPORT, vp);
  return {GLuint(draw), GLuint(read), glm::ivec4(vp[0], vp[1], vp[2], vp[3])};
}

// The caller's target, given in the options, is bound again at the end: that very framebuffer with its
// viewport, not whatever was bound when the measurement started.
TEST(Accuracy, BindsThePreviousTargetAgainWhenItEnds) {
  test::ensureContext();
  OffscreenTarget mine(32, 16, 0), other(8, 8, 0);
  AccuracyOptions o = kSmall;
  o.previous = mine.renderTarget();
  other.bind();
  glViewport(3, 4, 5, 6);
  measureAccuracy(makeBuiltin("cube"), Settings{}, o);
  const Bound b = bound();
  EXPECT_EQ(b.draw, mine.renderTarget().framebuffer);
  EXPECT_EQ(b.read, mine.renderTarget().framebuffer);
  EXPECT_EQ(b.viewport, glm::ivec4(0, 0, 32, 16));
}

// Also when it throws: a cancel once the frames' warm-up was drawn.
TEST(Accuracy, BindsThePreviousTargetAgainWhenCancelled) {
  test::ensureContext();
  OffscreenTarget mine(32, 16, 0);
  std::atomic<bool> cancel{false};
  AccuracyOptions o = kSmall;
  o.previous = mine.renderTarget();
  o.cancel = &cancel;
  float cancelledAt = 0.0f;
  o.onProgress = [&](float f) {
    // Half way: the normals are measured, the frames' warm-up drawn into the measurement's targets.
    if (f >= 0.5f && !cancel) {
      cancelledAt = f;
      cancel = true;
    }
  };
  EXPECT_THROW(measureAccuracy(makeBuiltin("cube"), Settings{}, o), MeasureCancelled);
  EXPECT_GE(cancelledAt, 0.5f);
  const Bound b = bound();
  EXPECT_EQ(b.draw, mine.renderTarget().framebuffer);
  EXPECT_EQ(b.read, mine.renderTarget().framebuffer);
  EXPECT_EQ(b.viewport, glm::ivec4(0, 0, 32, 16));
}

TEST(Accuracy, RenderSizeFitsWithin720p) {
  EXPECT_EQ(accuracyRenderSize(800, 600), glm::ivec2(800, 600));
  EXPECT_EQ(accuracyRenderSize(2560, 1440), glm::ivec2(1280, 720));
  EXPECT_EQ(accuracyRenderSize(1000, 1000), glm::ivec2(720, 720));
}

}  // namespace
}  // namespace lightlab
