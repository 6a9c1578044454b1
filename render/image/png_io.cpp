#include "png_io.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <new>

#include "atomic_file.hpp"
#include "error.hpp"

// libpng reports errors by longjmp. The functions that call setjmp below keep no automatic objects
// with destructors, and every libpng callback only copies into fixed buffers, so a longjmp never
// skips a destructor and no C++ exception ever unwinds through libpng's C frames.

namespace lightlab {
namespace {

// Larger than any GL framebuffer; refusing before allocation keeps a forged header from asking for
// gigabytes.
constexpr png_uint_32 kMaxSide = 32768;

// IDAT chunks of 256 KiB instead of libpng's 8 KiB: fewer chunk headers and CRC restarts.
constexpr std::size_t kCompressionBuffer = 256 * 1024;

struct IoState {
  std::FILE* file = nullptr;
  char error[256] = {};
};

void setError(IoState& s, const char* msg) {
  if (s.error[0] == '\0') std::snprintf(s.error, sizeof s.error, "%s", msg);
}

void onError(png_structp png, png_const_charp msg) {
  setError(*static_cast<IoState*>(png_get_error_ptr(png)), msg);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

void onRead(png_structp png, png_bytep data, png_size_t length) {
  auto* s = static_cast<IoState*>(png_get_io_ptr(png));
  if (std::fread(data, 1, length, s->file) != length) {
    if (std::ferror(s->file))
      setError(*s, std::strerror(errno));
    else
      setError(*s, "unexpected end of file (truncated PNG)");
    png_longjmp(png, 1);
  }
}

void onWrite(png_structp png, png_bytep data, png_size_t length) {
  auto* s = static_cast<IoState*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, s->file) != length) {
    setError(*s, std::strerror(errno));
    png_longjmp(png, 1);
  }
}

void onFlush(png_structp) {}

struct WriteJob {
  IoState io;
  int width = 0, height = 0;
  const char* text = nullptr;  // null: no settings chunk
  int level = 1;
};

bool writeHeader(png_structp png, png_infop info, WriteJob& job) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &job.io, onWrite, onFlush);
  png_set_IHDR(png, info, png_uint_32(job.width), png_uint_32(job.height), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, job.level);
  png_set_compression_buffer_size(png, kCompressionBuffer);
  // At level 1 the adaptive filter search takes ~2.5x the time of the whole encode. Measured on the
  // golden renders and tests/bench/png_bench.cpp: UP alone is as fast as no filter and within ~3%
  // of adaptive's size (NONE is up to 2.4x larger on the normals view, SUB ~7%). Level 0 stores,
  // so filtering is wasted; levels 2+ are asked for size and keep libpng's adaptive choice.
  if (job.level == 0) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  if (job.level == 1) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  if (job.text) {
    png_text t{};
    t.compression = PNG_TEXT_COMPRESSION_NONE;  // plain tEXt: readable by exiftool, identify, strings
    t.key = const_cast<png_charp>(kSettingsPngKey);
    t.text = const_cast<png_charp>(job.text);
    t.text_length = std::strlen(job.text);
    png_set_text(png, info, &t, 1);
  }
  png_write_info(png, info);
  return true;
}

bool writeRowsBody(png_structp png, const std::uint8_t* rgba, int rows, std::size_t rowBytes) {
  if (setjmp(png_jmpbuf(png))) return false;
  for (int y = 0; y < rows; ++y) png_write_row(png, rgba + rowBytes * std::size_t(y));
  return true;
}

bool writeEnd(png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_write_end(png, info);
  return true;
}

struct ReadJob {
  IoState io;
  bool wantPixels = true;
  // Filled by readBody; they live in the caller's frame so a longjmp cannot skip their destructors.
  PngImage* image = nullptr;
  std::vector<png_bytep>* rows = nullptr;
  std::vector<std::uint8_t>* scratch = nullptr;
};

bool findSettings(png_structp png, png_infop info, std::string& out) {
  png_textp text = nullptr;
  int count = 0;
  png_get_text(png, info, &text, &count);
  for (int i = 0; i < count; ++i) {
    if (std::strcmp(text[i].key, kSettingsPngKey) == 0) {
      out.assign(text[i].text, text[i].text_length ? text[i].text_length : text[i].itxt_length);
      return true;
    }
  }
  return false;
}

bool readBody(png_structp png, png_infop info, ReadJob& job) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, &job.io, onRead);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);

  const png_uint_32 w = png_get_image_width(png, info);
  const png_uint_32 h = png_get_image_height(png, info);
  if (w == 0 || h == 0 || w > kMaxSide || h > kMaxSide) {
    std::snprintf(job.io.error, sizeof job.io.error, "image size %ux%u is outside 1..%u per side", w, h,
                  kMaxSide);
    return false;
  }
  PngImage& img = *job.image;
  img.width = int(w);
  img.height = int(h);
  // Settings written by LightLab sit before IDAT: the common --settings case needs no decoding.
  if (!job.wantPixels && findSettings(png, info, img.settingsJson)) return true;

  png_set_expand(png);  // palette -> RGB, gray < 8 bits -> 8, tRNS -> alpha
  png_set_scale_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const std::size_t rowBytes = png_get_rowbytes(png, info);
  if (rowBytes != std::size_t(w) * 4) {
    std::snprintf(job.io.error, sizeof job.io.error, "unexpected row size after conversion to RGBA8");
    return false;
  }

  if (job.wantPixels) {
    img.rgba.resize(rowBytes * h);
    job.rows->resize(h);
    for (png_uint_32 y = 0; y < h; ++y) (*job.rows)[y] = img.rgba.data() + rowBytes * y;
    png_read_image(png, job.rows->data());
  } else {
    // Only the text after IDAT is wanted: stream the rows through one buffer.
    job.scratch->resize(rowBytes);
    for (int p = 0; p < passes; ++p)
      for (png_uint_32 y = 0; y < h; ++y) png_read_row(png, job.scratch->data(), nullptr);
  }
  png_read_end(png, info);
  findSettings(png, info, img.settingsJson);
  return true;
}

