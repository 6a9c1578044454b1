// The camera at any finite scale: bounds, framing and the clip matrix handed to the GPU (float) show
// a model 1e-30 to 1e30 across, by its positions or its node's scale; manual cameras 1e20 and 6e38
// from their target are accepted; the normal matrix and light directions survive extreme values.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "builtin_models.hpp"
#include "camera.hpp"
#include "normal_matrix.hpp"
#include "settings.hpp"

namespace lightlab {
namespace {

Scene sphereScene(double positionScale, float nodeScale, glm::dvec3 offset = glm::dvec3(0.0)) {
  Scene s;
  Mesh m = makeUvSphere(8, 16);
  for (glm::vec3& p : m.positions) p = glm::vec3((glm::dvec3(p) + offset) * positionScale);
  s.meshes.push_back(m);
  MeshInstance inst;
  inst.world = glm::scale(glm::mat4(1.0f), glm::vec3(nodeScale));
  s.instances.push_back(inst);
  s.bounds = computeWorldBounds(s);
  return s;
}

struct Projected {
  glm::dvec2 lo{1e300}, hi{-1e300};
  bool allInside = true;
};

// Every vertex through the float clip matrix the GPU gets, computed as a float GPU would (float
// products), then divided: inside the view and the depth range, and where on screen.
Projected project(const Scene& s, const CameraMatrices& cam) {
  Projected r;
  for (const MeshInstance& inst : s.instances) {
    const glm::mat4 clip = clipMatrix(cam, inst.world);
    for (const glm::vec3& p : s.meshes[inst.mesh].positions) {
      const glm::vec4 c = clip * glm::vec4(p, 1.0f);
      if (!(c.w > 0.0f) || !std::isfinite(c.x + c.y + c.z + c.w) || c.w < std::numeric_limits<float>::min()) {
        r.allInside = false;
        continue;
      }
      const glm::dvec3 ndc = glm::dvec3(c) / double(c.w);
      if (std::fabs(ndc.x) > 1.0 || std::fabs(ndc.y) > 1.0 || std::fabs(ndc.z) > 1.0) r.allInside = false;
      r.lo = glm::min(r.lo, glm::dvec2(ndc));
      r.hi = glm::max(r.hi, glm::dvec2(ndc));
    }
  }
  return r;
}

TEST(CameraScale, TheFramingCameraShowsTheModelAtEveryPowerOfTen) {
  // The framed sphere fills 0.9 of the view's height (kFramingFill): its projected height is about
  // 1.8 in NDC at every scale, the same as at unit scale.
  const CameraSettings automatic;
  const Projected unit =
      project(sphereScene(1.0, 1.0f), cameraMatrices(automatic, sphereScene(1.0, 1.0f).bounds, 1.5f));
  ASSERT_TRUE(unit.allInside);
  const double unitHeight = unit.hi.y - unit.lo.y;
  EXPECT_NEAR(unitHeight, 1.8, 0.1);
  for (int k = -30; k <= 30; ++k) {
    for (bool byNode : {false, true}) {
      const Scene s =
          byNode ? sphereScene(1.0, float(std::pow(10.0, k))) : sphereScene(std::pow(10.0, k), 1.0f);
      ASSERT_FALSE(s.bounds.empty()) << k;
      const Projected p = project(s, cameraMatrices(automatic, s.bounds, 1.5f));
      EXPECT_TRUE(p.allInside) << "1e" << k << (byNode ? " node" : " positions");
      EXPECT_NEAR(p.hi.y - p.lo.y, unitHeight, 1e-3) << "1e" << k << (byNode ? " node" : " positions");
    }
  }
}

TEST(CameraScale, FarFromTheOriginTheModelIsFramedToo) {
  const CameraSettings automatic;
  for (int e = 3; e <= 30; e += 3) {
    const Scene s = sphereScene(1.0, 1.0f, glm::dvec3(std::pow(10.0, e), 0.0, 0.0));
    const Projected p = project(s, cameraMatrices(automatic, s.bounds, 1.0f));
    EXPECT_TRUE(p.allInside) << e;
    // Up to 1e6 float spacing (1/16 there) keeps the unit sphere's shape, so it is framed at its size;
    // beyond, it collapses towards a point, which is still in view.
    if (e <= 6) {
      EXPECT_NEAR(p.hi.y - p.lo.y, 1.8, 0.15) << e;
    }
  }
}

TEST(CameraScale, BoundsOfAHugeSceneHaveAFiniteRadius) {
  // 1e20: the radius' square (1e40) leaves float range; computed in double it is the sphere's radius.
  const Scene s = sphereScene(1e20, 1.0f);
  EXPECT_NEAR(s.bounds.radius() / 1e20, 1.0, 1e-6);
  const Scene t = sphereScene(1e-30, 1.0f);
  EXPECT_NEAR(t.bounds.radius() / 1e-30, 1.0, 1e-6);
}

TEST(CameraScale, AManualCameraFarFromItsTargetIsAcceptedAndLooksAtIt) {
  Settings s;
  s.camera.automatic = false;
  s.camera.eye = {0.0f, 0.0f, 1e20f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  EXPECT_NO_THROW(validateSettings(s, "test"));
  s.camera.eye = {0.0f, 0.0f, 3e38f};
  s.camera.target = {0.0f, 0.0f, -3e38f};  // 6e38 apart: more than a float holds
  EXPECT_NO_THROW(validateSettings(s, "test"));
  const Scene scene = sphereScene(1e38, 1.0f);
  const Projected p = project(scene, cameraMatrices(s.camera, scene.bounds, 1.0f));
  EXPECT_TRUE(p.allInside);
  // Seen from 3e38 at 45 degrees, a radius of 1e38 spans 2 * atan(1/3) / tan(22.5) in NDC.
  const double expected = std::tan(std::asin(1.0 / 3.0)) / std::tan(glm::radians(22.5)) * 2.0;
  EXPECT_NEAR(p.hi.y - p.lo.y, expected, 0.02);
  s.camera.target = s.camera.eye;
  EXPECT_THROW(validateSettings(s, "test"), std::exception);
}

TEST(CameraScale, LightDirectionsOfAnyFiniteSizeAreAcceptedAndZeroIsNot) {
  Settings s;
  for (glm::vec3 d : {glm::vec3(0, 0, -1e-30f), glm::vec3(3e38f), glm::vec3(-1e-45f, 0, 0)}) {
    s.light.direction = d;
    EXPECT_NO_THROW(validateSettings(s, "test")) << d.x << " " << d.z;
  }
  for (glm::vec3 d : {glm::vec3(0.0f), glm::vec3(0, NAN, 1), glm::vec3(INFINITY, 0, 0)}) {
    s.light.direction = d;
    EXPECT_THROW(validateSettings(s, "test"), std::exception);
  }
}

TEST(CameraScale, TheNormalMatrixOfExtremeScalesIsTheIdentityDirection) {
  // A uniform scale turns no normal: the inverse transpose, scaled by its largest entry, is I.
  for (float k : {1e-30f, 1e-20f, 1e20f, 1e30f}) {
    const glm::mat3 n =
        normalMatrix(glm::scale(glm::mat4(1.0f), glm::vec3(k)), NormalMatrixMode::InverseTranspose);
    EXPECT_EQ(n, glm::mat3(1.0f)) << k;
  }
  // diag(1e20, 1, 1): the inverse transpose is diag(1e-20, 1, 1) up to scale.
  const glm::mat3 n = normalMatrix(glm::scale(glm::mat4(1.0f), glm::vec3(1e20f, 1.0f, 1.0f)),
                                   NormalMatrixMode::InverseTranspose);
  EXPECT_NEAR(n[0][0], 1e-20, 1e-26);
  EXPECT_EQ(n[1][1], 1.0f);
  EXPECT_EQ(n[2][2], 1.0f);
}

}  // namespace
}  // namespace lightlab
