// The light sweep's pure parts: the angles, the FROM:TO:N parser, the file names, the contact sheet's
// layout and its thumbnails, against values worked out by hand.
#include "sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace lightlab {
namespace {

TEST(SweepAngles, InclusiveEndsEvenSteps) {
  const std::vector<float> a = sweepAngles({-90.0f, 90.0f, 7});
  ASSERT_EQ(a.size(), 7u);
  const float expected[] = {-90, -60, -30, 0, 30, 60, 90};
  for (int i = 0; i < 7; ++i) EXPECT_FLOAT_EQ(a[std::size_t(i)], expected[i]) << i;
}

TEST(SweepAngles, OneFrameIsFrom) {
  const std::vector<float> a = sweepAngles({30.0f, 120.0f, 1});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], 30.0f);
}

TEST(SweepAngles, TwoFramesAreTheEndsAndDescendingWorks) {
  EXPECT_EQ(sweepAngles({10.0f, -20.0f, 2}), (std::vector<float>{10.0f, -20.0f}));
  // A step that does not add up exactly in float still ends on TO.
  const std::vector<float> a = sweepAngles({0.0f, 0.7f, 11});
  EXPECT_EQ(a.back(), 0.7f);
  EXPECT_NEAR(a[5], 0.35f, 1e-6f);
}

TEST(SweepParse, AcceptsThreeFields) {
  SweepSpec s;
  std::string why;
  ASSERT_TRUE(parseSweep("-90:90:7", s, why)) << why;
  EXPECT_EQ(s.fromDeg, -90.0f);
  EXPECT_EQ(s.toDeg, 90.0f);
  EXPECT_EQ(s.frames, 7);
  ASSERT_TRUE(parseSweep("12.5:-3e1:1", s, why)) << why;
  EXPECT_EQ(s.fromDeg, 12.5f);
  EXPECT_EQ(s.toDeg, -30.0f);
  EXPECT_EQ(s.frames, 1);
}

TEST(SweepParse, RefusesWithOneLineReasons) {
  const char* bad[] = {"",      "90",     "-90:90",  "-90:90:7:1", "a:90:3",   "-90:nan:3", "-90:inf:3",
                       "0:1:0", "0:1:-2", "0:1:2.5", "0:1:",       "0:1:1025", ":1:3",      "0:1:3x"};
  for (const char* text : bad) {
    SweepSpec s;
    s.frames = 99;
    std::string why;
    EXPECT_FALSE(parseSweep(text, s, why)) << text;
    EXPECT_FALSE(why.empty()) << text;
    EXPECT_EQ(why.find('\n'), std::string::npos) << text;
    EXPECT_EQ(s.frames, 99) << "a refused spec must leave the output alone: " << text;
  }
  SweepSpec s;
  std::string why;
  EXPECT_TRUE(parseSweep("0:1:1024", s, why));
}

TEST(SweepNames, NumberedBesideTheOutput) {
  EXPECT_EQ(sweepFrameName("out/arc.png", 0, 7), "out/arc_000.png");
  EXPECT_EQ(sweepFrameName("out/arc.png", 6, 7), "out/arc_006.png");
  EXPECT_EQ(sweepFrameName("arc.png", 999, 1000), "arc_999.png");
  EXPECT_EQ(sweepFrameName("arc.png", 7, 1001), "arc_0007.png");  // N - 1 = 1000 needs four digits
  EXPECT_EQ(sweepFrameName("a.b/arc", 2, 3), "a.b/arc_002.png");
  EXPECT_EQ(sweepSheetName("out/arc.png"), "out/arc_sheet.png");
}

TEST(SweepDirection, AzimuthConventionAndElevationKept) {
  // The seed's light travels +X, so it comes from azimuth -90 at elevation 0.
  EXPECT_NEAR(sweepAzimuthOf({1.0f, 0.0f, 0.0f}, 0.0f), -90.0f, 1e-4f);
  const glm::vec3 d = sweepDirection({1.0f, 0.0f, 0.0f}, -90.0f);
  EXPECT_NEAR(d.x, 1.0f, 1e-6f);
  EXPECT_NEAR(d.y, 0.0f, 1e-6f);
  EXPECT_NEAR(d.z, 0.0f, 1e-6f);
  // Azimuth 0 comes from +Z (the default camera's side): it travels -Z.
  const glm::vec3 front = sweepDirection({1.0f, 0.0f, 0.0f}, 0.0f);
  EXPECT_NEAR(front.z, -1.0f, 1e-6f);
  // From above at 30 degrees: each swept direction keeps that elevation.
  const glm::vec3 base(0.0f, -0.5f, -std::sqrt(0.75f));
  for (float az : {-120.0f, -45.0f, 10.0f, 170.0f}) {
    const glm::vec3 s = sweepDirection(base, az);
    EXPECT_NEAR(glm::length(s), 1.0f, 1e-5f);
    EXPECT_NEAR(s.y, -0.5f, 1e-5f) << az;
    EXPECT_NEAR(sweepAzimuthOf(s, 0.0f), az, 1e-3f);
  }
}