PngImage readImpl(const std::string& path, bool wantPixels) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  png_byte sig[8] = {};
  const std::size_t got = std::fread(sig, 1, sizeof sig, f);
  if (got != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
    std::fclose(f);
    throw Error(path, "not a PNG file");
  }
  PngImage image;
  std::vector<png_bytep> rows;
  std::vector<std::uint8_t> scratch;
  ReadJob job;
  job.io.file = f;
  job.wantPixels = wantPixels;
  job.image = &image;
  job.rows = &rows;
  job.scratch = &scratch;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job.io, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::fclose(f);
    throw Error(path, "out of memory");
  }
  bool ok = false;
  try {
    ok = readBody(png, info, job);
  } catch (const std::bad_alloc&) {  // from the pixel vectors, never from inside libpng
    std::snprintf(job.io.error, sizeof job.io.error, "out of memory for a %dx%d image", image.width,
                  image.height);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  if (!ok) throw Error(path, job.io.error[0] ? job.io.error : "cannot decode PNG");
  return image;
}

}  // namespace

struct PngStreamWriter::Impl {
  std::string path;
  AtomicFile out;
  WriteJob job;
  std::string text;
  png_structp png = nullptr;
  png_infop info = nullptr;
  int rowsLeft = 0;
  bool failed = false;
  explicit Impl(const std::string& p) : path(p), out(p) {}
  [[noreturn]] void fail() {
    failed = true;
    throw Error(path, std::string("cannot write PNG: ") + (job.io.error[0] ? job.io.error : "libpng failed"));
  }
};

PngStreamWriter::PngStreamWriter(const std::string& path, int width, int height,
                                 const std::string& settingsJson, int level) {
  if (width <= 0 || height <= 0) throw Error(path, "image size must be positive");
  if (level < 0 || level > 9) throw Error(path, "PNG compression level must be 0-9");
  if (settingsJson.find('\0') != std::string::npos) throw Error(path, "settings text contains a NUL byte");
  auto impl = std::make_unique<Impl>(path);
  Impl& m = *impl;
  m.job.io.file = m.out.file();
  m.job.width = width;
  m.job.height = height;
  m.text = settingsJson;
  m.job.text = m.text.empty() ? nullptr : m.text.c_str();
  m.job.level = level;
  m.rowsLeft = height;
  m.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &m.job.io, onError, onWarning);
  m.info = m.png ? png_create_info_struct(m.png) : nullptr;
  if (!m.info) {
    png_destroy_write_struct(&m.png, nullptr);
    throw Error(path, "out of memory");
  }
  if (!writeHeader(m.png, m.info, m.job)) {
    png_destroy_write_struct(&m.png, &m.info);
    m.fail();
  }
  m_impl = impl.release();
}

PngStreamWriter::~PngStreamWriter() {
  png_destroy_write_struct(&m_impl->png, m_impl->info ? &m_impl->info : nullptr);
  delete m_impl;  // without finish(), AtomicFile removes the temporary file
}

void PngStreamWriter::writeRows(const std::uint8_t* rgba, int rows) {
  Impl& m = *m_impl;
  if (m.failed) throw Error(m.path, "cannot write PNG: an earlier write failed");
  if (rows < 0 || rows > m.rowsLeft) throw Error(m.path, "more rows than the image's height");
  if (!writeRowsBody(m.png, rgba, rows, std::size_t(m.job.width) * 4)) m.fail();
  m.rowsLeft -= rows;
}

void PngStreamWriter::finish() {
  Impl& m = *m_impl;
  if (m.failed) throw Error(m.path, "cannot write PNG: an earlier write failed");
  if (m.rowsLeft != 0)
    throw Error(m.path, "cannot write PNG: " + std::to_string(m.rowsLeft) + " rows missing");
  if (!writeEnd(m.png, m.info)) m.fail();
  // On failure the temporary file goes and the previous PNG stays; never a half-written one.
  m.out.commit();
}

void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
              const std::string& settingsJson, int level) {
  if (width <= 0 || height <= 0) throw Error(path, "image size must be positive");
  if (rgba.size() / 4 / std::size_t(width) != std::size_t(height) ||
      rgba.size() != std::size_t(width) * std::size_t(height) * 4)
    throw Error(path, "pixel buffer does not hold width x height RGBA8 pixels");
  PngStreamWriter writer(path, width, height, settingsJson, level);
  writer.writeRows(rgba.data(), height);
  writer.finish();
}

PngImage readPng(const std::string& path) {
  return readImpl(path, true);
}

std::string readPngSettings(const std::string& path) {
  return readImpl(path, false).settingsJson;
}

}  // namespace lightlab
