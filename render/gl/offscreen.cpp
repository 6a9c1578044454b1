#include "offscreen.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "error.hpp"
#include "samples.hpp"

namespace lightlab {
namespace {

void allocate(const gl::Renderbuffer& rb, int samples, GLenum format, int w, int h) {
  glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
  if (multisampled(samples))
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
}

void checkComplete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", unsigned(status));
    throw Error("offscreen", std::string(what) + " framebuffer incomplete (status " + hex + ")");
  }
}

}  // namespace

int OffscreenTarget::maxSize() {
  GLint size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &size);
  return size;
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : m_width(width), m_height(height), m_samples(samples) {
  const int limit = maxSize();
  if (width < 1 || height < 1 || width > limit || height > limit)
    throw Error("offscreen", "size " + std::to_string(width) + "x" + std::to_string(height) +
                                 " is outside 1.." + std::to_string(limit) +
                                 " (this GL's GL_MAX_RENDERBUFFER_SIZE)");
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  m_samples = effectiveSamples(samples, int(maxSamples));

  allocate(m_color, m_samples, GL_RGBA8, width, height);
  allocate(m_depth, m_samples, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth.id());
  checkComplete("render");
  if (multisampled(m_samples)) {  // glReadPixels cannot read a multisampled buffer: resolve into this one
    allocate(m_resolveColor, 0, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, m_resolveFbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_resolveColor.id());
    checkComplete("resolve");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo.id());
}

void OffscreenTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo.id());
}

GLuint OffscreenTarget::resolve() const {
  if (!multisampled(m_samples)) return m_fbo.id();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolveFbo.id());
  glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  return m_resolveFbo.id();
}

void OffscreenTarget::blitTo(GLuint framebuffer) const {
  // Resolved first: a resolving blit into a buffer of another format (the window's) is not
  // allowed everywhere, a single-sample copy is.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

std::vector<std::uint8_t> OffscreenTarget::readRgba() const {
  const GLuint source = resolve();
  const std::size_t row = std::size_t(m_width) * 4;
  std::vector<std::uint8_t> pixels(row * m_height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  // GL's rows run bottom to top; images run top to bottom.
  std::vector<std::uint8_t> swap(row);
  for (int y = 0; y < m_height / 2; ++y) {
    std::uint8_t* a = pixels.data() + row * y;
    std::uint8_t* b = pixels.data() + row * (m_height - 1 - y);
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
  bind();
  return pixels;
}

void unpremultiplyAlpha(std::vector<std::uint8_t>& rgba) {
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
    const unsigned a = rgba[i + 3];
    if (a == 0 || a == 255) continue;
    for (int c = 0; c < 3; ++c) rgba[i + c] = std::uint8_t(std::min(255u, (rgba[i + c] * 255u + a / 2) / a));
  }
}

}  // namespace lightlab
