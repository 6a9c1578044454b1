#include "viewport_input.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "camera.hpp"

namespace lightlab {
namespace {

constexpr float kPi = 3.14159265358979f;

/// A unit sphere's bounds seen from +Z, in an 800x600 viewport under a 20-pixel menu bar.
struct Viewport {
  OrbitCamera orbit;
  glm::vec3 light{0.0f, 0.0f, -1.0f};  // travelling away from the camera: the sun faces us
  Bounds bounds;
  ViewportInput input;
  int picks = 0;
  glm::vec3 pickPoint{0.3f, 0.2f, 0.5f};
  bool captured = false;
  double time = 10.0;

  Viewport() {
    bounds.extend(glm::vec3(-1.0f));
    bounds.extend(glm::vec3(1.0f));
    bounds.sphereRadius = 1.0f;
    orbit.distance = 3.0f;
  }
  ViewportTarget target() {
    ViewportTarget t{orbit, light, bounds, {{0.0f, 20.0f}, {800.0f, 600.0f}}, captured, nullptr};
    t.pick = [this](const Ray&, glm::vec3& p) {
      ++picks;
      p = pickPoint;
      return true;
    };
    return t;
  }
  GizmoLayout layout() {
    const ViewportTarget t = target();
    const CameraMatrices cam = cameraMatrices(orbit.toSettings(), bounds, t.rect.aspect());
    return layoutGizmo(cam.view, cam.proj, t.rect.origin, t.rect.size, bounds, light);
  }
  void send(InputEvent::Kind kind, glm::vec2 p, int button = kMouseLeft,
            InputAction action = InputAction::Press, int mods = 0) {
    InputEvent e{kind};
    e.x = p.x;
    e.y = p.y;
    e.button = button;
    e.action = action;
    e.mods = mods;
    e.time = time;
    ViewportTarget t = target();
    input.handle(e, t);
  }
  void press(glm::vec2 p, int button = kMouseLeft, int mods = 0) {
    send(InputEvent::Move, p);
    send(InputEvent::Button, p, button, InputAction::Press, mods);
  }
  void release(glm::vec2 p, int button = kMouseLeft) {
    send(InputEvent::Button, p, button, InputAction::Release);
  }
  void dragTo(glm::vec2 from, glm::vec2 to, int steps = 10, int mods = 0) {
    for (int i = 1; i <= steps; ++i)
      send(InputEvent::Move, from + (to - from) * (float(i) / float(steps)), kMouseLeft, InputAction::Press,
           mods);
  }
};

TEST(ViewportInput, DraggingTheSunTurnsTheLightOnTheArcball) {
  Viewport v;
  const GizmoLayout g = v.layout();
  ASSERT_NEAR(glm::length(g.handle - g.center), 0.0f, 1e-3f);  // the sun faces the camera
  v.press(g.handle);
  EXPECT_EQ(v.input.drag(), DragMode::Light);
  // Half the sphere's apparent radius to the right: the arcball point (0.5, 0, sqrt(0.75)) is 30
  // degrees around +Y from the front, so the light now comes from 30 degrees right.
  v.dragTo(g.handle, g.handle + glm::vec2(0.5f * g.radius, 0.0f));
  v.release(g.handle + glm::vec2(0.5f * g.radius, 0.0f));
  EXPECT_EQ(v.input.drag(), DragMode::None);
  EXPECT_NEAR(v.light.x, -std::sin(30.0f * kPi / 180.0f), 1e-4f);
  EXPECT_NEAR(v.light.y, 0.0f, 1e-4f);
  EXPECT_NEAR(v.light.z, -std::cos(30.0f * kPi / 180.0f), 1e-4f);
  EXPECT_NEAR(v.orbit.yawDeg, 0.0f, 0.0f);  // the camera stayed
}

TEST(ViewportInput, APressOnTheSunWithoutMotionDoesNotMoveTheLight) {
  Viewport v;
  v.light = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
  const glm::vec3 before = v.light;
  const GizmoLayout g = v.layout();
  v.press(g.handle);
  v.send(InputEvent::Move, g.handle);
  v.release(g.handle);
  EXPECT_NEAR(glm::length(v.light - before), 0.0f, 1e-5f);
}

TEST(ViewportInput, CtrlDragTurnsTheLightFromAnywhereAndLeftDragOrbits) {
  Viewport v;
  const glm::vec2 empty(100.0f, 500.0f);
  v.press(empty, kMouseLeft, kModCtrl);
  EXPECT_EQ(v.input.drag(), DragMode::Light);
  v.dragTo(empty, empty + glm::vec2(60.0f, 0.0f));
  v.release(empty);
  EXPECT_GT(glm::length(v.light - glm::vec3(0.0f, 0.0f, -1.0f)), 0.1f);

  Viewport o;
  const glm::vec3 eye0 = o.orbit.eye();
  o.press(empty);
  EXPECT_EQ(o.input.drag(), DragMode::Orbit);
  o.dragTo(empty, empty + glm::vec2(100.0f, 0.0f));
  o.release(empty);
  // 100 pixels at 0.35 degrees a pixel: the eye swung 35 degrees around the target, to -X.
  const glm::vec3 eye1 = o.orbit.eye();
  EXPECT_NEAR(std::acos(glm::dot(glm::normalize(eye0), glm::normalize(eye1))) * 180.0f / kPi, 35.0f, 1e-2f);
  EXPECT_LT(eye1.x, 0.0f);
  EXPECT_EQ(o.light, glm::vec3(0.0f, 0.0f, -1.0f));
}

TEST(ViewportInput, RightDragPansAndTheWheelZooms) {
  Viewport v;
  const glm::vec2 p(400.0f, 300.0f);
  v.press(p, kMouseRight);
  EXPECT_EQ(v.input.drag(), DragMode::Pan);
  v.dragTo(p, p + glm::vec2(50.0f, 0.0f));
  v.release(p, kMouseRight);
  EXPECT_GT(std::abs(v.orbit.target.x), 1e-3f);
  EXPECT_FLOAT_EQ(v.orbit.distance, 3.0f);
  EXPECT_FLOAT_EQ(v.orbit.yawDeg, 0.0f);

  const float d0 = v.orbit.distance;
  v.send(InputEvent::Scroll, glm::vec2(0.0f, 1.0f));  // the mouse is still over the viewport
  EXPECT_LT(v.orbit.distance, d0);
}

TEST(ViewportInput, AWindowOverTheViewportOrTheMenuBarTakesNothing) {
  Viewport v;
  v.captured = true;
  v.press({400.0f, 300.0f});
  EXPECT_EQ(v.input.drag(), DragMode::None);
  v.send(InputEvent::Scroll, glm::vec2(0.0f, 1.0f));
  EXPECT_FLOAT_EQ(v.orbit.distance, 3.0f);
  v.captured = false;
  v.press({400.0f, 10.0f});  // above the viewport: the menu bar
  EXPECT_EQ(v.input.drag(), DragMode::None);
  v.send(InputEvent::Scroll, glm::vec2(0.0f, 1.0f));
  EXPECT_FLOAT_EQ(v.orbit.distance, 3.0f);
}

TEST(ViewportInput, ADoubleClickOrbitsAroundThePickedPoint) {
  Viewport v;
  const glm::vec2 p(420.0f, 330.0f);
  v.press(p);
  v.release(p);
  v.time += 0.5;  // too slow for a double click
  v.press(p);
  v.release(p);
  EXPECT_EQ(v.picks, 0);
  v.time += 0.2;
  v.press(p + glm::vec2(2.0f, 1.0f));
  EXPECT_EQ(v.picks, 1);
  EXPECT_EQ(v.input.drag(), DragMode::None);  // a double click does not start an orbit
  v.release(p);
  const glm::vec3 toPoint = glm::normalize(v.pickPoint - v.orbit.eye());
  EXPECT_NEAR(glm::dot(v.orbit.forward(), toPoint), 1.0f, 1e-5f);
  v.time += 0.1;  // a third click starts a new pair
  v.press(p);
  EXPECT_EQ(v.picks, 1);
}

}  // namespace
}  // namespace lightlab
