#include "probe_pins.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "probe_quad.hpp"

namespace lightlab {
namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;

using test::ProbeQuad;

// The light arriving at `angleDeg` from the normal, in the XZ plane: it travels along -toLight.
Settings lightAt(float angleDeg) {
  Settings s;
  s.light.direction = -glm::vec3(std::sin(angleDeg * kDeg), 0.0f, std::cos(angleDeg * kDeg));
  return s;
}

TEST(ProbeText, ShowsTheSignedCosineAndThatItIsClamped) {
  ProbeQuad q;
  const ProbeSample away = q.probe(q.hitAt(0.1f, 0.2f), lightAt(105.9f));
  ASSERT_TRUE(away.valid);
  EXPECT_NEAR(away.angleDeg, 105.9f, 1e-3f);
  EXPECT_NEAR(away.signedCos, std::cos(105.9f * kDeg), 1e-5f);  // -0.27396
  EXPECT_EQ(away.cosTheta, 0.0f);                               // what the pixel uses
  EXPECT_EQ(probeCosineText(away, Shading::Fragment), "cos = -0.274 (clamped to 0)");

  const ProbeSample lit = q.probe(q.hitAt(0.1f, 0.2f), lightAt(60.0f));
  EXPECT_NEAR(lit.signedCos, 0.5f, 1e-5f);
  EXPECT_EQ(probeCosineText(lit, Shading::Fragment), "cos = 0.500");
  // Gouraud: the interpolated value the pixel uses, with N.L beside it.
  EXPECT_EQ(probeCosineText(lit, Shading::Vertex), "cos = 0.500 (interpolated; here N.L = 0.500)");
  // Grazing exactly: 0, not "-0.000".
  ProbeSample zero = lit;
  zero.signedCos = -0.0f;
  zero.cosTheta = 0.0f;
  EXPECT_EQ(probeCosineText(zero, Shading::Fragment), "cos = 0.000");
}

TEST(ProbeText, TheFormulaCarriesTheLightsColourAndThisPixelsNumbers) {
  ProbeQuad q;
  Settings s = lightAt(60.0f);
  s.light.color = {1.0f, 0.5f, 0.25f};
  s.light.ambientIntensity = 0.2f;
  s.light.diffuseIntensity = 0.75f;
  const ProbeSample p = q.probe(q.hitAt(0.0f, 0.0f), s);
  const std::string f = probeFormulaText(p, s.light);
  EXPECT_NE(f.find("colour"), std::string::npos) << f;
  EXPECT_NE(f.find("(1.00, 0.50, 0.25) x (0.200 + 0.750 x 0.500)"), std::string::npos) << f;
}

TEST(ProbePins, UpToEightEachKeepingItsNumber) {
  ProbeQuad q;
  ProbePins pins;
  const SurfaceHit hit = q.hitAt(0.0f, 0.0f);
  for (int i = 1; i <= ProbePins::kMaxPins; ++i) EXPECT_EQ(pins.add(hit, {}), i);
  EXPECT_TRUE(pins.full());
  EXPECT_EQ(pins.add(hit, {}), 0);  // a ninth is refused
  EXPECT_TRUE(pins.remove(3));
  EXPECT_FALSE(pins.remove(3));
  EXPECT_TRUE(pins.remove(6));
  // The others keep their numbers; new pins take the lowest free ones, and the list stays in order.
  ASSERT_EQ(pins.pins().size(), 6u);
  EXPECT_EQ(pins.pins()[2].number, 4);
  EXPECT_EQ(pins.add(hit, {}), 3);
  EXPECT_EQ(pins.add(hit, {}), 6);
  for (std::size_t i = 0; i < pins.pins().size(); ++i) EXPECT_EQ(pins.pins()[i].number, int(i) + 1);
  EXPECT_EQ(pins.add(SurfaceHit{}, {}), 0);  // nothing under the mouse: no pin
  pins.clear();
  EXPECT_EQ(pins.add(hit, {}), 1);
}

TEST(ProbePins, TheirCosinesFollowTheLight) {
  ProbeQuad q;
  ProbePins pins;
  Settings s = lightAt(0.0f);
  pins.add(q.hitAt(0.5f, 0.5f), q.probe(q.hitAt(0.5f, 0.5f), s));
  pins.add(q.hitAt(-0.5f, 0.0f), q.probe(q.hitAt(-0.5f, 0.0f), s));
  EXPECT_NEAR(pins.pins()[0].sample.cosTheta, 1.0f, 1e-5f);
  for (float angle : {30.0f, 75.0f, 120.0f}) {
    s = lightAt(angle);
    pins.update([&](const SurfaceHit& h) { return q.probe(h, s); });
    for (const ProbePin& p : pins.pins()) {
      EXPECT_NEAR(p.sample.signedCos, std::cos(angle * kDeg), 1e-5f) << angle;
      EXPECT_NEAR(p.sample.cosTheta, std::max(0.0f, std::cos(angle * kDeg)), 1e-5f) << angle;
    }
  }
  EXPECT_EQ(pinLegend(pins.pins()[0]), "1  cos = -0.500, clamped to 0  (120.0 deg)");
}

TEST(ProbePins, MarksSitWhereThePointsProjectWithTheirCosine) {
  ProbeQuad q;
  ProbePins pins;
  const Settings s = lightAt(60.0f);
  pins.add(q.hitAt(0.0f, 0.0f), q.probe(q.hitAt(0.0f, 0.0f), s));
  pins.add(q.hitAt(0.5f, 0.25f), q.probe(q.hitAt(0.5f, 0.25f), s));
  // Looking from +Z at 5 units, fov 90: x = 0.5 is at a tenth of the half-width right of the centre.
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(90.0f), 2.0f, 0.1f, 100.0f);
  const std::vector<PinMark> marks = pinMarks(pins, view, proj, {800.0f, 400.0f});
  ASSERT_EQ(marks.size(), 2u);
  EXPECT_NEAR(marks[0].pixel.x, 400.0f, 1e-3f);
  EXPECT_NEAR(marks[0].pixel.y, 200.0f, 1e-3f);
  EXPECT_NEAR(marks[1].pixel.x, 400.0f + 0.5f / 5.0f / 2.0f * 400.0f, 1e-2f);
  EXPECT_NEAR(marks[1].pixel.y, 200.0f - 0.25f / 5.0f * 200.0f, 1e-2f);
  EXPECT_EQ(marks[1].label, "2  cos 0.500");
  // Behind the camera: no mark.
  const glm::mat4 away = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0, 0, 10), glm::vec3(0, 1, 0));
  EXPECT_TRUE(pinMarks(pins, away, proj, {800.0f, 400.0f}).empty());
}

}  // namespace
}  // namespace lightlab
