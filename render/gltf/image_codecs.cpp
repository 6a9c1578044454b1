// PNG through libpng and JPEG through libjpeg-turbo. Both report errors by longjmp: each decoder runs in
// a function that holds no object with a destructor, its state lives in a job struct owned by the caller,
// and the caller frees the decoder's own state whether it finished or jumped.
#include "gltf/image_codecs.hpp"

#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace lightlab::gltf {
namespace {

constexpr unsigned char kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
// Caps what a hostile file can make either decoder hold beyond the pixels: libpng's ancillary chunks
// (a zTXt or iCCP bomb), libjpeg's coefficient buffers (a progressive image keeps them all).
constexpr png_alloc_size_t kMaxPngChunkBytes = 8u << 20;
constexpr long kMaxJpegWorkBytes = 384L << 20;
// A progressive JPEG may have any number of scans, each a pass over the whole image.
constexpr int kMaxJpegScans = 500;

std::uint32_t readBe32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}
int readBe16(const unsigned char* p) {
  return int(p[0]) << 8 | p[1];
}

/// A name for what the bytes look like, for the warning about an image that is neither PNG nor JPEG.
std::string guessFormat(const unsigned char* b, std::size_t size) {
  const auto starts = [&](const char* magic) {
    const std::size_t n = std::strlen(magic);
    return size >= n && std::memcmp(b, magic, n) == 0;
  };
  if (size >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7') return "a PNM/PPM/PGM image";
  if (starts("BM")) return "a BMP image";
  if (starts("GIF8")) return "a GIF image";
  if (size >= 12 && starts("RIFF") && std::memcmp(b + 8, "WEBP", 4) == 0) return "a WebP image";
  if (starts("#?RADIANCE") || starts("#?RGBE")) return "a Radiance HDR image";
  if (starts("8BPS")) return "a PSD image";
  if (starts("\xABKTX")) return "a KTX image";
  if (starts("DDS ")) return "a DDS image";
  if (size >= 18 && (b[2] == 2 || b[2] == 10 || b[2] == 3 || b[2] == 1)) return "possibly a TGA image";
  return "an unknown format";
}

bool readPngHeader(const unsigned char* bytes, std::size_t size, ImageHeader* out, std::string* why) {
  if (size < 29 || readBe32(bytes + 8) != 13 || std::memcmp(bytes + 12, "IHDR", 4) != 0) {
    *why = "a PNG without a complete IHDR header";
    return false;
  }
  const std::uint32_t w = readBe32(bytes + 16), h = readBe32(bytes + 20);
  if (w < 1 || h < 1 || w > std::uint32_t(kMaxImageSide) || h > std::uint32_t(kMaxImageSide)) {
    *why = "a PNG declaring " + std::to_string(w) + "x" + std::to_string(h) + ", outside 1.." +
           std::to_string(kMaxImageSide) + " per side";
    return false;
  }
  out->format = ImageFormat::Png;
  out->width = int(w);
  out->height = int(h);
  out->interlaced = bytes[28] != 0;
  return true;
}

// The frame header (SOFn) gives the size; markers before it are skipped by their lengths.
bool readJpegHeader(const unsigned char* bytes, std::size_t size, ImageHeader* out, std::string* why) {
  std::size_t pos = 2;
  while (pos < size) {
    if (bytes[pos] != 0xFF) break;
    while (pos < size && bytes[pos] == 0xFF) ++pos;  // fill bytes
    if (pos >= size) break;
    const int marker = bytes[pos++];
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) continue;  // no length
    if (marker == 0xD9 || marker == 0xDA || pos + 2 > size) break;       // image data before a frame
    const int length = readBe16(bytes + pos);
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame) {
      if (length < 8 || pos + 7 > size) break;
      const int h = readBe16(bytes + pos + 3), w = readBe16(bytes + pos + 5);
      if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
        *why = "a JPEG declaring " + std::to_string(w) + "x" + std::to_string(h) + ", outside 1.." +
               std::to_string(kMaxImageSide) + " per side";
        return false;
      }
      out->format = ImageFormat::Jpeg;
      out->width = w;
      out->height = h;
      out->interlaced = false;
      return true;
    }
    if (length < 2) break;
    pos += std::size_t(length);
  }
  *why = "a JPEG without a readable frame header: truncated or corrupt";
  return false;
}

// ---- PNG -----------------------------------------------------------------------------------------

struct PngJob {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  ImageHeader header;
  int reduction = 1;
  char error[200] = "";
  std::vector<unsigned char> row;   // one source row, RGBA
  std::vector<std::uint32_t> sums;  // one output row's box sums
  std::vector<png_bytep> rows;      // the output rows, for an interlaced image
  std::vector<unsigned char>* pixels = nullptr;
};

