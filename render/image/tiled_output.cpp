#include "tiled_output.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "error.hpp"
#include "offscreen.hpp"
#include "png_io.hpp"
#include "timing.hpp"

namespace lightlab {
namespace {

// Pixels each tile also draws past its edges that face another tile, then drops: a line (the normal
// arrows) clipped at a tile's edge would be rasterised from a new end point there and could gain or lose
// a pixel; clipped this far out, the pixels kept are those of the unclipped line.
constexpr int kOverlap = 8;

}  // namespace

TileGrid tileGrid(int width, int height, int samples, std::size_t tilePixels, int maxSide) {
  TileGrid g;
  g.width = width;
  g.height = height;
  const std::size_t budget = std::max<std::size_t>(tilePixels / std::size_t(std::max(samples, 1)), 1);
  // Cut along a side only when it must be: a tile with neighbours on both sides grows by 2 kOverlap.
  const int side = std::max(maxSide, 2 * kOverlap + 1);
  const auto fit = [side](int length, std::size_t want) {
    const std::size_t most = length <= side && want >= std::size_t(length) ? std::size_t(length)
                                                                           : std::size_t(side - 2 * kOverlap);
    return int(std::max<std::size_t>(1, std::min<std::size_t>({want, most, std::size_t(length)})));
  };
  g.tileWidth = fit(width, budget);
  g.tileHeight = fit(height, std::max<std::size_t>(budget / std::size_t(g.tileWidth), 1));
  return g;
}

TiledRender::TiledRender(const Settings& settings, std::size_t tilePixels, int maxTileSide)
    : m_samples(std::max(outputSamples(settings.output), 1)) {
  const int limit = OffscreenTarget::maxSize();
  m_grid = tileGrid(settings.output.width, settings.output.height, m_samples, tilePixels,
                    maxTileSide > 0 ? std::min(maxTileSide, limit) : limit);
  ensureTarget(m_grid.tileWidth, m_grid.tileHeight);
}

TiledRender::~TiledRender() = default;

void TiledRender::ensureTarget(int width, int height) {
  if (m_target && m_target->width() == width && m_target->height() == height) return;
  m_target.reset();  // the old one goes first, so two never coexist
  m_target = std::make_unique<OffscreenTarget>(width, height, m_samples);
}

RenderTarget TiledRender::tileTarget() const {
  return m_target->renderTarget();
}

TiledStats TiledRender::run(Renderer& renderer, const Settings& settings, const RowSink& sink) {
  TiledStats stats;
  const TileGrid& g = m_grid;
  const bool unpremultiply = settings.output.background.a < 1.0f;
  const std::size_t fullRow = std::size_t(g.width) * 4;
  std::vector<std::uint8_t> strip;  // assembled rows, only when tiles are narrower than the picture
  for (int row = 0; row < g.rows(); ++row) {
    const int y = row * g.tileHeight, h = std::min(g.tileHeight, g.height - y);
    strip.clear();
    std::vector<std::uint8_t> pixels;
    // The rows this strip draws: its own and the overlap with the strips above and below.
    const int top = row > 0 ? kOverlap : 0, bottom = y + h < g.height ? kOverlap : 0;
    for (int col = 0; col < g.columns(); ++col) {
      const int x = col * g.tileWidth, w = std::min(g.tileWidth, g.width - x);
      const int left = col > 0 ? kOverlap : 0, right = x + w < g.width ? kOverlap : 0;
      const int drawnW = left + w + right, drawnH = top + h + bottom;
      ensureTarget(drawnW, drawnH);
      auto start = Clock::now();
      const FrameWindow window{g.width, g.height, x - left, y - top, m_forceFrustum};
      renderer.draw(settings, m_target->renderTarget(), &window);
      glFinish();  // the draw is asynchronous: wait so the time covers the rasterisation
      const RenderStats& rs = renderer.stats();
      stats.normalsMs += rs.normalsMs;
      stats.uploadMs += rs.uploadMs;
      stats.renderMs += msSince(start) - rs.normalsMs - rs.uploadMs;
      stats.triangles = rs.triangles;
      stats.fallbackNormals = rs.fallbackNormals;
      ++stats.tiles;

      start = Clock::now();
      pixels = m_target->readRgba();
      if (g.columns() > 1 || top + bottom > 0) {
        const std::size_t drawnRow = std::size_t(drawnW) * 4, keptRow = std::size_t(w) * 4;
        if (strip.empty()) strip.assign(fullRow * std::size_t(h), 0);
        for (int r = 0; r < h; ++r)
          std::memcpy(strip.data() + fullRow * std::size_t(r) + std::size_t(x) * 4,
                      pixels.data() + drawnRow * std::size_t(r + top) + std::size_t(left) * 4, keptRow);
      }
      stats.readbackMs += msSince(start);
    }
    std::vector<std::uint8_t>& rows = strip.empty() ? pixels : strip;
    if (unpremultiply) unpremultiplyAlpha(rows);
    const auto start = Clock::now();
    sink(rows.data(), h);
    stats.sinkMs += msSince(start);
  }
  return stats;
}

TiledStats renderPngInTiles(Renderer& renderer, const Settings& settings, TiledRender& tiles,
                            const std::string& path) {
  PngStreamWriter png(path, settings.output.width, settings.output.height, settingsToJson(settings),
                      settings.output.pngCompression);
  TiledStats stats = tiles.run(renderer, settings,
                               [&png](const std::uint8_t* rgba, int rows) { png.writeRows(rgba, rows); });
  const auto start = Clock::now();
  png.finish();
  stats.sinkMs += msSince(start);
  return stats;
}

}  // namespace lightlab
