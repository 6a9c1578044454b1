// The editor's viewport image (app/viewport_view.*): redrawn only when what the picture depends on
// changed, and read back one pixel at a time for picking, with the rows the right way up.
#include <gtest/gtest.h>

#include "gl.hpp"
#include "gl_test_util.hpp"
#include "viewport_view.hpp"

namespace lightlab {
namespace {

constexpr int kW = 64, kH = 48;

// A quad at z = 0 spanning x in [-1, 1], y in [0.2, 1]: seen from (0, 0, 3), it covers part of the
// picture's upper half only, so a flipped row order reads background where the quad is.
Scene upperQuad() {
  Scene scene;
  Mesh mesh;
  mesh.positions = {{-1.0f, 0.2f, 0.0f}, {1.0f, 0.2f, 0.0f}, {1.0f, 1.0f, 0.0f}, {-1.0f, 1.0f, 0.0f}};
  mesh.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.material = 0;
  scene.materials.push_back(Material{});
  scene.meshes.push_back(mesh);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  scene.bounds = computeWorldBounds(scene);
  scene.source = "test:upper-quad";
  return scene;
}

Settings fixedCamera() {
  Settings s;
  s.camera.automatic = false;  // eye (0, 0, 3) looking at the origin
  s.output.width = kW;
  s.output.height = kH;
  s.output.background.a = 1.0f;
  return s;
}

TEST(ViewportView, RedrawsOnlyWhenThePictureWouldChange) {
  test::ensureContext();
  const Scene scene = upperQuad();
  Renderer renderer;
  renderer.setScene(&scene);
  ViewportView view;
  Settings s = fixedCamera();
  EXPECT_TRUE(view.update(renderer, s, {kW, kH}, 0, 1));   // first picture
  EXPECT_FALSE(view.update(renderer, s, {kW, kH}, 0, 1));  // a UI-only frame: nothing changed
  EXPECT_FALSE(view.update(renderer, s, {kW, kH}, 0, 1));
  s.light.ambientIntensity = 0.3f;
  EXPECT_TRUE(view.update(renderer, s, {kW, kH}, 0, 1));  // the light
  s.camera.eye = glm::vec3(0.1f, 0.0f, 3.0f);
  EXPECT_TRUE(view.update(renderer, s, {kW, kH}, 0, 1));  // the camera
  EXPECT_FALSE(view.update(renderer, s, {kW, kH}, 0, 1));
  EXPECT_TRUE(view.update(renderer, s, {kW + 2, kH}, 0, 1));  // the size
  EXPECT_TRUE(view.current(renderer, s));
  const Scene other = upperQuad();
  renderer.setScene(&other);
  EXPECT_TRUE(view.update(renderer, s, {kW + 2, kH}, 0, 2));  // the scene: its generation
  EXPECT_FALSE(view.update(renderer, s, {kW + 2, kH}, 0, 2));
  view.invalidate();
  EXPECT_FALSE(view.current(renderer, s));
  EXPECT_TRUE(view.update(renderer, s, {kW + 2, kH}, 0, 2));  // asked to redraw
  // A draw elsewhere through the same renderer (a screenshot) replaces the cached targets the image's
  // probe reads: the view sees it without being told.
  OffscreenTarget shot(32, 24, 0);
  renderer.draw(s, shot.renderTarget());
  EXPECT_FALSE(view.current(renderer, s));
  EXPECT_TRUE(view.update(renderer, s, {kW + 2, kH}, 0, 2));
  EXPECT_TRUE(view.current(renderer, s));
  s.arrows.show = true;
  EXPECT_TRUE(view.update(renderer, s, {kW + 2, kH}, 0, 2));  // an overlay
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST(ViewportView, SamplesTellTheBackgroundFromTheSurfaceTopDown) {
  test::ensureContext();
  const Scene scene = upperQuad();
  Renderer renderer;
  renderer.setScene(&scene);
  ViewportView view;
  const Settings s = fixedCamera();
  ASSERT_TRUE(view.update(renderer, s, {kW, kH}, 0, 1));
  // y = 0.6 at z = 0 from 3 units away under a 45-degree vertical field: tan(22.5) * 3 = 1.243 per half
  // height, so the quad's middle row is 0.6 / 1.243 = 48% of the half height above the centre.
  const int quadRow = int(kH * 0.5f * (1.0f - 0.6f / 1.2426f));
  const int belowRow = int(kH * 0.75f);
  const ViewportSample on = view.sample(renderer, {kW / 2, quadRow});
  const ViewportSample off = view.sample(renderer, {kW / 2, belowRow});
  EXPECT_NE(on.kind, ViewportSample::Background) << "row " << quadRow;
  EXPECT_EQ(off.kind, ViewportSample::Background) << "row " << belowRow;
  // Either the renderer's targets or the image's own depth locate the point on the quad.
  ASSERT_TRUE(on.kind == ViewportSample::Surface || on.kind == ViewportSample::Depth);
  EXPECT_NEAR(on.surface.position.z, 0.0f, 1e-3f);
  EXPECT_NEAR(on.surface.position.y, 0.6f, 0.06f);
  // The pixel's centre, 1/4 of the width right of the centre column: x = 0.25 * aspect * 1.2426 * 2.
  const ViewportSample right = view.sample(renderer, {kW / 2 + kW / 8, quadRow});
  ASSERT_NE(right.kind, ViewportSample::Background);
  const float pixelX = (2.0f * (kW / 2 + kW / 8 + 0.5f) / kW - 1.0f) * 1.2426f * float(kW) / kH;
  EXPECT_NEAR(right.surface.position.x, pixelX, 1e-3f);
  if (on.kind == ViewportSample::Surface) {
    EXPECT_NEAR(on.surface.normal.z, 1.0f, 1e-3f);
  }
  EXPECT_EQ(view.sample(renderer, {-1, quadRow}).kind, ViewportSample::Background);  // outside the image
  EXPECT_EQ(view.sample(renderer, {kW, quadRow}).kind, ViewportSample::Background);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace
}  // namespace lightlab