TEST(SweepSheet, LayoutIsANearSquareGrid) {
  const SheetLayout l = sheetLayout(7, 1280, 720);
  EXPECT_EQ(l.columns, 3);
  EXPECT_EQ(l.rows, 3);
  EXPECT_EQ(l.thumbWidth, kSheetThumbMax);
  EXPECT_EQ(l.thumbHeight, 144);  // 256 * 720 / 1280
  EXPECT_EQ(l.width, kSheetGap + 3 * (256 + kSheetGap));
  EXPECT_EQ(l.height, kSheetGap + 3 * (144 + l.labelHeight + kSheetGap));
  EXPECT_GT(l.labelHeight, 0);
  EXPECT_EQ(l.cellOrigin(4),
            glm::ivec2(kSheetGap + 256 + kSheetGap, kSheetGap + 144 + l.labelHeight + kSheetGap));

  const SheetLayout one = sheetLayout(1, 64, 32);
  EXPECT_EQ(one.columns, 1);
  EXPECT_EQ(one.rows, 1);
  EXPECT_EQ(one.thumbWidth, 64);  // never enlarged
  EXPECT_EQ(one.thumbHeight, 32);

  const SheetLayout many = sheetLayout(kMaxSweepFrames, 1920, 1080);
  EXPECT_EQ(many.columns, 32);
  EXPECT_LE(many.width, kSheetMaxSide);
}

TEST(SweepSheet, ThumbnailsAreBoxFilteredIntoTheirCells) {
  // Two 8x4 frames, kept 1:1 (a thumbnail is never enlarged), each in its own cell: frame 0 has a
  // left half of 200 and a right half of 100; frame 1 is 0 with a column of 255 at x = 1.
  const int w = 8, h = 4;
  ContactSheet sheet(2, w, h);
  const SheetLayout& l = sheet.layout();
  ASSERT_EQ(l.thumbWidth, 8);
  std::vector<std::uint8_t> f0(std::size_t(w * h * 4)), f1(std::size_t(w * h * 4), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &f0[std::size_t((y * w + x) * 4)];
      p[0] = p[1] = p[2] = x < 4 ? 200 : 100;
      p[3] = 255;
      f1[std::size_t((y * w + x) * 4 + 3)] = 255;
      if (x == 1) f1[std::size_t((y * w + x) * 4)] = 255;
    }
  sheet.beginFrame(0, -90.0f);
  sheet.addRows(f0.data(), 1);  // in strips, as the tiles deliver them
  sheet.addRows(f0.data() + w * 4, 3);
  sheet.beginFrame(1, 90.0f);
  sheet.addRows(f1.data(), h);
  auto at = [&](int x, int y) { return sheet.pixels()[std::size_t((y * l.width + x) * 4)]; };
  const glm::ivec2 o0 = l.cellOrigin(0), o1 = l.cellOrigin(1);
  EXPECT_EQ(at(o0.x, o0.y), 200);
  EXPECT_EQ(at(o0.x + 7, o0.y + 3), 100);
  EXPECT_EQ(at(o1.x + 1, o1.y + 2), 255);
  EXPECT_EQ(at(o1.x + 2, o1.y + 2), 0);
  EXPECT_EQ(at(0, 0), 48);  // the ground between cells
}

TEST(SweepSheet, ReducesByAverages) {
  // 512x4 -> a 256-wide thumbnail: each thumbnail pixel averages two source columns (0 and 255 -> 128).
  const int w = 512, h = 4;
  ContactSheet sheet(1, w, h);
  ASSERT_EQ(sheet.layout().thumbWidth, 256);
  ASSERT_EQ(sheet.layout().thumbHeight, 2);
  std::vector<std::uint8_t> f(std::size_t(w * h * 4), 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; x += 2) f[std::size_t((y * w + x) * 4)] = 0;
  sheet.beginFrame(0, 0.0f);
  sheet.addRows(f.data(), h);
  const glm::ivec2 o = sheet.layout().cellOrigin(0);
  const std::uint8_t* p = &sheet.pixels()[std::size_t((o.y * sheet.layout().width + o.x + 10) * 4)];
  EXPECT_EQ(int(p[0]), 128);
  EXPECT_EQ(int(p[1]), 255);
}

// The ten digits of the usual 3x5 pixel font, written out here as the picture they must draw ('#' lit):
// each digit, at scale 1 and 2, lights exactly its glyph's pixels in a 4-pixel-wide cell (3 columns and a
// gap) and nothing else, and no two digits draw the same.
const char* const kDigitGlyphs[10][5] = {
    {"###", "#.#", "#.#", "#.#", "###"}, {".#.", "##.", ".#.", ".#.", "###"},
    {"###", "..#", "###", "#..", "###"}, {"###", "..#", "###", "..#", "###"},
    {"#.#", "#.#", "###", "..#", "..#"}, {"###", "#..", "###", "..#", "###"},
    {"###", "#..", "###", "#.#", "###"}, {"###", "..#", "..#", "..#", "..#"},
    {"###", "#.#", "###", "#.#", "###"}, {"###", "#.#", "###", "..#", "###"},
};

