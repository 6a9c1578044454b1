#pragma once
// An offscreen framebuffer (optionally multisampled) and its read-back to top-down RGBA8.
#include <cstdint>
#include <vector>

#include "gl_objects.hpp"
#include "render_target.hpp"

namespace lightlab {

/// Colour + depth render target of a fixed size; MSAA resolves into a single-sample copy on read.
class OffscreenTarget {
 public:
  /// Throws Error if the size is outside 1..GL_MAX_RENDERBUFFER_SIZE or the framebuffer is incomplete.
  /// Leaves its framebuffer bound.
  OffscreenTarget(int width, int height, int samples);
  void bind() const;
  /// The framebuffer drawn into, at the target's size: what Renderer::draw takes.
  RenderTarget renderTarget() const { return {m_fbo.id(), m_width, m_height}; }
  /// Resolves and reads the colour buffer; rows top to bottom, RGBA8.
  std::vector<std::uint8_t> readRgba() const;
  /// Copies the colour buffer, resolved first when multisampled, to (0, 0) of `framebuffer` (0 is
  /// the window's). Leaves `framebuffer` bound for drawing.
  void blitTo(GLuint framebuffer) const;
  int width() const { return m_width; }
  int height() const { return m_height; }
  int samples() const { return m_samples; }
  /// GL_MAX_RENDERBUFFER_SIZE of the current context.
  static int maxSize();

 private:
  GLuint resolve() const;  ///< the framebuffer holding the single-sample colour
  int m_width, m_height, m_samples;
  gl::Framebuffer m_fbo;
  gl::Renderbuffer m_color, m_depth;
  gl::Framebuffer m_resolveFbo;
  gl::Renderbuffer m_resolveColor;
};

/// Turns premultiplied RGBA8 (what blending over a transparent clear leaves) into straight alpha, as PNG
/// expects; fully opaque and fully transparent pixels are unchanged.
void unpremultiplyAlpha(std::vector<std::uint8_t>& rgba);

}  // namespace lightlab
