#pragma once
// Internal to the render library: decoding the model's images to RGBA8, every failure a warning and a
// white placeholder.
#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "internal.hpp"

namespace lightlab::gltf {

constexpr int kMaxImageSide = 16384;

/// An image decoded to 8-bit RGBA.
struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgba;
};

/// Decodes an encoded image (any format stb_image reads). On failure returns false and sets `why` to
/// what follows the image's label in the warning. The one place that decides which bytes become pixels.
bool decodeImageBytes(const unsigned char* bytes, int size, DecodedImage* out, std::string* why);

/// "image N 'name' (uri)", as messages name an image.
std::string imageLabel(const tinygltf::Image& image, int index);

/// State of the decoder tinygltf calls; it cannot throw through tinygltf, so it records.
struct ImageDecoding {
  const tinygltf::Model* model = nullptr;  // being parsed, for the bufferView check
  std::vector<std::string> warnings;
};

/// Makes `loader` decode images through decodeImageBytes; `state` must outlive the load.
void setImageDecoder(tinygltf::TinyGLTF& loader, ImageDecoding& state);

}  // namespace lightlab::gltf
