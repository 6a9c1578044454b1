#pragma once
// Internal to the render library: the image decoder tinygltf calls. Every image is checked against the
// texture budget from its declared size before it is decoded; a failure to decode is a warning and a
// white placeholder, the budget or memory running out fails the load.
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gltf/image_codecs.hpp"
#include "gltf/internal.hpp"

namespace lightlab::gltf {

/// "image N 'name' (uri)", as messages name an image.
std::string imageLabel(const tinygltf::Image& image, int index);

/// State of the decoder tinygltf calls; it cannot throw through tinygltf, so it records.
struct ImageDecoding {
  const tinygltf::Model* model = nullptr;  // being parsed, for the bufferView check
  std::uint64_t budgetBytes = 0;           // decoded bytes all images may take together
  std::uint64_t decodedBytes = 0;          // what the images decoded so far take
  std::vector<std::string> warnings;
  std::vector<DecodedImage> images;  // by image index; tinygltf's own Image keeps no pixels
  std::string budgetError;           // set when an image would go over the budget
  bool outOfMemory = false;          // set when decoding ran out of memory
};

/// Makes `loader` decode images into `state`, which must outlive the load.
void setImageDecoder(tinygltf::TinyGLTF& loader, ImageDecoding& state);

}  // namespace lightlab::gltf
