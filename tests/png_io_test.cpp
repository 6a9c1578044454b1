#include "png_io.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "error.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

std::string outPath(const std::string& name) {
  return test::outputPath("png_io", name);
}

// Noise, gradients and partial alpha: every byte value and filter case shows up.
std::vector<std::uint8_t> testPixels(int w, int h) {
  std::vector<std::uint8_t> px(std::size_t(w) * std::size_t(h) * 4);
  std::uint32_t state = 12345;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &px[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
      state = state * 1664525u + 1013904223u;
      p[0] = std::uint8_t(x * 255 / std::max(1, w - 1));
      p[1] = std::uint8_t(y * 255 / std::max(1, h - 1));
      p[2] = std::uint8_t(state >> 24);
      p[3] = std::uint8_t((x + y) % 7 == 0 ? 0 : 255 - (x % 3) * 40);
    }
  return px;
}

std::vector<char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void writeBytes(const std::string& path, const char* data, std::size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, std::streamsize(n));
}

// Expects readPng(path) to throw an Error whose message starts with the path.
void expectReadError(const std::string& path) {
  try {
    readPng(path);
    FAIL() << "no error for " << path;
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

TEST(PngIo, RoundTripIsExactAndKeepsSettings) {
  const int w = 37, h = 23;  // odd sizes catch stride mistakes
  const auto px = testPixels(w, h);
  const std::string json = "{\n  \"version\": 1,\n  \"light\": {\"direction\": [1, -2, 0.5]}\n}\n";
  const std::string path = outPath("roundtrip.png");
  writePng(path, w, h, px, json, 1);
  const PngImage img = readPng(path);
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.rgba, px);
  EXPECT_EQ(img.settingsJson, json);
  EXPECT_EQ(readPngSettings(path), json);
}

TEST(PngIo, NoSettingsMeansEmptyText) {
  const std::string path = outPath("nosettings.png");
  writePng(path, 4, 4, testPixels(4, 4), "", 6);
  EXPECT_TRUE(readPng(path).settingsJson.empty());
  EXPECT_TRUE(readPngSettings(path).empty());
}

TEST(PngIo, EveryLevelDecodesToTheSamePixels) {
  const int w = 64, h = 40;
  const auto px = testPixels(w, h);
  for (int level : {0, 1, 2, 6, 9}) {
    const std::string path = outPath("level" + std::to_string(level) + ".png");
    writePng(path, w, h, px, "{}", level);
    EXPECT_EQ(readPng(path).rgba, px) << "level " << level;
  }
}

TEST(PngIo, IndependentDecoderAgrees) {
  const int w = 50, h = 31;
  const auto px = testPixels(w, h);
  const std::string path = outPath("stb.png");
  writePng(path, w, h, px, "{\"x\": 1}", 1);
  int sw = 0, sh = 0, comp = 0;
  unsigned char* data = stbi_load(path.c_str(), &sw, &sh, &comp, 4);
  ASSERT_NE(data, nullptr) << stbi_failure_reason();
  EXPECT_EQ(sw, w);
  EXPECT_EQ(sh, h);
  EXPECT_EQ(comp, 4);
  const std::vector<std::uint8_t> decoded(data, data + std::size_t(w) * std::size_t(h) * 4);
  stbi_image_free(data);
  EXPECT_EQ(decoded, px);
}

// Other encoders' formats, written with libpng's simplified API and checked against stb_image.
void checkFormat(png_uint_32 format, const char* name) {
  const int w = 19, h = 11;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = w;
  image.height = h;
  image.format = format;
  std::vector<std::uint16_t> buffer(PNG_IMAGE_SIZE(image) / 2 + 1);
  auto* bytes = reinterpret_cast<std::uint8_t*>(buffer.data());
  if (format & PNG_FORMAT_FLAG_COLORMAP) {
    image.colormap_entries = 16;
    std::vector<std::uint8_t> map(16 * 3);
    for (int i = 0; i < 48; ++i) map[std::size_t(i)] = std::uint8_t(i * 5);
    for (std::size_t i = 0; i < PNG_IMAGE_SIZE(image); ++i) bytes[i] = std::uint8_t(i % 16);
    const std::string path = outPath(std::string(name) + ".png");
    ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, bytes, 0, map.data())) << image.message;
    const PngImage ours = readPng(path);
    for (int i = 0; i < w * h; ++i) {
      const int idx = i % 16;
      ASSERT_EQ(ours.rgba[std::size_t(i) * 4], idx * 15) << name;
      ASSERT_EQ(ours.rgba[std::size_t(i) * 4 + 1], idx * 15 + 5) << name;
      ASSERT_EQ(ours.rgba[std::size_t(i) * 4 + 3], 255) << name;
    }
    return;
  }
  const bool linear = format & PNG_FORMAT_FLAG_LINEAR;
  for (std::size_t i = 0; i < PNG_IMAGE_SIZE(image); ++i) bytes[i] = std::uint8_t(i * 37 + 11);
  const std::string path = outPath(std::string(name) + ".png");
  ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, bytes, 0, nullptr)) << image.message;

  const PngImage ours = readPng(path);
  ASSERT_EQ(ours.width, w);
  ASSERT_EQ(ours.height, h);
  int sw = 0, sh = 0, comp = 0;
  unsigned char* data = stbi_load(path.c_str(), &sw, &sh, &comp, 4);
  ASSERT_NE(data, nullptr) << stbi_failure_reason();
  int maxDiff = 0;
  for (int i = 0; i < w * h * 4; ++i)
    maxDiff = std::max(maxDiff, std::abs(int(ours.rgba[std::size_t(i)]) - data[i]));
  stbi_image_free(data);
  // 16-bit: we round (png_set_scale_16), stb truncates (v >> 8), so they may differ by one.
  EXPECT_LE(maxDiff, linear ? 1 : 0) << name;
}

