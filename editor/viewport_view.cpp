#include "viewport_view.hpp"

#include <cmath>

#include "gl.hpp"

namespace lightlab {

void ViewportView::ensureTargets(glm::ivec2 size, int samples) {
  if (!m_image || m_image->width() != size.x || m_image->height() != size.y) {
    m_image.reset();
    m_image = std::make_unique<OffscreenTarget>(size.x, size.y, 0);
  }
  if (!multisampled(samples)) {
    m_msaa.reset();
    m_msaaError.clear();
  } else if (!m_msaa || m_msaa->width() != size.x || m_msaa->height() != size.y ||
             m_msaa->samples() != samples) {
    m_msaa.reset();
    try {
      m_msaa = std::make_unique<OffscreenTarget>(size.x, size.y, samples);
      m_msaaError.clear();
    } catch (const std::exception& e) {
      m_msaaError = "MSAA " + std::to_string(samples) + "x: " + e.what() + "; drawing without it";
    }
  }
}

bool ViewportView::update(Renderer& renderer, const Settings& settings, glm::ivec2 size, int samples,
                          std::uint64_t generation) {
  if (size == m_size && samples == m_samples && generation == m_generation && current(renderer, settings))
    return false;
  m_valid = false;
  ensureTargets(size, samples);
  const RenderTarget drawn = (m_msaa ? m_msaa : m_image)->renderTarget();
  {
    // The window is bound again after the draw, also when it throws.
    const gl::ScopedTarget bound(drawn, RenderTarget::window(size.x, size.y));
    renderer.draw(settings, drawn);
    // Resolved once here, not on every frame that shows it.
    if (m_msaa) m_msaa->blitTo(m_image->renderTarget().framebuffer);
  }
  m_drawn = settings;
  m_size = size;
  m_samples = samples;
  m_generation = generation;
  m_rendererFrames = renderer.stats().counters.frames;
  m_valid = true;
  return true;
}

void ViewportView::present(glm::ivec2 windowSize) const {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, windowSize.x, windowSize.y);
  glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (m_image) m_image->blitTo(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

ViewportSample ViewportView::sample(const Renderer& renderer, glm::ivec2 pixel) const {
  ViewportSample s;
  if (!m_valid || !m_image || pixel.x < 0 || pixel.y < 0 || pixel.x >= m_size.x || pixel.y >= m_size.y)
    return s;
  const int glY = m_size.y - 1 - pixel.y;
  // Both reads below go through the read binding; the window is bound again after them.
  const gl::ScopedTarget bound(m_image->renderTarget(), RenderTarget::window(m_size.x, m_size.y));
  s.surface = renderer.sampleSurface(pixel.x, glY);
  if (s.surface.hit) {
    s.kind = ViewportSample::Surface;
    return s;
  }
  if (m_msaa) {
    // The multisampled depth is not resolved into the image: coverage is unknown here.
    s.kind = ViewportSample::Unknown;
    return s;
  }
  // One depth texel of the view's own target tells the background (cleared to 1) from a surface the
  // renderer kept no targets for.
  float depth = 1.0f;
  m_image->bind();  // sampleSurface bound the renderer's last target for reading
  glReadPixels(pixel.x, glY, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  if (depth >= 1.0f) return s;
  // Unprojected through the last draw's clip matrix, in double as the renderer composed it.
  const CameraMatrices& cam = renderer.camera();
  const glm::dvec4 ndc(2.0 * (pixel.x + 0.5) / m_size.x - 1.0, 2.0 * (glY + 0.5) / m_size.y - 1.0,
                       2.0 * double(depth) - 1.0, 1.0);
  const glm::dvec4 world = glm::inverse(cam.viewProj) * ndc;
  if (!(std::abs(world.w) > 0.0)) return s;
  s.kind = ViewportSample::Depth;
  s.surface.position = glm::vec3(glm::dvec3(world) / world.w);
  return s;
}

}  // namespace lightlab