void pngRead(png_structp png, png_bytep out, png_size_t n) {
  auto* job = static_cast<PngJob*>(png_get_io_ptr(png));
  if (n > job->size - job->pos) png_error(png, "the file is truncated");
  std::memcpy(out, job->data + job->pos, n);
  job->pos += n;
}

void pngError(png_structp png, png_const_charp message) {
  auto* job = static_cast<PngJob*>(png_get_error_ptr(png));
  std::snprintf(job->error, sizeof job->error, "%s", message);
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}  // ancillary trouble (a bad profile) keeps the pixels

// Adds source row `y` to the box sums and writes the output row when its block is complete.
void addRow(PngJob& job, int y) {
  const int w = job.header.width, r = job.reduction;
  const int outW = reducedSide(w, r);
  const unsigned char* p = job.row.data();
  for (int ox = 0, x = 0; ox < outW; ++ox) {
    std::uint32_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (const int end = std::min(x + r, w); x < end; ++x, p += 4)
      s0 += p[0], s1 += p[1], s2 += p[2], s3 += p[3];
    std::uint32_t* s = &job.sums[std::size_t(ox) * 4];
    s[0] += s0, s[1] += s1, s[2] += s2, s[3] += s3;
  }
  if ((y + 1) % r != 0 && y + 1 != job.header.height) return;
  const int blockRows = y % r + 1;
  unsigned char* out = job.pixels->data() + std::size_t(y / r) * std::size_t(outW) * 4;
  for (int ox = 0; ox < outW; ++ox) {
    const std::uint32_t count = std::uint32_t(blockRows * std::min(r, w - ox * r));
    for (int c = 0; c < 4; ++c) {
      std::uint32_t& s = job.sums[std::size_t(ox) * 4 + std::size_t(c)];
      out[ox * 4 + c] = static_cast<unsigned char>((s + count / 2) / count);
      s = 0;
    }
  }
}

bool runPng(png_structp png, png_infop info, PngJob& job) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, &job, pngRead);
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_set_chunk_malloc_max(png, kMaxPngChunkBytes);
  png_read_info(png, info);
  const int w = job.header.width, h = job.header.height;
  if (png_get_image_width(png, info) != png_uint_32(w) || png_get_image_height(png, info) != png_uint_32(h))
    png_error(png, "the header changed between reads");
  const int colorType = png_get_color_type(png, info);
  png_set_expand(png);    // palette and low-bit grey to 8 bits, tRNS to alpha
  png_set_strip_16(png);  // the high byte, as stb_image did
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  const int passes = png_set_interlace_handling(png);
  if (passes > 1 && job.reduction != 1) png_error(png, "an interlaced image is only decoded at full size");
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != std::size_t(w) * 4) png_error(png, "unexpected row layout");
  const std::size_t outW = std::size_t(reducedSide(w, job.reduction));
  const std::size_t outH = std::size_t(reducedSide(h, job.reduction));
  job.pixels->resize(outW * outH * 4);
  if (passes > 1 || job.reduction == 1) {
    // Straight into the output; interlaced images come here only at full size.
    job.rows.resize(std::size_t(h));
    for (int y = 0; y < h; ++y) job.rows[std::size_t(y)] = job.pixels->data() + std::size_t(y) * outW * 4;
    png_read_image(png, job.rows.data());
  } else {
    job.row.resize(std::size_t(w) * 4);
    job.sums.assign(outW * 4, 0);
    for (int y = 0; y < h; ++y) {
      png_read_row(png, job.row.data(), nullptr);
      addRow(job, y);
    }
  }
  png_read_end(png, nullptr);
  return true;
}

bool decodePng(const unsigned char* bytes, std::size_t size, const ImageHeader& header, int reduction,
               std::vector<unsigned char>& pixels, std::string* why) {
  PngJob job;
  job.data = bytes;
  job.size = size;
  job.header = header;
  job.reduction = reduction;
  job.pixels = &pixels;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::bad_alloc();
  }
  bool ok = false;
  try {
    ok = runPng(png, info, job);
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) *why = std::string("a truncated or corrupt PNG: ") + job.error;
  return ok;
}

// ---- JPEG ----------------------------------------------------------------------------------------

struct JpegJob {
  jpeg_error_mgr mgr;  // first: libjpeg hands back a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
  jpeg_decompress_struct cinfo;
  jpeg_progress_mgr progress;
  bool created = false;
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  ImageHeader header;
  int reduction = 1;
  std::vector<unsigned char>* pixels = nullptr;
};

[[noreturn]] void jpegErrorExit(j_common_ptr cinfo) {
  auto* job = reinterpret_cast<JpegJob*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, job->message);
  std::longjmp(job->jump, 1);
}

// Keeps the first warning's text instead of printing it; emit_message counts them.
void jpegOutputMessage(j_common_ptr cinfo) {
  auto* job = reinterpret_cast<JpegJob*>(cinfo->err);
  if (job->message[0] == '\0') (*cinfo->err->format_message)(cinfo, job->message);
}