TEST(PngIo, ReadsOtherFormatsAsRgba8) {
  checkFormat(PNG_FORMAT_GRAY, "gray");
  checkFormat(PNG_FORMAT_GA, "gray_alpha");
  checkFormat(PNG_FORMAT_RGB, "rgb");
  checkFormat(PNG_FORMAT_LINEAR_RGB_ALPHA, "rgba16");
  checkFormat(PNG_FORMAT_LINEAR_Y, "gray16");
  checkFormat(PNG_FORMAT_RGB_COLORMAP, "palette");
}

TEST(PngIo, TruncatedFileIsAnError) {
  const std::string good = outPath("full.png");
  writePng(good, 64, 64, testPixels(64, 64), "{}", 1);
  const auto bytes = readBytes(good);
  for (std::size_t keep : {std::size_t(8), std::size_t(30), bytes.size() / 2, bytes.size() - 13}) {
    const std::string path = outPath("truncated" + std::to_string(keep) + ".png");
    writeBytes(path, bytes.data(), keep);
    expectReadError(path);
  }
}

TEST(PngIo, CorruptDataIsAnError) {
  const std::string good = outPath("tocorrupt.png");
  writePng(good, 64, 64, testPixels(64, 64), "", 1);
  auto bytes = readBytes(good);
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i) bytes[i] = char(~bytes[i]);
  const std::string path = outPath("corrupt.png");
  writeBytes(path, bytes.data(), bytes.size());
  expectReadError(path);
}

// Damaged files either decode or throw Error: never crash, hang or throw anything else. Run under
// the sanitizer build this is a small fuzz pass over the header, text and IDAT paths.
TEST(PngIo, MutatedFilesFailCleanly) {
  const std::string good = outPath("tomutate.png");
  writePng(good, 16, 9, testPixels(16, 9), "{\"version\": 1}", 6);
  const auto bytes = readBytes(good);
  std::uint32_t state = 99;
  const std::string path = outPath("mutated.png");
  for (int round = 0; round < 300; ++round) {
    auto copy = bytes;
    const int flips = 1 + round % 4;
    for (int k = 0; k < flips; ++k) {
      state = state * 1664525u + 1013904223u;
      const std::size_t at = 8 + (state >> 8) % (copy.size() - 8);  // keep the signature
      copy[at] = char(state >> 24);
    }
    writeBytes(path, copy.data(), copy.size());
    try {
      const PngImage img = readPng(path);
      EXPECT_EQ(img.rgba.size(), std::size_t(img.width) * std::size_t(img.height) * 4);
    } catch (const Error&) {
    }
    try {
      readPngSettings(path);
    } catch (const Error&) {
    }
  }
}

