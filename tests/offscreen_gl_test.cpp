// OffscreenTarget::blitTo: the target's colour lands at (0, 0) of another framebuffer, resolved
// first when multisampled (as the editor's viewport uses it).
#include <gtest/gtest.h>

#include "gl.hpp"
#include "gl_objects.hpp"
#include "gl_test_util.hpp"
#include "offscreen.hpp"

namespace lightlab {
namespace {

// A plain single-sample RGBA8 framebuffer standing in for the window's.
struct Destination {
  gl::Framebuffer fbo;
  gl::Renderbuffer color;
  Destination(int w, int h) {
    glBindRenderbuffer(GL_RENDERBUFFER, color.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glm::ivec3 pixel(int x, int y) const {  // GL's bottom-up coordinates
    std::uint8_t p[4] = {};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return {p[0], p[1], p[2]};
  }
};

void blitCleared(int samples) {
  test::ensureContext();
  Destination dest(16, 16);
  OffscreenTarget target(8, 8, samples);
  target.bind();
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  target.blitTo(dest.fbo.id());
  glFinish();
  const glm::ivec3 inside = dest.pixel(3, 3), outside = dest.pixel(12, 12);
  EXPECT_NEAR(inside.r, 51, 1) << samples << " samples";  // 0.2 * 255
  EXPECT_NEAR(inside.g, 102, 1);
  EXPECT_NEAR(inside.b, 153, 1);
  EXPECT_EQ(outside, glm::ivec3(0)) << "the blit covers only the target's 8x8 at the origin";
  GLint drawn = -1;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawn);
  EXPECT_EQ(GLuint(drawn), dest.fbo.id());
}

TEST(OffscreenTarget, BlitToCopiesASingleSampleTarget) {
  blitCleared(0);
}

TEST(OffscreenTarget, BlitToResolvesAMultisampledTargetFirst) {
  blitCleared(4);
}

}  // namespace
}  // namespace lightlab
