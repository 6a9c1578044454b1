#pragma once
// Internal to the render library: the image decoder tinygltf calls, which only reads each image's header,
// so the texture budget is checked against every image's declared size before any is decoded; a failure
// to decode is then a warning and a white placeholder.
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gltf/image_codecs.hpp"
#include "gltf/load_context.hpp"
#include "internal.hpp"

namespace lightlab::gltf {

/// "image N 'name' (uri)", as messages name an image.
std::string imageLabel(const tinygltf::Image& image, int index);

/// An image whose header was read while tinygltf parsed, decoded once every image's size is known.
struct PendingImage {
  int index = 0;
  std::string label;
  ImageHeader header;
  int reduction = 1;
  std::vector<unsigned char> encoded;  // a copy: tinygltf frees its own after the callback
};

/// State of the decoder tinygltf calls; it cannot throw through tinygltf, so it records.
struct ImageDecoding {
  const tinygltf::Model* model = nullptr;  // being parsed, for the bufferView check
  std::uint64_t decodedBytes = 0;          // what the pending images will take decoded
  std::vector<std::string> warnings;
  std::vector<PendingImage> pending;
  std::vector<DecodedImage> images;  // by image index; tinygltf's own Image keeps no pixels
};

/// Makes `loader` read image headers into `state`, which must outlive the load; nothing is decoded yet.
void setImageDecoder(tinygltf::TinyGLTF& loader, ImageDecoding& state);

/// The texture budget against every image's declared size: "" when within it, else the reason.
std::string checkTextureBudget(const ImageDecoding& state, std::uint64_t budgetBytes);

/// Decodes the pending images into state.images; a failure is a warning and a white image. Throws
/// std::bad_alloc when memory runs out, LoadCancelled (between images) once the context's flag is set.
void decodePendingImages(ImageDecoding& state, LoadContext& context);

}  // namespace lightlab::gltf