void jpegProgress(j_common_ptr cinfo) {
  auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (d->input_scan_number <= kMaxJpegScans) return;
  auto* job = reinterpret_cast<JpegJob*>(cinfo->err);
  std::snprintf(job->message, sizeof job->message, "more than %d progressive scans", kMaxJpegScans);
  std::longjmp(job->jump, 1);
}

bool runJpeg(JpegJob& job) {
  if (setjmp(job.jump)) return false;
  jpeg_create_decompress(&job.cinfo);
  job.created = true;
  job.cinfo.mem->max_memory_to_use = kMaxJpegWorkBytes;
  job.progress.progress_monitor = jpegProgress;
  job.cinfo.progress = &job.progress;
  jpeg_mem_src(&job.cinfo, job.data, static_cast<unsigned long>(job.size));
  jpeg_read_header(&job.cinfo, TRUE);
  if (job.cinfo.image_width != JDIMENSION(job.header.width) ||
      job.cinfo.image_height != JDIMENSION(job.header.height)) {
    std::snprintf(job.message, sizeof job.message, "the decoder reads %ux%u", job.cinfo.image_width,
                  job.cinfo.image_height);
    return false;
  }
  job.cinfo.out_color_space = JCS_EXT_RGBA;
  job.cinfo.scale_num = 1;
  job.cinfo.scale_denom = unsigned(job.reduction);
  jpeg_start_decompress(&job.cinfo);
  const std::size_t outW = std::size_t(reducedSide(job.header.width, job.reduction));
  const std::size_t outH = std::size_t(reducedSide(job.header.height, job.reduction));
  if (job.cinfo.output_width != outW || job.cinfo.output_height != outH || job.cinfo.output_components != 4) {
    std::snprintf(job.message, sizeof job.message, "unexpected output layout");
    return false;
  }
  job.pixels->resize(outW * outH * 4);
  while (job.cinfo.output_scanline < job.cinfo.output_height) {
    JSAMPROW row = job.pixels->data() + std::size_t(job.cinfo.output_scanline) * outW * 4;
    jpeg_read_scanlines(&job.cinfo, &row, 1);
  }
  jpeg_finish_decompress(&job.cinfo);
  // libjpeg fills a truncated or corrupt image with grey and only warns: not a picture of the file.
  return job.mgr.num_warnings == 0;
}

bool decodeJpeg(const unsigned char* bytes, std::size_t size, const ImageHeader& header, int reduction,
                std::vector<unsigned char>& pixels, std::string* why) {
  JpegJob job;
  job.data = bytes;
  job.size = size;
  job.header = header;
  job.reduction = reduction;
  job.pixels = &pixels;
  job.cinfo.err = jpeg_std_error(&job.mgr);
  job.mgr.error_exit = jpegErrorExit;
  job.mgr.output_message = jpegOutputMessage;
  bool ok = false;
  try {
    ok = runJpeg(job);
  } catch (...) {
    if (job.created) jpeg_destroy_decompress(&job.cinfo);
    throw;
  }
  if (job.created) jpeg_destroy_decompress(&job.cinfo);
  if (!ok) *why = std::string("a truncated or corrupt JPEG: ") + job.message;
  return ok;
}

}  // namespace

bool readImageHeader(const unsigned char* bytes, std::size_t size, ImageHeader* out, std::string* why) {
  if (!bytes || size == 0) {
    *why = "no data";
    return false;
  }
  if (size >= 8 && std::memcmp(bytes, kPngMagic, 8) == 0) return readPngHeader(bytes, size, out, why);
  if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    return readJpegHeader(bytes, size, out, why);
  *why = "not PNG or JPEG but " + guessFormat(bytes, size) + "; glTF images are PNG or JPEG";
  return false;
}

int reductionFor(const ImageHeader& header) {
  int r = 1;
  while (r < 8 && std::max(header.width, header.height) > kMaxDecodedSide * r) r *= 2;
  return r;
}

int reducedSide(int side, int reduction) {
  return (side + reduction - 1) / reduction;
}

std::uint64_t decodedBytes(const ImageHeader& header, int reduction) {
  return std::uint64_t(reducedSide(header.width, reduction)) *
         std::uint64_t(reducedSide(header.height, reduction)) * 4;
}

bool decodeImage(const unsigned char* bytes, std::size_t size, const ImageHeader& header, int reduction,
                 DecodedImage* out, std::string* why) {
  std::vector<unsigned char> pixels;
  const bool ok = header.format == ImageFormat::Png ? decodePng(bytes, size, header, reduction, pixels, why)
                                                    : decodeJpeg(bytes, size, header, reduction, pixels, why);
  if (!ok) return false;
  out->width = reducedSide(header.width, reduction);
  out->height = reducedSide(header.height, reduction);
  out->rgba = std::move(pixels);
  return true;
}

}  // namespace lightlab::gltf
