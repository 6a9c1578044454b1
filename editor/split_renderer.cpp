#include "split_renderer.hpp"

#include <algorithm>

#include "gl.hpp"

namespace lightlab {

namespace {

int samplesFor(const Settings& s, int maxSamples) {
  return outputSamples(s.output, maxSamples);
}

// Renders `s` at width x height with `r` into fresh targets and reads it back, top-down RGBA8; binds
// `previous` after.
std::vector<std::uint8_t> renderOnce(Renderer& r, const Settings& s, int width, int height, int maxSamples,
                                     const RenderTarget& previous) {
  OffscreenTarget target(width, height, samplesFor(s, maxSamples));
  const gl::ScopedTarget bound(target.renderTarget(), previous);
  r.draw(s, target.renderTarget());
  return target.readRgba();
}

// Side by side, each half keeps the whole model in view: the camera steps back along its line of sight.
void fitHalves(SplitMode mode, SplitPair& pair, int width, int height) {
  if (mode != SplitMode::SideBySide || pair.a.camera.automatic) return;
  const float full = float(width) / float(std::max(height, 1));
  const float k = sideBySideDistanceScale(pair.a.camera.fovDeg, full, full * 0.5f);
  for (Settings* s : {&pair.a, &pair.b})
    s->camera.eye = s->camera.target + (s->camera.eye - s->camera.target) * k;
}

}  // namespace

SplitRenderer::SplitRenderer() : m_b(std::make_unique<Renderer>()), m_heatTexture(), m_heatFbo() {}
SplitRenderer::~SplitRenderer() = default;

void SplitRenderer::setScene(const Scene* scene, std::uint64_t generation) {
  if (generation == m_generation) return;
  // A fresh B renderer: nothing it cached for the old scene can outlive it.
  m_generation = generation;
  m_b = std::make_unique<Renderer>();
  m_b->setScene(scene);
  m_a.valid = m_bSide.valid = m_heatValid = false;
}

bool SplitRenderer::renderSide(Renderer& r, Side& side, const Settings& s, int width, int height,
                               int maxSamples) {
  if (side.valid && side.drawn == s && side.width == width && side.height == height &&
      side.generation == m_generation)
    return false;
  const int samples = samplesFor(s, maxSamples);
  if (!side.target || side.target->width() != width || side.target->height() != height ||
      side.target->samples() != samples) {
    side.target.reset();
    side.resolved.reset();
    side.target = std::make_unique<OffscreenTarget>(width, height, samples);
    if (multisampled(samples)) side.resolved = std::make_unique<OffscreenTarget>(width, height, 0);
  }
  r.draw(s, side.target->renderTarget());
  if (side.resolved) side.target->blitTo(side.resolved->renderTarget().framebuffer);
  side.readFbo = (side.resolved ? side.resolved : side.target)->renderTarget().framebuffer;
  side.drawn = s;
  side.width = width;
  side.height = height;
  side.generation = m_generation;
  side.valid = true;
  return true;
}

void SplitRenderer::updateHeat(int width, int height) {
  const OffscreenTarget& a = *(m_a.resolved ? m_a.resolved : m_a.target);
  const OffscreenTarget& b = *(m_bSide.resolved ? m_bSide.resolved : m_bSide.target);
  const std::vector<std::uint8_t> pa = a.readRgba(), pb = b.readRgba();
  std::vector<std::uint8_t> perPixel;
  m_diff = diffImages(pa.data(), pb.data(), std::size_t(width) * std::size_t(height), &perPixel);
  const std::vector<std::uint8_t> heat = heatMap(perPixel, heatScaleMax(m_diff));
  glBindTexture(GL_TEXTURE_2D, m_heatTexture.id());
  if (m_heatW != width || m_heatH != height) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, heat.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, m_heatFbo.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_heatTexture.id(), 0);
    m_heatW = width;
    m_heatH = height;
  } else {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, heat.data());
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  m_heatValid = true;
  ++m_counts.heatMaps;
}

