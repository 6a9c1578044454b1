#include "edit_state.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "camera.hpp"
#include "viewport_input.hpp"

namespace lightlab {
namespace {

// World to view for a camera turned by `deg` around +Y (columns are the world axes in view space).
glm::mat3 yawView(float deg) {
  const float a = deg * 3.14159265f / 180.0f;
  return glm::mat3(glm::vec3(std::cos(a), 0.0f, std::sin(a)), glm::vec3(0.0f, 1.0f, 0.0f),
                   glm::vec3(-std::sin(a), 0.0f, std::cos(a)));
}

void expectNear(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-5f);
  EXPECT_NEAR(a.y, b.y, 1e-5f);
  EXPECT_NEAR(a.z, b.z, 1e-5f);
}

TEST(EditSession, OneStepPerFinishedDrag) {
  Settings settings;
  settings.light.direction = {0.0f, 0.0f, -1.0f};
  OrbitCamera orbit;
  Bounds bounds;
  bounds.extend(glm::vec3(-1.0f));
  bounds.extend(glm::vec3(1.0f));
  EditSession edits;
  edits.reset(settings, false);
  ViewportInput input;
  ViewportTarget target{orbit,  settings.light.direction, bounds, {{0.0f, 0.0f}, {800.0f, 600.0f}}, false,
                        nullptr};
  const CameraMatrices cam = cameraMatrices(orbit.toSettings(), bounds, target.rect.aspect());
  const glm::vec2 handle =
      layoutGizmo(cam.view, cam.proj, target.rect.origin, target.rect.size, bounds, settings.light.direction)
          .handle;
  auto frame = [&](InputEvent e) {
    input.handle(e, target);
    return edits.endFrame(settings, false, input.gizmo().dragging());
  };
  InputEvent press{InputEvent::Button};
  press.x = handle.x;
  press.y = handle.y;
  EXPECT_FALSE(frame(press));
  for (int i = 1; i <= 8; ++i) {
    InputEvent move{InputEvent::Move};
    move.x = handle.x + 10.0f * i;
    move.y = handle.y - 5.0f * i;
    EXPECT_FALSE(frame(move)) << "a step recorded in the middle of the drag, at move " << i;
  }
  InputEvent release = press;
  release.action = InputAction::Release;
  EXPECT_TRUE(frame(release));
  EXPECT_EQ(edits.history().size(), 2u);
  const glm::vec3 dragged = settings.light.direction;
  EXPECT_GT(glm::length(dragged - glm::vec3(0.0f, 0.0f, -1.0f)), 0.1f);

  bool following = false;
  edits.undo(settings, following);
  EXPECT_EQ(settings.light.direction, glm::vec3(0.0f, 0.0f, -1.0f));
  edits.redo(settings, following);
  EXPECT_EQ(settings.light.direction, dragged);
}

TEST(EditSession, TheCameraIsNotAnEditAndUndoKeepsIt) {
  Settings settings;
  EditSession edits;
  edits.reset(settings, false);
  settings.camera.automatic = false;
  settings.camera.eye = {5.0f, 1.0f, 2.0f};
  EXPECT_FALSE(edits.commit(settings, false));
  settings.light.ambientIntensity = 0.4f;
  EXPECT_TRUE(edits.commit(settings, false));
  bool following = false;
  edits.undo(settings, following);
  EXPECT_FLOAT_EQ(settings.light.ambientIntensity, Settings{}.light.ambientIntensity);
  EXPECT_EQ(settings.camera.eye, glm::vec3(5.0f, 1.0f, 2.0f));
}

TEST(EditSession, AFollowingLightKeepsItsViewDirectionAsTheCameraTurns) {
  EditSession edits;
  glm::vec3 dir = glm::normalize(glm::vec3(1.0f, -1.0f, 0.0f));
  edits.followCamera(true, yawView(0.0f), dir);  // turning it on takes the current direction
  const glm::vec3 inView = dir;
  edits.followCamera(true, yawView(90.0f), dir);
  expectNear(yawView(90.0f) * dir, inView);    // the same direction seen from the turned camera
  EXPECT_GT(glm::length(dir - inView), 0.5f);  // so it moved in the world
  // Not following: the camera moves, the light does not.
  const glm::vec3 fixed = dir;
  edits.followCamera(false, yawView(30.0f), dir);
  EXPECT_EQ(dir, fixed);
}

TEST(EditSession, AnEditWhileFollowingSetsTheNewViewDirection) {
  EditSession edits;
  glm::vec3 dir(0.0f, 0.0f, -1.0f);
  edits.followCamera(true, yawView(0.0f), dir);
  dir = glm::normalize(glm::vec3(0.0f, -1.0f, -1.0f));  // the user drags the light
  edits.followCamera(true, yawView(0.0f), dir);
  const glm::vec3 edited = dir;
  edits.followCamera(true, yawView(45.0f), dir);
  expectNear(yawView(45.0f) * dir, edited);
}

TEST(EditSession, UndoWhileFollowingRestoresTheViewDirection) {
  Settings settings;
  EditSession edits;
  glm::vec3& dir = settings.light.direction;
  dir = {0.0f, 0.0f, -1.0f};
  edits.followCamera(true, yawView(0.0f), dir);
  edits.reset(settings, true);
  dir = {-1.0f, 0.0f, 0.0f};  // an edit: the light now comes from +X of the view
  edits.followCamera(true, yawView(0.0f), dir);
  EXPECT_TRUE(edits.commit(settings, true));
  edits.followCamera(true, yawView(60.0f), dir);  // orbit: not a step
  EXPECT_FALSE(edits.commit(settings, true));
  bool following = false;
  edits.undo(settings, following);
  EXPECT_TRUE(following);
  // The restored view-space light, (0, 0, -1), applies from the current camera; it is not
  // re-derived from whatever world direction the undo left behind.
  edits.followCamera(true, yawView(60.0f), dir);
  expectNear(yawView(60.0f) * dir, glm::vec3(0.0f, 0.0f, -1.0f));
}

TEST(EditState, EqualityIgnoresTheCameraAndAFollowedWorldDirection) {
  EditState a, b;
  b.settings.camera.eye = {9.0f, 9.0f, 9.0f};
  EXPECT_TRUE(a == b);
  b.settings.light.direction = {0.0f, -1.0f, 0.0f};
  EXPECT_FALSE(a == b);
  a.followCamera = b.followCamera = true;
  EXPECT_TRUE(a == b);  // following, the world direction is the camera's doing
  b.lightInView = {1.0f, 0.0f, 0.0f};
  EXPECT_FALSE(a == b);
}

}  // namespace
}  // namespace lightlab
