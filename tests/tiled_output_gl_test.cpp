// Rendering in tiles: the tiled picture equals the one drawn whole (within the golden images'
// tolerance), with bands, columns, MSAA, transparency and normal arrows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "builtin_models.hpp"
#include "gl_test_util.hpp"
#include "tiled_output.hpp"

namespace lightlab {
namespace {

// The golden test's tolerance (golden_gl_test.cpp).
constexpr int kPixelTolerance = 2;
constexpr double kMaxDifferingShare = 0.005;
constexpr int kMaxPixelDifference = 96;

int pixelDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, std::size_t i) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[i * 4 + c]) - int(b[i * 4 + c])));
  return d;
}

struct Difference {
  int differing = 0;  ///< pixels more than kPixelTolerance off
  int largest = 0;
};

Difference compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Difference d;
  for (std::size_t i = 0; i < a.size() / 4; ++i) {
    const int px = pixelDifference(a, b, i);
    d.largest = std::max(d.largest, px);
    if (px > kPixelTolerance) ++d.differing;
  }
  return d;
}

void expectWithinGoldenTolerance(const std::vector<std::uint8_t>& tiled,
                                 const std::vector<std::uint8_t>& whole, const Settings& s) {
  ASSERT_EQ(tiled.size(), whole.size());
  const Difference d = compare(tiled, whole);
  const double pixels = double(s.output.width) * s.output.height;
  EXPECT_LE(d.differing, kMaxDifferingShare * pixels) << d.differing << " pixels differ";
  EXPECT_LE(d.largest, kMaxPixelDifference);
}

// The picture through TiledRender, rows collected from its sink.
std::vector<std::uint8_t> renderTiled(const Scene& scene, const Settings& s, std::size_t tilePixels,
                                      int maxSide, TileGrid* grid = nullptr, bool frustum = false) {
  test::ensureContext();
  Renderer renderer;
  renderer.setScene(&scene);
  TiledRender tiles(s, tilePixels, maxSide);
  tiles.forceFrustum(frustum);
  if (grid) *grid = tiles.grid();
  std::vector<std::uint8_t> out;
  int rowsSeen = 0;
  const TiledStats stats = tiles.run(renderer, s, [&](const std::uint8_t* rgba, int rows) {
    out.insert(out.end(), rgba, rgba + std::size_t(rows) * std::size_t(s.output.width) * 4);
    rowsSeen += rows;
  });
  EXPECT_EQ(rowsSeen, s.output.height);
  EXPECT_EQ(stats.tiles, tiles.grid().columns() * tiles.grid().rows());
  return out;
}

Settings odd(int w, int h) {
  Settings s;
  s.output.width = w;  // odd sizes: tiles that do not divide the picture
  s.output.height = h;
  s.light.direction = {0.6f, -0.5f, -0.6f};
  return s;
}

TEST(TileGrid, CutsOnlyWhereItMust) {
  TileGrid g = tileGrid(16384, 16384, 1, kDefaultTilePixels, 16384);
  EXPECT_EQ(g.tileWidth, 16384);  // whole rows: bands need no assembling
  EXPECT_EQ(g.tileHeight, 512);
  EXPECT_EQ(g.rows(), 32);
  g = tileGrid(16384, 16384, 4, kDefaultTilePixels, 16384);
  EXPECT_EQ(g.tileHeight, 128);  // four samples a pixel: a quarter of the pixels a tile
  g = tileGrid(1280, 720, 1, kDefaultTilePixels, 16384);
  EXPECT_EQ(g.columns() * g.rows(), 1);
  g = tileGrid(1000, 50, 1, 1 << 20, 100);  // narrower than the picture: columns, each with 8 px each side
  EXPECT_EQ(g.tileWidth, 84);
  EXPECT_EQ(g.columns(), 12);
  EXPECT_EQ(g.tileHeight, 50);
  g = tileGrid(7, 5, 16, 1, 16384);  // never below one pixel
  EXPECT_EQ(g.tileWidth, 1);
  EXPECT_EQ(g.tileHeight, 1);
}

