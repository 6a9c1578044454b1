// PNG encoding of a 1280x720 frame: LightLab's writePng at several zlib levels against
// stb_image_write (the peer) and against libpng's own adaptive filter choice at level 1 (what
// writePng's fixed filter is chosen over). Bytes written are reported as a counter.
#include <benchmark/benchmark.h>
#include <png.h>
#include <stb/stb_image_write.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "png_io.hpp"

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// What the renderer produces: a flat background, a lit sphere (a smooth gradient) and a floor
// band. `textured` adds a patterned, slightly grainy texture on the sphere and a checker floor,
// the harder case for the compressor.
std::vector<std::uint8_t> frame(bool textured) {
  std::vector<std::uint8_t> px(std::size_t(kWidth) * kHeight * 4);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      std::uint8_t* p = &px[(std::size_t(y) * kWidth + std::size_t(x)) * 4];
      float r = 0.1f, g = 0.1f, b = 0.12f;
      const float cx = (float(x) - kWidth * 0.5f) / (kHeight * 0.35f);
      const float cy = (float(y) - kHeight * 0.45f) / (kHeight * 0.35f);
      const float d2 = cx * cx + cy * cy;
      if (d2 < 1.0f) {
        const float nz = std::sqrt(1.0f - d2);
        const float lit = std::fmax(0.0f, 0.6f * cx - 0.3f * cy + 0.74f * nz);
        float tex = 1.0f;
        if (textured) {
          const float u = std::atan2(cx, nz) * 8.0f, v = std::asin(cy) * 8.0f;
          const std::uint32_t cell = hash(std::uint32_t(int(u * 40.0f) * 7919 + int(v * 40.0f)));
          tex = 0.75f + 0.15f * std::sin(u * 3.0f) * std::cos(v * 2.0f) + 0.04f * float(cell & 255u) / 255.0f;
        }
        const float s = (0.1f + 0.8f * lit) * tex;
        r = 0.9f * s;
        g = 0.5f * s;
        b = 0.3f * s;
      } else if (float(y) > kHeight * 0.8f) {
        const float t = (float(y) - kHeight * 0.8f) / (kHeight * 0.2f);
        float shade = 0.2f + 0.3f * t;
        if (textured) {
          const float fx = (float(x) - kWidth * 0.5f) / ((t + 0.05f) * 100.0f), fz = 2.0f / (t + 0.05f);
          shade *= ((int(std::floor(fx)) + int(std::floor(fz))) & 1) ? 1.3f : 0.7f;
        }
        r = g = b = shade;
      }
      p[0] = std::uint8_t(r * 255.0f + 0.5f);
      p[1] = std::uint8_t(g * 255.0f + 0.5f);
      p[2] = std::uint8_t(b * 255.0f + 0.5f);
      p[3] = 255;
    }
  return px;
}

const std::vector<std::uint8_t>& image(bool textured) {
  static const std::vector<std::uint8_t> plain = frame(false), detailed = frame(true);
  return textured ? detailed : plain;
}

std::string outFile(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("lightlab_png_bench_") + name)).string();
}

void finish(benchmark::State& state, const std::string& path) {
  state.counters["bytes"] = double(std::filesystem::file_size(path));
  state.SetBytesProcessed(std::int64_t(state.iterations()) * kWidth * kHeight * 4);
  std::filesystem::remove(path);
}

void BM_PngEncode_libpng(benchmark::State& state, bool textured) {
  const int level = int(state.range(0));
  const auto& px = image(textured);
  const std::string path = outFile("libpng.png");
  const std::string settings = "{\"version\": 1}";
  for (auto _ : state) lightlab::writePng(path, kWidth, kHeight, px, settings, level);
  finish(state, path);
}

// libpng with its default adaptive filter search, otherwise as writePng.
void BM_PngEncode_libpngAdaptive(benchmark::State& state, bool textured) {
  const int level = int(state.range(0));
  const auto& px = image(textured);
  const std::string path = outFile("adaptive.png");
  std::vector<png_bytep> rows(kHeight);
  for (int y = 0; y < kHeight; ++y)
    rows[std::size_t(y)] = const_cast<png_bytep>(px.data()) + std::size_t(y) * kWidth * 4;
  for (auto _ : state) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, kWidth, kHeight, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, level);
    png_set_compression_buffer_size(png, 256 * 1024);
    png_set_rows(png, info, rows.data());
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
  }
  finish(state, path);
}

void BM_PngEncode_stb(benchmark::State& state, bool textured) {
  const auto& px = image(textured);
  const std::string path = outFile("stb.png");
  stbi_write_png_compression_level = int(state.range(0));
  for (auto _ : state) {
    if (!stbi_write_png(path.c_str(), kWidth, kHeight, 4, px.data(), kWidth * 4))
      state.SkipWithError("stb failed");
  }
  stbi_write_png_compression_level = 8;
  finish(state, path);
}

BENCHMARK_CAPTURE(BM_PngEncode_libpng, frame, false)
    ->Name("BM_PngEncode/libpng")
    ->Arg(1)
    ->Arg(6)
    ->Arg(9)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PngEncode_libpngAdaptive, frame, false)
    ->Name("BM_PngEncode/libpng-adaptive")
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
// stb's default level is 8; 1 is its fastest that still compresses.
BENCHMARK_CAPTURE(BM_PngEncode_stb, frame, false)
    ->Name("BM_PngEncode/stb")
    ->Arg(8)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_PngEncode_libpng, textured, true)
    ->Name("BM_PngEncodeTextured/libpng")
    ->Arg(1)
    ->Arg(6)
    ->Arg(9)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PngEncode_libpngAdaptive, textured, true)
    ->Name("BM_PngEncodeTextured/libpng-adaptive")
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PngEncode_stb, textured, true)
    ->Name("BM_PngEncodeTextured/stb")
    ->Arg(8)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
