// Explicit render targets: gl::ScopedTarget binds the previous target it was given (not the one bound
// before it) when its scope ends, by return or by exception. The bindings are read back from GL here,
// to check that contract.
#include <gtest/gtest.h>

#include <stdexcept>

#include "gl.hpp"
#include "gl_test_util.hpp"
#include "render_target.hpp"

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

}  // namespace
}  // namespace lightlab
