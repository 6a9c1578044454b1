#pragma once
// Rendering a picture of any allowed size in tiles, so memory stays bounded: each tile is an
// off-axis window of the same camera (Renderer's FrameWindow), and rows leave strip by strip.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "renderer.hpp"
#include "settings.hpp"

namespace lightlab {

class OffscreenTarget;

/// Pixels per tile by default: 32 MiB of colour (plus as much depth) per tile without MSAA, and the
/// same colour and depth bytes summed over the samples with it. 1280x720 and 2048x2048 are one tile.
inline constexpr std::size_t kDefaultTilePixels = std::size_t(8) << 20;

/// How a width x height picture is cut: columns x rows of tiles of at most tileWidth x tileHeight,
/// the last column and row taking what is left.
struct TileGrid {
  int width = 0, height = 0;
  int tileWidth = 0, tileHeight = 0;
  int columns() const { return (width + tileWidth - 1) / tileWidth; }
  int rows() const { return (height + tileHeight - 1) / tileHeight; }
};

/// The grid for a picture: tiles as wide as the picture when maxSide allows (so rows need no
/// assembling), as tall as `tilePixels` / samples allows, never larger than maxSide per side.
TileGrid tileGrid(int width, int height, int samples, std::size_t tilePixels, int maxSide);

/// What rendering the tiles cost, summed over them.
struct TiledStats {
  double renderMs = 0.0;    ///< drawing and waiting for the rasteriser
  double readbackMs = 0.0;  ///< reading the tiles back and assembling rows
  double sinkMs = 0.0;      ///< the row sink (the PNG encoder)
  double normalsMs = 0.0, uploadMs = 0.0;
  std::size_t triangles = 0;        ///< per frame (a tile draws the whole scene)
  std::size_t fallbackNormals = 0;  ///< vertices whose normal fell back to +Z (RenderStats::fallbackNormals)
  int tiles = 0;
};

/// Draws settings.output's picture tile by tile with one Renderer (whose scene is set) and hands its
/// rows, top-down and straight alpha, to a sink a strip at a time. Needs a current GL context.
class TiledRender {
 public:
  /// Receives `rows` full rows of RGBA8, the next ones down the picture.
  using RowSink = std::function<void(const std::uint8_t* rgba, int rows)>;

  /// Creates the first tile's target (Renderer::prepare can draw into it: tileTarget()). maxTileSide
  /// 0 is the context's GL_MAX_RENDERBUFFER_SIZE; tests pass less to get columns of tiles.
  explicit TiledRender(const Settings& settings, std::size_t tilePixels = kDefaultTilePixels,
                       int maxTileSide = 0);
  ~TiledRender();
  TiledRender(const TiledRender&) = delete;
  TiledRender& operator=(const TiledRender&) = delete;

  const TileGrid& grid() const { return m_grid; }
  /// The target tiles are drawn into: the first tile's until run() sizes it for another.
  RenderTarget tileTarget() const;
  /// Renders every tile into tileTarget() and feeds the sink; returns the summed costs. Throws Error
  /// from the GL side. Leaves the last tile's target bound.
  TiledStats run(Renderer& renderer, const Settings& settings, const RowSink& sink);
  /// Tests: place every tile with the off-axis frustum (FrameWindow::forceFrustum).
  void forceFrustum(bool on) { m_forceFrustum = on; }

 private:
  void ensureTarget(int width, int height);

  TileGrid m_grid;
  int m_samples;
  bool m_forceFrustum = false;
  std::unique_ptr<OffscreenTarget> m_target;
};

/// Renders the picture in tiles straight into a PNG at `path` (PngStreamWriter: the file appears
/// whole or not at all), with the settings in its tEXt chunk. Throws Error(path, reason).
TiledStats renderPngInTiles(Renderer& renderer, const Settings& settings, TiledRender& tiles,
                            const std::string& path);

}  // namespace lightlab
