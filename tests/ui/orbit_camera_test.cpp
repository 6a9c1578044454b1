#include "orbit_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace lightlab {
namespace {

TEST(OrbitCamera, StartsLookingFromPlusZ) {
  OrbitCamera o;
  o.distance = 5.0f;
  const glm::vec3 e = o.eye();
  EXPECT_NEAR(e.z, 5.0f, 1e-5f);
  EXPECT_NEAR(o.up().y, 1.0f, 1e-5f);
  EXPECT_NEAR(o.right().x, 1.0f, 1e-5f);
}

TEST(OrbitCamera, OrbitKeepsDistanceAndStopsShortOfThePoles) {
  OrbitCamera o;
  o.target = {1.0f, 2.0f, 3.0f};
  o.distance = 4.0f;
  o.orbit(123.0f, 10000.0f);
  EXPECT_NEAR(glm::length(o.eye() - o.target), 4.0f, 1e-4f);
  EXPECT_LE(o.pitchDeg, OrbitCamera::kMaxPitchDeg);
  // The basis stays orthonormal at the clamp.
  EXPECT_NEAR(glm::length(o.up()), 1.0f, 1e-4f);
  EXPECT_NEAR(glm::dot(o.up(), o.forward()), 0.0f, 1e-4f);
  // Dragging right turns the camera to the left of the model (eye moves to -X).
  OrbitCamera p;
  p.orbit(50.0f, 0.0f);
  EXPECT_LT(p.eye().x, 0.0f);
}

TEST(OrbitCamera, PanMovesTheTargetWithTheMouse) {
  OrbitCamera o;
  o.distance = 2.0f;
  o.fovDeg = 90.0f;
  o.pan(100.0f, 0.0f, 200.0f);  // half the viewport height at tan(45°) * 2 = 2 world units per 200 px
  EXPECT_NEAR(o.target.x, -2.0f, 1e-4f);
  o.pan(0.0f, 100.0f, 200.0f);
  EXPECT_NEAR(o.target.y, 2.0f, 1e-4f);
}

TEST(OrbitCamera, ZoomIsClamped) {
  OrbitCamera o;
  o.distance = 1.0f;
  o.zoom(1000.0f, 0.01f, 100.0f);
  EXPECT_FLOAT_EQ(o.distance, 0.01f);
  o.zoom(-1000.0f, 0.01f, 100.0f);
  EXPECT_FLOAT_EQ(o.distance, 100.0f);
}

TEST(OrbitCamera, FrameFitsHugeAndTinyScenes) {
  for (float scale : {1e-4f, 1.0f, 1e5f}) {
    Bounds b;
    b.extend(glm::vec3(-1.0f, -2.0f, -1.0f) * scale + glm::vec3(3.0f * scale));
    b.extend(glm::vec3(1.0f, 2.0f, 1.0f) * scale + glm::vec3(3.0f * scale));
    OrbitCamera o;
    o.frame(b, 16.0f / 9.0f);
    EXPECT_NEAR(glm::length(o.target - b.center()), 0.0f, 1e-5f * scale);
    const float angular = std::asin(b.radius() / o.distance) * 180.0f / 3.14159265f;
    EXPECT_LT(angular, 0.5f * o.fovDeg);
    EXPECT_GT(angular, 0.4f * o.fovDeg);
  }
}

TEST(OrbitCamera, SettingsRoundTrip) {
  OrbitCamera o;
  o.target = {0.5f, -1.0f, 2.0f};
  o.distance = 7.0f;
  o.yawDeg = 40.0f;
  o.pitchDeg = -25.0f;
  const CameraSettings c = o.toSettings();
  EXPECT_FALSE(c.automatic);
  const OrbitCamera back = OrbitCamera::fromSettings(c);
  EXPECT_NEAR(back.distance, 7.0f, 1e-4f);
  EXPECT_NEAR(back.yawDeg, 40.0f, 1e-3f);
  EXPECT_NEAR(back.pitchDeg, -25.0f, 1e-3f);
  // The view matrix built from the settings looks at the target.
  const glm::mat4 view = glm::lookAt(c.eye, c.target, c.up);
  const glm::vec4 t = view * glm::vec4(c.target, 1.0f);
  EXPECT_NEAR(t.x, 0.0f, 1e-4f);
  EXPECT_NEAR(t.y, 0.0f, 1e-4f);
}

TEST(OrbitCamera, SurvivesTheSavedSetupsJson) {
  // What Ctrl+S writes and --settings reads back: the light and the orbit come back as they were.
  OrbitCamera o;
  o.target = {0.1f, 0.2f, 0.3f};
  o.distance = 4.5f;
  o.yawDeg = -120.0f;
  o.pitchDeg = 35.0f;
  Settings s;
  s.camera = o.toSettings();
  s.light.direction = glm::normalize(glm::vec3(-0.4f, -0.25f, -0.87f));
  s.light.ambientIntensity = 0.3f;
  s.normals.mode = NormalMode::Face;
  const Settings back = settingsFromJson(settingsToJson(s), "test.json");
  EXPECT_EQ(back.normals.mode, NormalMode::Face);
  EXPECT_FLOAT_EQ(back.light.ambientIntensity, 0.3f);
  EXPECT_NEAR(glm::length(back.light.direction - s.light.direction), 0.0f, 1e-6f);
  const OrbitCamera r = OrbitCamera::fromSettings(back.camera);
  EXPECT_NEAR(r.yawDeg, -120.0f, 1e-3f);
  EXPECT_NEAR(r.pitchDeg, 35.0f, 1e-3f);
  EXPECT_NEAR(r.distance, 4.5f, 1e-4f);
}

TEST(OrbitCamera, RetargetKeepsTheEye) {
  OrbitCamera o;
  o.distance = 5.0f;
  o.yawDeg = 20.0f;
  const glm::vec3 eye = o.eye();
  o.retarget({0.3f, 0.4f, -0.2f});
  EXPECT_NEAR(glm::length(o.eye() - eye), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::length(o.target - glm::vec3(0.3f, 0.4f, -0.2f)), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace lightlab
