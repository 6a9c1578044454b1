#include "gltf/image_decoding.hpp"

#include <stb_image.h>

#include <new>

#include "gltf/common.hpp"

namespace lightlab::gltf {
namespace {

void makeWhite(tinygltf::Image* image) {
  image->width = 1;
  image->height = 1;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = kUnsignedByte;
  image->image.assign(4, 255);
}

std::string failureReason(int size) {
  const char* reason = size <= 0 ? "no data" : stbi_failure_reason();
  return "could not be decoded (" + std::string(reason ? reason : "unknown") + ")";
}

// Decoding failures become warnings with a white placeholder: a broken texture should not cost the user
// the geometry.
bool decodeCallback(tinygltf::Image* image, const int imageIndex, std::string* err, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
  auto* state = static_cast<ImageDecoding*>(user);
  const std::string label = imageLabel(*image, imageIndex);
  if (image->bufferView >= 0 && state->model) {
    // tinygltf computes the pointer from the bufferView without checking it against the buffer.
    const tinygltf::BufferView& view = state->model->bufferViews[std::size_t(image->bufferView)];
    const tinygltf::Buffer& buffer = state->model->buffers[std::size_t(view.buffer)];
    if (!fitsIn(view.byteOffset, view.byteLength, 1, buffer.data.size())) {
      if (err) {
        *err += label + ": bufferView " + std::to_string(image->bufferView) + " (offset " +
                std::to_string(view.byteOffset) + ", length " + std::to_string(view.byteLength) +
                ") does not fit buffer " + std::to_string(view.buffer) + " (" +
                std::to_string(buffer.data.size()) + " bytes)";
      }
      return false;
    }
  }
  DecodedImage decoded;
  std::string why;
  if (!decodeImageBytes(bytes, size, &decoded, &why)) {
    state->warnings.push_back(label + " " + why + "; using a white 1x1 image");
    makeWhite(image);
    return true;
  }
  image->image = std::move(decoded.rgba);
  image->width = decoded.width;
  image->height = decoded.height;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = kUnsignedByte;
  return true;
}

}  // namespace

bool decodeImageBytes(const unsigned char* bytes, int size, DecodedImage* out, std::string* why) {
  try {
    int w = 0, h = 0, comp = 0;
    if (size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
      *why = failureReason(size);
      return false;
    }
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
      *why = "is " + std::to_string(w) + "x" + std::to_string(h) + ", outside 1.." +
             std::to_string(kMaxImageSide) + " per side";
      return false;
    }
    unsigned char* pixels = stbi_load_from_memory(bytes, size, &w, &h, &comp, 4);
    if (!pixels) {
      *why = failureReason(size);
      return false;
    }
    try {
      out->rgba.assign(pixels, pixels + std::size_t(w) * std::size_t(h) * 4);
    } catch (...) {
      stbi_image_free(pixels);
      throw;
    }
    stbi_image_free(pixels);
    out->width = w;
    out->height = h;
    return true;
  } catch (const std::bad_alloc&) {
    *why = "is too large to decode";
    return false;
  }
}

std::string imageLabel(const tinygltf::Image& image, int index) {
  std::string label = "image " + std::to_string(index);
  if (!image.name.empty()) label += " " + quote(image.name);
  if (!image.uri.empty()) label += " (" + quote(image.uri) + ")";
  return label;
}

void setImageDecoder(tinygltf::TinyGLTF& loader, ImageDecoding& state) {
  loader.SetImageLoader(decodeCallback, &state);
}

}  // namespace lightlab::gltf
