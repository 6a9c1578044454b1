#pragma once
// Internal to the render library: the two image formats glTF's core allows, PNG (libpng) and JPEG
// (libjpeg-turbo), recognised by their magic bytes, their declared size read before decoding, and decoded
// to RGBA8 at a power-of-two reduction when they are far larger than anything drawn.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "internal.hpp"

namespace lightlab::gltf {

/// Larger sides are refused (PNG and JPEG allow more; no GL texture here takes them).
constexpr int kMaxImageSide = 16384;
/// Images with a longer side are decoded at 1/2, 1/4 or 1/8 of their size, until they fit: far more
/// texels than any output of the renderer shows, at a sixteenth of a 16384-square image's memory.
constexpr int kMaxDecodedSide = 4096;

enum class ImageFormat { Png, Jpeg };

/// What an image's first bytes declare.
struct ImageHeader {
  ImageFormat format = ImageFormat::Png;
  int width = 0;
  int height = 0;
  bool interlaced = false;  // PNG's Adam7: only decoded at full size
};

/// An image decoded to 8-bit RGBA.
struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgba;
};

/// Reads the format and declared size without decoding. False, with the reason in `why` ("a BMP image..."),
/// for anything
/// that is not a PNG or JPEG with a readable header and sides in 1..kMaxImageSide.
bool readImageHeader(const unsigned char* bytes, std::size_t size, ImageHeader* out, std::string* why);

/// The reduction (1, 2, 4 or 8) that brings both sides to at most kMaxDecodedSide.
int reductionFor(const ImageHeader& header);
/// The decoded side at `reduction`: rounded up, so no source pixel is dropped.
int reducedSide(int side, int reduction);
/// RGBA bytes of the image decoded at `reduction`.
std::uint64_t decodedBytes(const ImageHeader& header, int reduction);

/// Decodes at `reduction` (PNG: a box filter, row by row; JPEG: the decoder's own scaling). False, with
/// the reason in `why`, on any error or warning of the decoder (a truncated file included): the output
/// is then empty, never partly filled. May throw std::bad_alloc.
bool decodeImage(const unsigned char* bytes, std::size_t size, const ImageHeader& header, int reduction,
                 DecodedImage* out, std::string* why);

}  // namespace lightlab::gltf
