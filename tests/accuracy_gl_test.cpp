// The accuracy measurements against expectations computed here: the analytic sphere for the normal
// weightings, the normal-matrix formula by hand, MSAA converging on a scene with edges, and the two
// shading modes agreeing where the lighting is constant. Costs are only checked to be real numbers:
// timing belongs to the benchmarks.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "accuracy.hpp"
#include "builtin_models.hpp"
#include "gl_test_util.hpp"

namespace lightlab {
namespace {

AccuracyOptions small() {
  AccuracyOptions o;
  o.width = 160;
  o.height = 120;
  o.frames = 2;
  o.runs = 3;
  return o;
}

AccuracyReport measure(const Scene& scene, const Settings& settings = {}) {
  test::ensureContext();
  return measureAccuracy(scene, settings, small());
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
  // Smoothing a 32-ring sphere is close to, not equal to, the analytic normals.
  EXPECT_GT(uniform.error.max, 0.01);
  EXPECT_LT(uniform.error.max, 10.0);
  EXPECT_TRUE(uniform.current);  // the default weighting
  // Default settings use the file's normals, so weighting is measured but not in use.
  EXPECT_FALSE(r.find(AccuracyOption::Weighting)->inUse);
}

TEST(Accuracy, PyramidHasNoNormalReference) {
  const AccuracyReport r = measure(makeBuiltin("pyramid"));
  expectSane(r);
  for (AccuracyOption o : {AccuracyOption::Weighting, AccuracyOption::Weld}) {
    const AccuracyOptionReport* rep = r.find(o);
    ASSERT_NE(rep, nullptr);
    EXPECT_TRUE(rep->inUse);  // no file normals: vertex normals are what it draws
    EXPECT_NE(rep->reference.find("no reference"), std::string::npos);
    for (const AccuracyChoice& c : rep->choices) EXPECT_FALSE(c.error.measured) << c.name;
  }
  const std::string json = accuracyToJson(r);
  const auto j = nlohmann::json::parse(json);
  EXPECT_TRUE(j["options"][0]["choices"][0]["error"].is_null());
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
  const AccuracyChoice& it = choice(r, AccuracyOption::NormalMatrix, "inverse-transpose");
  EXPECT_TRUE(it.reference && it.current);
  EXPECT_EQ(it.error.max, 0.0);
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
  ASSERT_EQ(msaa->choices.size(), 4u);
  double last = 1e9;
  for (const AccuracyChoice& c : msaa->choices) {
    ASSERT_TRUE(c.error.measured) << c.name;
    EXPECT_LE(c.error.mean, last + 1e-9) << c.name;
    last = c.error.mean;
  }
  // Without MSAA the edges are staircases: clearly off the reference.
  EXPECT_GT(msaa->choices[0].error.max, 64.0);
  EXPECT_GT(msaa->choices[0].error.mean, msaa->choices[2].error.mean);
  EXPECT_TRUE(msaa->choices[0].current);
}

TEST(Accuracy, VertexShadingEqualsFragmentShadingOnAUniformlyLitQuadOnly) {
  Settings s;
  s.light.direction = {0.3f, -0.4f, -1.0f};
  const AccuracyReport flat = measure(makeBuiltin("plane"), s);
  const AccuracyChoice& v = choice(flat, AccuracyOption::Shading, "vertex");
  ASSERT_TRUE(v.error.measured);
  EXPECT_LE(v.error.max, 1.0);
  EXPECT_EQ(choice(flat, AccuracyOption::Shading, "fragment").error.max, 0.0);

  // A coarse sphere: Gouraud interpolates colours across big triangles, so the two differ.
  const AccuracyReport coarse = measure(makeBuiltin("sphere:60"), s);
  const AccuracyChoice& cv = choice(coarse, AccuracyOption::Shading, "vertex");
  ASSERT_TRUE(cv.error.measured);
  EXPECT_GT(cv.error.max, 0.0);
  EXPECT_GT(cv.error.mean, 0.0);
}

TEST(Accuracy, RestoresTheBoundFramebufferAndViewport) {
  test::ensureContext();
  OffscreenTarget mine(32, 16, 0);
  mine.bind();
  glViewport(3, 4, 20, 10);
  measureAccuracy(makeBuiltin("cube"), Settings{}, small());
  GLint fbo = 0, vp[4] = {};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_NE(fbo, 0);
  EXPECT_EQ(vp[0], 3);
  EXPECT_EQ(vp[1], 4);
  EXPECT_EQ(vp[2], 20);
  EXPECT_EQ(vp[3], 10);
}

TEST(Accuracy, RenderSizeFitsWithin720p) {
  EXPECT_EQ(accuracyRenderSize(800, 600), glm::ivec2(800, 600));
  EXPECT_EQ(accuracyRenderSize(2560, 1440), glm::ivec2(1280, 720));
  EXPECT_EQ(accuracyRenderSize(1000, 1000), glm::ivec2(720, 720));
}

}  // namespace
}  // namespace lightlab
