// The light sweep rendered headless: the numbered frames and the sheet on disk, each frame lit from its
// own azimuth, and (once the renderer counts its passes) one rasterisation for the whole sweep.
#include <gtest/gtest.h>

#include <filesystem>

#include "gl_test_util.hpp"
#include "png_io.hpp"
#include "scene_source.hpp"
#include "sweep.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// The mean red of the left and right halves of an image's middle third of rows.
glm::vec2 leftRight(const PngImage& img) {
  double l = 0.0, r = 0.0;
  int n = 0;
  for (int y = img.height / 3; y < 2 * img.height / 3; ++y)
    for (int x = 0; x < img.width / 2; ++x, ++n) {
      l += img.rgba[std::size_t((y * img.width + x) * 4)];
      r += img.rgba[std::size_t((y * img.width + img.width - 1 - x) * 4)];
    }
  return {float(l / n), float(r / n)};
}

struct SweepGl : ::testing::Test {
  void SetUp() override {
    test::ensureContext();
    // A folder per test: CTest runs them in parallel, and each empties its own first.
    dir = fs::path(LIGHTLAB_TEST_OUTPUT_DIR) / "sweep" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    settings.output.width = 160;
    settings.output.height = 90;
  }
  fs::path dir;
  Settings settings;
};

TEST_F(SweepGl, WritesNumberedFramesAndASheet) {
  const Scene scene = loadScene("builtin:sphere:2000");
  Renderer renderer;
  renderer.setScene(&scene);
  TiledRender tiles(settings);
  const std::string out = (dir / "arc.png").string();
  const SweepResult r = renderSweep(renderer, settings, tiles, {-90.0f, 90.0f, 5}, out);
  ASSERT_EQ(r.files.size(), 6u);
  for (int i = 0; i < 5; ++i) {
    const fs::path f = dir / ("arc_00" + std::to_string(i) + ".png");
    EXPECT_EQ(r.files[std::size_t(i)], f.string());
    EXPECT_TRUE(fs::exists(f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "arc_005.png"));
  EXPECT_FALSE(fs::exists(dir / "arc.png"));

  // From the left (-90) the left side is lit, from the right (+90) the right side, head-on both alike.
  const PngImage first = readPng(r.files[0]), mid = readPng(r.files[2]), last = readPng(r.files[4]);
  const glm::vec2 a = leftRight(first), m = leftRight(mid), b = leftRight(last);
  EXPECT_GT(a.x, a.y + 20.0f);
  EXPECT_GT(b.y, b.x + 20.0f);
  EXPECT_NEAR(m.x, m.y, 4.0f);
  // Each frame carries its own light, so --settings FRAME reproduces that frame.
  const Settings s0 = settingsFromJson(first.settingsJson, "frame 0");
  EXPECT_NEAR(s0.light.direction.x, 1.0f, 1e-5f);
  const Settings s4 = settingsFromJson(last.settingsJson, "frame 4");
  EXPECT_NEAR(s4.light.direction.x, -1.0f, 1e-5f);
  EXPECT_EQ(s4.light.color, settings.light.color);  // only the light's direction changes

  // The sheet: 3x2 cells of the 160x90 frames, each thumbnail the frame itself (no reduction below 256).
  const PngImage sheet = readPng((dir / "arc_sheet.png").string());
  const SheetLayout l = sheetLayout(5, 160, 90);
  EXPECT_EQ(sheet.width, l.width);
  EXPECT_EQ(sheet.height, l.height);
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 2);
  const glm::ivec2 o = l.cellOrigin(4);
  for (int y = 0; y < 90; y += 7)
    for (int x = 0; x < 160; x += 7)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(sheet.rgba[std::size_t(((o.y + y) * sheet.width + o.x + x) * 4 + c)],
                  last.rgba[std::size_t((y * 160 + x) * 4 + c)])
            << x << "," << y;
}

TEST_F(SweepGl, OneFrameSweepIsFrom) {
  const Scene scene = loadScene("builtin:cube");
  Renderer renderer;
  renderer.setScene(&scene);
  TiledRender tiles(settings);
  const SweepResult r =
      renderSweep(renderer, settings, tiles, {-90.0f, 90.0f, 1}, (dir / "one.png").string());
  ASSERT_EQ(r.files.size(), 2u);
  const PngImage frame = readPng(r.files[0]);
  const Settings s = settingsFromJson(frame.settingsJson, "frame");
  EXPECT_NEAR(s.light.direction.x, 1.0f, 1e-5f);  // azimuth -90 at the default light's elevation
  EXPECT_EQ(readPng(r.files[1]).width, sheetLayout(1, 160, 90).width);
}

// A sweep changes only the light, so only the first frame passes over the geometry (into the renderer's
// cached targets, shading its own picture beside them); each frame after it is one full-screen relight
// pass.
TEST_F(SweepGl, OnlyTheFirstFrameRasterises) {
  const Scene scene = loadScene("builtin:sphere:2000");
  Renderer renderer;
  renderer.setScene(&scene);
  TiledRender tiles(settings);
  const RenderCounters before = renderer.stats().counters;
  renderSweep(renderer, settings, tiles, {-90.0f, 90.0f, 6}, (dir / "count.png").string());
  const RenderCounters& after = renderer.stats().counters;
  EXPECT_EQ(after.frames - before.frames, 6u);
  EXPECT_EQ(after.rasterizations - before.rasterizations, 1u);
  EXPECT_EQ(after.relightPasses - before.relightPasses, 5u);
  EXPECT_LE(after.normalRecomputes - before.normalRecomputes, 1u);
}

}  // namespace
}  // namespace lightlab
