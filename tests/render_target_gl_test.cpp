// Explicit render targets: gl::ScopedTarget binds the previous target it was given (not the one bound
// before it) when its scope ends, by return or by exception; the renderer and the editor's views draw
// into the target they are given and leave the binding they document. The bindings are read back from
// GL here, to check that contract; product code never reads them.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "builtin_models.hpp"
#include "gl.hpp"
#include "gl_test_util.hpp"
#include "render_target.hpp"
#include "split_renderer.hpp"
#include "viewport_view.hpp"

namespace lightlab {
namespace {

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

// `target`, for drawing and reading, at viewport (0, 0, its size).
void expectBound(const RenderTarget& target, const char* what) {
  const Bound b = bound();
  EXPECT_EQ(b.draw, target.framebuffer) << what;
  EXPECT_EQ(b.read, target.framebuffer) << what;
  EXPECT_EQ(b.viewport, glm::ivec4(0, 0, target.width, target.height)) << what;
}

// Something else bound, the binding the code under test must not go back to by itself.
void bindElsewhere(const OffscreenTarget& elsewhere) {
  elsewhere.bind();
  glViewport(1, 2, 3, 4);
}

Settings small() {
  Settings s;
  s.output.width = 64;
  s.output.height = 48;
  s.output.background = {0.0f, 0.0f, 0.0f, 1.0f};
  return s;
}

// Pixels brighter than black in any channel.
std::size_t litPixels(const std::vector<std::uint8_t>& rgba) {
  std::size_t lit = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) lit += (rgba[i] | rgba[i + 1] | rgba[i + 2]) != 0;
  return lit;
}

// A colour no draw here leaves: a framebuffer cleared to it shows whether anything was drawn or
// cleared into it since.
constexpr std::uint8_t kMarker[4] = {51, 102, 153, 255};

void clearToMarker(const OffscreenTarget& t) {
  t.bind();
  glClearColor(kMarker[0] / 255.0f, kMarker[1] / 255.0f, kMarker[2] / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// Pixels of `t` that are not the marker any more.
std::size_t touchedPixels(const OffscreenTarget& t) {
  const std::vector<std::uint8_t> rgba = t.readRgba();
  std::size_t touched = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4)
    touched += !std::equal(kMarker, kMarker + 4, rgba.begin() + std::ptrdiff_t(i));
  return touched;
}

TEST(RenderTarget, WindowIsFramebufferZero) {
  const RenderTarget w = RenderTarget::window(640, 480);
  EXPECT_EQ(w.framebuffer, 0u);
  EXPECT_EQ(w.width, 640);
  EXPECT_EQ(w.height, 480);
}

TEST(RenderTarget, OffscreenTargetGivesItsFramebufferAndSize) {
  test::ensureContext();
  OffscreenTarget target(24, 12, 0);
  const RenderTarget t = target.renderTarget();
  EXPECT_NE(t.framebuffer, 0u);
  EXPECT_EQ(t.width, 24);
  EXPECT_EQ(t.height, 12);
  OffscreenTarget other(24, 12, 0);
  EXPECT_NE(other.renderTarget().framebuffer, t.framebuffer);
}

TEST(ScopedTarget, BindsTheTargetThenThePreviousOneGiven) {
  test::ensureContext();
  OffscreenTarget target(16, 8, 0), previous(32, 16, 0), elsewhere(8, 8, 0);
  bindElsewhere(elsewhere);
  {
    const gl::ScopedTarget scope(target.renderTarget(), previous.renderTarget());
    expectBound(target.renderTarget(), "inside the scope");
  }
  expectBound(previous.renderTarget(), "after the scope");
}

TEST(ScopedTarget, BindsThePreviousOneAfterAnException) {
  test::ensureContext();
  OffscreenTarget target(16, 8, 0), previous(32, 16, 0), elsewhere(8, 8, 0);
  bindElsewhere(elsewhere);
  bool caught = false;
  try {
    const gl::ScopedTarget scope(target.renderTarget(), previous.renderTarget());
    bindElsewhere(elsewhere);  // what a failing draw may leave
    throw std::runtime_error("draw failed");
  } catch (const std::runtime_error&) {
    caught = true;
    expectBound(previous.renderTarget(), "in the catch block");
  }
  EXPECT_TRUE(caught);
  expectBound(previous.renderTarget(), "after the catch block");
}

TEST(ScopedTarget, RestoresTheWindow) {
  test::ensureContext();
  OffscreenTarget target(16, 8, 0);
  {
    const gl::ScopedTarget scope(target.renderTarget(), RenderTarget::window(40, 30));
    expectBound(target.renderTarget(), "inside the scope");
  }
  expectBound(RenderTarget::window(40, 30), "after the scope");
}

// Each of the renderer's paths (full draw, the first relit frame that copies its picture out, a relight
// pass, the overlays, MSAA) draws into the target given and leaves it bound, whatever was bound before.
TEST(Renderer, DrawsIntoTheTargetGivenAndLeavesItBound) {
  test::ensureContext();
  const Scene scene = makeBuiltin("sphere");
  Settings s = small();
  for (const int samples : {0, 4}) {
    for (const bool arrows : {false, true}) {
      Renderer renderer;
      renderer.setScene(&scene);
      OffscreenTarget target(s.output.width, s.output.height, samples),
          elsewhere(s.output.width, s.output.height, 0);
      clearToMarker(elsewhere);
      s.arrows.show = arrows;
      for (const glm::vec3 light : {glm::vec3(-1.0f, -1.0f, -1.0f), glm::vec3(1.0f, -1.0f, -1.0f)}) {
        s.light.direction = light;
        bindElsewhere(elsewhere);
        renderer.draw(s, target.renderTarget());
        expectBound(target.renderTarget(), arrows ? "after a draw with arrows" : "after a draw");
      }
      // Without MSAA the second draw relit (with the arrows the first drew its picture by a relight pass
      // too); the multisampled target, as the target's own sample count says, drew both in full.
      EXPECT_EQ(renderer.stats().counters.relightPasses, samples ? 0u : arrows ? 2u : 1u) << samples;
      EXPECT_GT(litPixels(target.readRgba()), 100u) << "the sphere is in the target";
      EXPECT_EQ(touchedPixels(elsewhere), 0u) << "nothing was drawn into what was bound before";
    }
  }
}

TEST(Renderer, DrawUnderAGuardLeavesThePreviousTargetBound) {
  test::ensureContext();
  const Scene scene = makeBuiltin("cube");
  Renderer renderer;
  renderer.setScene(&scene);
  OffscreenTarget target(64, 48, 0), previous(20, 10, 0);
  {
    const gl::ScopedTarget scope(target.renderTarget(), previous.renderTarget());
    renderer.draw(small(), target.renderTarget());
  }
  expectBound(previous.renderTarget(), "after the guarded draw");
}

TEST(Renderer, PrepareDrawsIntoTheTargetGiven) {
  test::ensureContext();
  Renderer renderer;
  OffscreenTarget target(64, 48, 0), elsewhere(8, 8, 0);
  clearToMarker(elsewhere);
  bindElsewhere(elsewhere);
  renderer.prepare(small(), {ShadingNeeds{}}, target.renderTarget());
  expectBound(target.renderTarget(), "after prepare");
  EXPECT_EQ(touchedPixels(elsewhere), 0u);
}

TEST(Renderer, SampleSurfaceReadsBackAndRebindsTheLastTargetForReading) {
  test::ensureContext();
  const Scene scene = makeBuiltin("sphere");
  Renderer renderer;
  renderer.setScene(&scene);
  OffscreenTarget target(64, 48, 0), elsewhere(8, 8, 0);
  renderer.draw(small(), target.renderTarget());
  bindElsewhere(elsewhere);
  EXPECT_TRUE(renderer.sampleSurface(32, 24).hit);
  EXPECT_EQ(bound().read, target.renderTarget().framebuffer);
  EXPECT_EQ(bound().draw, elsewhere.renderTarget().framebuffer) << "the draw binding is left alone";
}

TEST(ViewportView, UpdateAndSampleLeaveTheWindowBound) {
  test::ensureContext();
  const Scene scene = makeBuiltin("sphere");
  Renderer renderer;
  renderer.setScene(&scene);
  OffscreenTarget elsewhere(8, 8, 0);
  clearToMarker(elsewhere);
  for (const int samples : {0, 4}) {
    ViewportView view;
    bindElsewhere(elsewhere);
    ASSERT_TRUE(view.update(renderer, small(), {64, 48}, samples, 1));
    expectBound(RenderTarget::window(64, 48), "after update");
    bindElsewhere(elsewhere);
    view.sample(renderer, {32, 24});
    expectBound(RenderTarget::window(64, 48), "after sample");
  }
  EXPECT_EQ(touchedPixels(elsewhere), 0u);
}

// The split view's blits land in the target it is given (here an offscreen one standing in for the
// window), which it leaves bound.
TEST(SplitRenderer, DrawsIntoTheTargetGivenAndLeavesItBound) {
  test::ensureContext();
  const Scene scene = makeBuiltin("sphere");
  Renderer a;
  a.setScene(&scene);
  for (const SplitMode mode : {SplitMode::SideBySide, SplitMode::Difference}) {
    SplitRenderer split;
    split.setScene(&scene, 1);
    SplitState state;
    state.mode = mode;
    OffscreenTarget into(64, 48, 0), elsewhere(64, 48, 0);
    into.bind();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    clearToMarker(elsewhere);
    Settings s = small();
    s.light.direction = {1.0f, -0.5f, -1.0f};
    bindElsewhere(elsewhere);
    split.draw(a, state, s, into.renderTarget(), 4);
    expectBound(into.renderTarget(), "after the split view's draw");
    EXPECT_GT(litPixels(into.readRgba()), 100u) << int(mode);
    EXPECT_EQ(touchedPixels(elsewhere), 0u) << int(mode);
  }
}

}  // namespace
}  // namespace lightlab