// An image of w x h RGBA pixels followed by a guard of `guard` bytes that no draw may touch.
struct Canvas {
  int w, h;
  std::vector<std::uint8_t> rgba;
  Canvas(int w_, int h_, std::size_t guard = 0) : w(w_), h(h_), rgba(std::size_t(w_ * h_ * 4) + guard, 7) {}
  bool lit(int x, int y) const {
    const std::uint8_t* p = &rgba[std::size_t((y * w + x) * 4)];
    return p[0] == 200 && p[1] == 100 && p[2] == 50 && p[3] == 255;
  }
  bool untouched(int x, int y) const {
    const std::uint8_t* p = &rgba[std::size_t((y * w + x) * 4)];
    return p[0] == 7 && p[1] == 7 && p[2] == 7 && p[3] == 7;
  }
};
constexpr glm::u8vec4 kInk{200, 100, 50, 255};

TEST(SweepSheet, PixelFontDrawsEachDigitsGlyph) {
  std::vector<std::vector<bool>> drawn;
  for (int scale : {1, 2})
    for (int d = 0; d < 10; ++d) {
      SCOPED_TRACE("digit " + std::to_string(d) + " at scale " + std::to_string(scale));
      Canvas c(4 * scale + 6, 5 * scale + 6);
      const int ox = 3, oy = 2;
      EXPECT_EQ(drawPixelText(c.rgba, c.w, c.h, ox, oy, std::to_string(d), scale, kInk), 4 * scale);
      std::vector<bool> bits;
      for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x) {
          const int gx = (x - ox) / scale, gy = (y - oy) / scale;
          const bool inside = x >= ox && y >= oy && gx < 3 && gy < 5;
          const bool want = inside && kDigitGlyphs[d][gy][gx] == '#';
          if (want)
            EXPECT_TRUE(c.lit(x, y)) << x << "," << y;
          else
            EXPECT_TRUE(c.untouched(x, y)) << x << "," << y;
          if (scale == 1) bits.push_back(c.lit(x, y));
        }
      if (scale == 1) drawn.push_back(bits);
    }
  ASSERT_EQ(drawn.size(), 10u);
  for (std::size_t a = 0; a < drawn.size(); ++a)
    for (std::size_t b = a + 1; b < drawn.size(); ++b) EXPECT_NE(drawn[a], drawn[b]) << a << " and " << b;
}

TEST(SweepSheet, PixelFontAdvancesFourColumnsADigit) {
  Canvas c(16, 7);
  EXPECT_EQ(drawPixelText(c.rgba, c.w, c.h, 1, 1, "17", 1, kInk), 8);
  // '1' at x 1..3, then '7' at x 5..7: its top row lit, then only its right column.
  for (int x = 5; x < 8; ++x) EXPECT_TRUE(c.lit(x, 1)) << x;
  for (int y = 2; y < 6; ++y) {
    EXPECT_TRUE(c.lit(7, y)) << y;
    EXPECT_TRUE(c.untouched(5, y) && c.untouched(6, y)) << y;
  }
  for (int y = 0; y < 7; ++y) EXPECT_TRUE(c.untouched(4, y) && c.untouched(8, y)) << "the gaps, row " << y;
}

// Drawn over the right and bottom edges: the part inside is the glyph, nothing wraps onto the next row's
// left columns, and nothing is written past the image (into the guard bytes after it).
TEST(SweepSheet, PixelFontIsClippedAtTheImagesEdges) {
  const std::size_t guard = 256;
  Canvas c(20, 10, guard);
  drawPixelText(c.rgba, c.w, c.h, 18, 6, "888", 2, kInk);
  for (std::size_t i = std::size_t(c.w * c.h * 4); i < c.rgba.size(); ++i) ASSERT_EQ(c.rgba[i], 7) << i;
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      const bool want = x >= 18 && y >= 6 && kDigitGlyphs[8][(y - 6) / 2][(x - 18) / 2] == '#';
      EXPECT_EQ(c.lit(x, y), want) << x << "," << y;
      if (!want) {
        EXPECT_TRUE(c.untouched(x, y)) << x << "," << y;
      }
    }
  // Drawn over the left and top edges too.
  Canvas d(8, 8, guard);
  drawPixelText(d.rgba, d.w, d.h, -1, -2, "0", 1, kInk);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 2; ++x) EXPECT_EQ(d.lit(x, y), kDigitGlyphs[0][y + 2][x + 1] == '#') << x << "," << y;
  EXPECT_TRUE(d.untouched(2, 0) && d.untouched(0, 3));
}

}  // namespace
}  // namespace lightlab
