#pragma once
// Where a draw goes, said explicitly: a framebuffer and the (0, 0, width, height) rectangle of it that
// is drawn, and a scoped binding that puts back the target the caller names, never one read from GL.
#include "gl.hpp"

namespace lightlab {

/// A framebuffer to draw into and the size drawn at, its viewport (0, 0, width, height). Framebuffer 0
/// is the window's. The size is normally the framebuffer's own; GL clips a larger one to it.
struct RenderTarget {
  GLuint framebuffer = 0;
  int width = 0, height = 0;

  /// The window's framebuffer, drawn at width x height from its bottom left.
  static RenderTarget window(int width, int height) { return {0, width, height}; }
  /// Binds the framebuffer for drawing and reading and sets the viewport to (0, 0, width, height).
  void bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
  }
  bool operator==(const RenderTarget& o) const {
    return framebuffer == o.framebuffer && width == o.width && height == o.height;
  }
  bool operator!=(const RenderTarget& o) const { return !(*this == o); }
};

namespace gl {

/// Binds `target` (RenderTarget::bind) for its scope and binds `previous`, the caller's own target,
/// when the scope ends, by return or by exception.
class ScopedTarget {
 public:
  ScopedTarget(const RenderTarget& target, const RenderTarget& previous) : m_previous(previous) {
    target.bind();
  }
  ~ScopedTarget() { m_previous.bind(); }
  ScopedTarget(const ScopedTarget&) = delete;
  ScopedTarget& operator=(const ScopedTarget&) = delete;

 private:
  RenderTarget m_previous;
};

}  // namespace gl
}  // namespace lightlab
