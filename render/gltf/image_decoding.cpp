#include "gltf/image_decoding.hpp"

#include <new>

#include "gltf/common.hpp"

namespace lightlab::gltf {
namespace {

constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;

// The placeholder; the pixels go to the conversion through ImageDecoding::images.
void describe(tinygltf::Image* image, int width, int height) {
  image->width = width;
  image->height = height;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = kUnsignedByte;
  image->image.clear();
}

void store(ImageDecoding& state, int index, DecodedImage decoded) {
  if (state.images.size() <= std::size_t(index)) state.images.resize(std::size_t(index) + 1);
  state.images[std::size_t(index)] = std::move(decoded);
}

// A broken texture should not cost the user the geometry.
bool useWhite(ImageDecoding& state, tinygltf::Image* image, int index, const std::string& why) {
  state.warnings.push_back(imageLabel(*image, index) + " could not be decoded (" + why +
                           "); using a white 1x1 image");
  DecodedImage white;
  white.width = 1;
  white.height = 1;
  white.rgba.assign(4, 255);
  describe(image, 1, 1);
  store(state, index, std::move(white));
  return true;
}

bool checkBufferView(const ImageDecoding& state, const tinygltf::Image& image, const std::string& label,
                     std::string* err) {
  if (image.bufferView < 0 || !state.model) return true;
  // tinygltf computes the pointer from the bufferView without checking it against the buffer.
  const tinygltf::BufferView& view = state.model->bufferViews[std::size_t(image.bufferView)];
  const tinygltf::Buffer& buffer = state.model->buffers[std::size_t(view.buffer)];
  if (fitsIn(view.byteOffset, view.byteLength, 1, buffer.data.size())) return true;
  if (err) {
    *err += label + ": bufferView " + std::to_string(image.bufferView) + " (offset " +
            std::to_string(view.byteOffset) + ", length " + std::to_string(view.byteLength) +
            ") does not fit buffer " + std::to_string(view.buffer) + " (" +
            std::to_string(buffer.data.size()) + " bytes)";
  }
  return false;
}

// The bytes decide the format, as browsers' and the reference viewers' decoders do; a declared mimeType
// (the image's own, or its data URI's) that says otherwise is worth a line, once per image.
void noteDeclaredType(ImageDecoding& state, const tinygltf::Image& image, const std::string& label,
                      const ImageHeader& header) {
  const char* actual = header.format == ImageFormat::Png ? "image/png" : "image/jpeg";
  if (image.mimeType.empty() || image.mimeType == actual) return;
  state.warnings.push_back(label + " is declared " + quote(image.mimeType) + " but its bytes are " +
                           (header.format == ImageFormat::Png ? "a PNG" : "a JPEG") + "; decoded as " +
                           (header.format == ImageFormat::Png ? "PNG" : "JPEG"));
}

bool decodeCallback(tinygltf::Image* image, const int imageIndex, std::string* err, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
  auto& state = *static_cast<ImageDecoding*>(user);
  const std::string label = imageLabel(*image, imageIndex);
  if (!checkBufferView(state, *image, label, err)) return false;
  ImageHeader header;
  std::string why;
  if (!readImageHeader(bytes, size > 0 ? std::size_t(size) : 0, &header, &why))
    return useWhite(state, image, imageIndex, why);
  noteDeclaredType(state, *image, label, header);
  const int reduction = reductionFor(header);
  if (header.interlaced && reduction > 1) {
    return useWhite(state, image, imageIndex,
                    "an interlaced " + std::to_string(header.width) + "x" + std::to_string(header.height) +
                        " PNG: interlaced images larger than " + std::to_string(kMaxDecodedSide) +
                        " per side are not decoded");
  }
  try {
    state.pending.push_back(
        {imageIndex, label, header, reduction, std::vector<unsigned char>(bytes, bytes + size)});
  } catch (const std::bad_alloc&) {
    if (err) *err += label + ": out of memory";
    return false;
  }
  state.decodedBytes += decodedBytes(header, reduction);
  describe(image, reducedSide(header.width, reduction), reducedSide(header.height, reduction));
  return true;
}

}  // namespace

std::string imageLabel(const tinygltf::Image& image, int index) {
  std::string label = "image " + std::to_string(index);
  if (!image.name.empty()) label += " " + quote(image.name);
  // A data URI may be megabytes of base64: name it, do not quote it.
  if (image.uri.rfind("data:", 0) == 0)
    label += " (a data URI)";
  else if (!image.uri.empty())
    label += " (" + quote(image.uri) + ")";
  return label;
}

void setImageDecoder(tinygltf::TinyGLTF& loader, ImageDecoding& state) {
  loader.SetImageLoader(decodeCallback, &state);
}

std::string checkTextureBudget(const ImageDecoding& state, std::uint64_t budgetBytes) {
  if (state.decodedBytes <= budgetBytes) return "";
  const PendingImage* largest = &state.pending.front();
  for (const PendingImage& p : state.pending)
    if (decodedBytes(p.header, p.reduction) > decodedBytes(largest->header, largest->reduction)) largest = &p;
  return "the textures need " + std::to_string((state.decodedBytes + kMiB - 1) / kMiB) + " MB decoded (" +
         std::to_string(state.pending.size()) + (state.pending.size() == 1 ? " image" : " images") +
         ", the largest " + largest->label + " at " + std::to_string(largest->header.width) + "x" +
         std::to_string(largest->header.height) + "), over the texture budget of " +
         std::to_string(budgetBytes / kMiB) +
         " MB (raise it with --max-texture-mb or the setting load.textureMB)";
}

void decodePendingImages(ImageDecoding& state, LoadContext& context) {
  for (std::size_t k = 0; k < state.pending.size(); ++k) {
    context.report(LoadStage::Parsing, 0.5 + 0.5 * double(k) / double(state.pending.size()));
    PendingImage& p = state.pending[k];
    DecodedImage decoded;
    std::string why;
    const bool ok = decodeImage(p.encoded.data(), p.encoded.size(), p.header, p.reduction, &decoded, &why);
    p.encoded = {};
    if (!ok) {
      state.warnings.push_back(p.label + " could not be decoded (" + why + "); using a white 1x1 image");
      decoded.width = decoded.height = 1;
      decoded.rgba.assign(4, 255);
    } else if (p.reduction > 1) {
      state.warnings.push_back(p.label + " is " + std::to_string(p.header.width) + "x" +
                               std::to_string(p.header.height) + "; decoded at 1/" +
                               std::to_string(p.reduction) + " size (" + std::to_string(decoded.width) + "x" +
                               std::to_string(decoded.height) + ")");
    }
    store(state, p.index, std::move(decoded));
  }
  state.pending.clear();
}

}  // namespace lightlab::gltf