TEST(PngIo, NonPngIsAnError) {
  const std::string path = outPath("not_a_png.png");
  const std::string text = "this is not a PNG file at all";
  writeBytes(path, text.data(), text.size());
  expectReadError(path);
  const std::string empty = outPath("empty.png");
  writeBytes(empty, "", 0);
  expectReadError(empty);
  expectReadError(outPath("does_not_exist.png"));
}

TEST(PngIo, RefusesHugeDimensionsBeforeDecoding) {
  // A 40000x1 gray image is tiny on disk but wider than the limit.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 40000;
  image.height = 1;
  image.format = PNG_FORMAT_GRAY;
  std::vector<std::uint8_t> row(40000, 7);
  const std::string path = outPath("wide.png");
  ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, row.data(), 0, nullptr));
  try {
    readPng(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("40000x1"), std::string::npos) << e.what();
  }
}

TEST(PngIo, WriteErrorsNameThePath) {
  const std::string bad = outPath("no_such_dir/x.png");
  EXPECT_THROW(writePng(bad, 2, 2, testPixels(2, 2), "", 1), Error);
  const std::string path = outPath("size_mismatch.png");
  EXPECT_THROW(writePng(path, 3, 2, testPixels(2, 2), "", 1), Error);
  EXPECT_THROW(writePng(path, 2, 2, testPixels(2, 2), "", 10), Error);
  try {
    writePng(bad, 2, 2, testPixels(2, 2), "", 1);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
  }
}

TEST(PngStreamWriter, RowsInUnevenStripsDecodeToThePicture) {
  const int w = 41, h = 29;
  const auto px = testPixels(w, h);
  const std::string path = outPath("stream.png");
  {
    PngStreamWriter png(path, w, h, "{\"s\": 2}", 1);
    int y = 0;
    for (const int rows : {1, 7, 0, 13, 8}) {
      png.writeRows(px.data() + std::size_t(y) * std::size_t(w) * 4, rows);
      y += rows;
    }
    ASSERT_EQ(y, h);
    png.finish();
  }
  int sw = 0, sh = 0, comp = 0;  // stb_image: a decoder that is not the one writing
  unsigned char* data = stbi_load(path.c_str(), &sw, &sh, &comp, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(sw, w);
  EXPECT_EQ(sh, h);
  EXPECT_TRUE(std::equal(px.begin(), px.end(), data));
  stbi_image_free(data);
  EXPECT_EQ(readPngSettings(path), "{\"s\": 2}");
}

TEST(PngStreamWriter, NothingAppearsUntilFinishAndAnUnfinishedWriteKeepsThePrevious) {
  const int w = 8, h = 6;
  const auto px = testPixels(w, h);
  const std::string path = outPath("stream_keep.png");
  writePng(path, 2, 2, testPixels(2, 2), "", 1);
  const auto before = readBytes(path);
  {
    PngStreamWriter png(path, w, h, "", 1);
    png.writeRows(px.data(), h - 1);
    EXPECT_EQ(readBytes(path), before);  // a reader sees the old file while rows stream in
    EXPECT_THROW(png.finish(), Error);   // a row is missing: no half picture is committed
  }
  EXPECT_EQ(readBytes(path), before);
  {
    PngStreamWriter png(path, w, h, "", 1);
    EXPECT_THROW(png.writeRows(px.data(), h + 1), Error);
  }  // destroyed without finish()
  EXPECT_EQ(readBytes(path), before);
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path()))
    EXPECT_EQ(entry.path().filename().string().rfind(".stream_keep.png.", 0), std::string::npos)
        << "temporary file left: " << entry.path();
  {
    PngStreamWriter png(path, w, h, "", 1);
    png.writeRows(px.data(), h);
    png.finish();
  }
  EXPECT_EQ(readPng(path).rgba, px);
}

}  // namespace
}  // namespace lightlab