void SplitRenderer::blitSide(const Side& side, GLuint into, int srcX, int dstX, int shownWidth,
                             int height) const {
  if (shownWidth <= 0) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, side.readFbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, into);
  glBlitFramebuffer(srcX, 0, srcX + shownWidth, height, dstX, 0, dstX + shownWidth, height,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void SplitRenderer::draw(Renderer& a, const SplitState& state, const Settings& current,
                         const RenderTarget& into, int maxSamples) {
  // `into` is bound again when this returns, also when a side's draw throws.
  const gl::ScopedTarget bound(into, into);
  const int width = into.width, height = into.height;
  m_pair = splitPair(current, state.difference);
  const SplitLayout l = splitLayout(state.mode, state.wipe, width);
  fitHalves(state.mode, m_pair, width, height);
  const bool aNew = renderSide(a, m_a, m_pair.a, l.aRenderWidth, height, maxSamples);
  const bool bNew = renderSide(*m_b, m_bSide, m_pair.b, l.bRenderWidth, height, maxSamples);
  m_counts.aRenders += aNew;
  m_counts.bRenders += bNew;
  if (aNew || bNew) m_heatValid = false;
  if (state.mode == SplitMode::Difference) {
    if (!m_heatValid) updateHeat(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_heatFbo.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, into.framebuffer);
    // The texture holds rows top-down as read back: flip them on the way to the window.
    glBlitFramebuffer(0, 0, width, height, 0, height, width, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  } else {
    blitSide(m_a, into.framebuffer, 0, l.aX, l.aShownWidth, height);
    blitSide(m_bSide, into.framebuffer, l.bSourceX, l.bX, l.bShownWidth, height);
  }
}

std::vector<std::uint8_t> SplitRenderer::compose(Renderer& a, const SplitState& state,
                                                 const Settings& current, int width, int height,
                                                 int maxSamples) {
  SplitPair pair = splitPair(current, state.difference);
  const SplitLayout l = splitLayout(state.mode, state.wipe, width);
  fitHalves(state.mode, pair, width, height);
  Settings sa = pair.a, sb = pair.b;
  sa.output.background = sb.output.background = current.output.background;
  const RenderTarget window = RenderTarget::window(width, height);
  const std::vector<std::uint8_t> pa = renderOnce(a, sa, l.aRenderWidth, height, maxSamples, window);
  const std::vector<std::uint8_t> pb = renderOnce(*m_b, sb, l.bRenderWidth, height, maxSamples, window);
  m_a.valid = m_bSide.valid = false;  // the renderers drew at another size: redraw the view next frame
  const std::size_t rowBytes = std::size_t(width) * 4;
  std::vector<std::uint8_t> out(rowBytes * std::size_t(height));
  if (state.mode == SplitMode::Difference) {
    std::vector<std::uint8_t> perPixel;
    const DiffStats s = diffImages(pa.data(), pb.data(), std::size_t(width) * std::size_t(height), &perPixel);
    return heatMap(perPixel, heatScaleMax(s));
  }
  for (int y = 0; y < height; ++y) {
    std::uint8_t* dst = &out[std::size_t(y) * rowBytes];
    std::copy_n(&pa[std::size_t(y) * std::size_t(l.aRenderWidth) * 4], std::size_t(l.aShownWidth) * 4,
                dst + std::size_t(l.aX) * 4);
    std::copy_n(&pb[(std::size_t(y) * std::size_t(l.bRenderWidth) + std::size_t(l.bSourceX)) * 4],
                std::size_t(l.bShownWidth) * 4, dst + std::size_t(l.bX) * 4);
    // The divider, 2 pixels of white, as the viewport shows it.
    for (int x = std::max(0, l.dividerX - 1); x < std::min(width, l.dividerX + 1); ++x)
      std::fill_n(dst + std::size_t(x) * 4, 4, std::uint8_t(255));
  }
  return out;
}

}  // namespace lightlab