TEST(TiledRender, BandsEqualTheWholePicture) {
  const Scene scene = makeBuiltin("torus");
  const Settings s = odd(301, 203);
  TileGrid grid;
  const auto tiled = renderTiled(scene, s, 301 * 20, 0, &grid);
  EXPECT_EQ(grid.columns(), 1);
  EXPECT_EQ(grid.rows(), 11);
  expectWithinGoldenTolerance(tiled, test::render(scene, s), s);
}

TEST(TiledRender, ColumnsAndRowsEqualTheWholePicture) {
  const Scene scene = makeBuiltin("sphere");
  Settings s = odd(301, 203);
  s.view = ViewMode::Normals;  // a different colour in every direction: a misplaced tile shows
  TileGrid grid;
  const auto tiled = renderTiled(scene, s, 60 * 60, 64, &grid);
  EXPECT_GT(grid.columns(), 4);
  EXPECT_GT(grid.rows(), 4);
  expectWithinGoldenTolerance(tiled, test::render(scene, s), s);
}

TEST(TiledRender, OffAxisFrustumTilesEqualTheWholePicture) {
  // The path for pictures wider than GL's viewport can reach.
  const Scene scene = makeBuiltin("sphere");
  Settings s = odd(301, 203);
  s.view = ViewMode::Normals;
  s.output.msaa = 4;
  TileGrid grid;
  const auto tiled = renderTiled(scene, s, 4 * 60 * 60, 64, &grid, true);
  EXPECT_GT(grid.columns() * grid.rows(), 8);
  expectWithinGoldenTolerance(tiled, test::render(scene, s), s);
}

TEST(TiledRender, MsaaTilesEqualTheWholePicture) {
  const Scene scene = makeBuiltin("torus");
  Settings s = odd(257, 171);
  s.output.msaa = 4;
  TileGrid grid;
  const auto tiled = renderTiled(scene, s, 4 * 50 * 50, 80, &grid);
  EXPECT_GT(grid.columns() * grid.rows(), 8);
  expectWithinGoldenTolerance(tiled, test::render(scene, s), s);
}

TEST(TiledRender, TransparentBackgroundIsUnpremultipliedOnce) {
  const Scene scene = makeBuiltin("sphere");
  Settings s = odd(199, 151);
  s.output.msaa = 4;
  s.output.background = {0.2f, 0.4f, 0.6f, 0.5f};
  auto whole = test::render(scene, s);
  unpremultiplyAlpha(whole);
  expectWithinGoldenTolerance(renderTiled(scene, s, 4 * 40 * 40, 64), whole, s);
}

TEST(TiledRender, NormalArrowsMoveAtMostAPixel) {
  // Lines are rasterised from their end points' window coordinates, which round differently when the
  // viewport is shifted by a tile's offset: a line pixel on a rounding tie can move to its neighbour.
  // Everything else must match, and every moved pixel must have its twin one pixel away.
  const Scene scene = makeBuiltin("torus");
  Settings s = odd(311, 207);
  s.arrows.show = true;
  s.arrows.length = 0.2f;
  const auto whole = test::render(scene, s);
  const auto tiled = renderTiled(scene, s, 311 * 25, 0);
  const Difference d = compare(tiled, whole);
  EXPECT_LE(d.differing, kMaxDifferingShare * 311 * 207);
  const int w = s.output.width, h = s.output.height;
  int unexplained = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (pixelDifference(tiled, whole, i) <= kPixelTolerance) continue;
      bool twin = false;
      for (int dy = -1; dy <= 1 && !twin; ++dy)
        for (int dx = -1; dx <= 1 && !twin; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t j = std::size_t(ny) * w + nx;
          int diff = 0;
          for (int c = 0; c < 4; ++c)
            diff = std::max(diff, std::abs(int(tiled[i * 4 + c]) - int(whole[j * 4 + c])));
          twin = diff <= kPixelTolerance;
        }
      unexplained += !twin;
    }
  EXPECT_EQ(unexplained, 0);
}

}  // namespace
}  // namespace lightlab
