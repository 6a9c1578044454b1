#include "gltf_loader.hpp"

#include <stb_image.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>
#include <new>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "error.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// Deeper hierarchies are almost certainly malformed and would make a recursive consumer overflow.
constexpr int kMaxNodeDepth = 64;
constexpr int kMaxImageSide = 16384;
// tinygltf takes sizes as unsigned int; stay well below that and below what a desktop can hold.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 31;
// Nodes with morph weights of their own each get a morphed copy of their mesh; this bounds the copies.
constexpr std::size_t kMaxMorphedVertices = std::size_t(1) << 24;
constexpr std::size_t kMaxMorphedCopies = 4096;
// An accessor without a bufferView is all zeros, so nothing in the file bounds its count.
constexpr std::uint64_t kMaxImplicitBytes = std::uint64_t(1) << 26;
constexpr double kUnitTolerance = 1e-3;

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

/// Joins tinygltf's multi-line messages into one line.
std::string oneLine(const std::string& text) {
  std::string out;
  bool pendingBreak = false;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      pendingBreak = !out.empty();
      continue;
    }
    if (pendingBreak) {
      out += " / ";
      pendingBreak = false;
    }
    out += c;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '\t')) out.pop_back();
  return out;
}

std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

int componentSize(int componentType) {
  switch (componentType) {
    case kByte:
    case kUnsignedByte:
      return 1;
    case kShort:
    case kUnsignedShort:
      return 2;
    case kUnsignedInt:
    case kFloat:
      return 4;
    default:
      return 0;  // includes INT (5124), which glTF 2.0 accessors may not use
  }
}

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// The spec pads each matrix column of 1- and 2-byte components to 4 bytes.
std::uint64_t elementSize(int componentType, int type) {
  const std::uint64_t cs = std::uint64_t(componentSize(componentType));
  if (type == TINYGLTF_TYPE_MAT2 && cs == 1) return 8;
  if (type == TINYGLTF_TYPE_MAT3 && cs == 1) return 12;
  if (type == TINYGLTF_TYPE_MAT3 && cs == 2) return 24;
  return cs * std::uint64_t(componentCount(type));
}

std::string typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "type " + std::to_string(type);
  }
}

std::string componentName(int componentType) {
  switch (componentType) {
    case kByte:
      return "BYTE";
    case kUnsignedByte:
      return "UNSIGNED_BYTE";
    case kShort:
      return "SHORT";
    case kUnsignedShort:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "INT";
    case kUnsignedInt:
      return "UNSIGNED_INT";
    case kFloat:
      return "FLOAT";
    default:
      return "componentType " + std::to_string(componentType);
  }
}

std::string modeName(int mode) {
  static const char* const kNames[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                       "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return mode >= 0 && mode <= 6 ? kNames[mode] : "mode " + std::to_string(mode);
}

// a + b * c <= limit without overflowing 64 bits.
bool fitsIn(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t limit) {
  if (a > limit) return false;
  if (b == 0 || c == 0) return true;
  if (b > (limit - a) / c) return false;
  return a + b * c <= limit;
}

std::uint32_t readUint(const unsigned char* p, int componentType) {
  switch (componentType) {
    case kUnsignedByte:
      return p[0];
    case kUnsignedShort: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

float readComponent(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case kFloat: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case kUnsignedByte:
      return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case kByte: {
      const auto v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case kUnsignedShort: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case kShort: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case kUnsignedInt: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    default:
      return 0.0f;
  }
}

// --- Files and URIs ---------------------------------------------------------------------------------

/// State shared with tinygltf's callbacks; they cannot throw through tinygltf, so they record.
struct CallbackContext {
  std::string baseDir;  // absolute folder of the model, no trailing slash unless it is "/"
  bool allowExternalUris = false;
  std::vector<std::string> refusedUris;  // the reasons, naming each URI
  std::vector<std::string> warnings;
  const tinygltf::Model* model = nullptr;
};

bool readFileBytes(const std::string& path, std::vector<unsigned char>* out, std::string* why) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    *why = "file not found";
    return false;
  }
  if (fs::is_directory(st)) {
    *why = "is a directory, not a file";
    return false;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) {
    *why = "cannot read the file size (" + ec.message() + ")";
    return false;
  }
  if (size > kMaxFileBytes) {
    *why = "file is too large (" + std::to_string(size) + " bytes; the limit is " +
           std::to_string(kMaxFileBytes) + ")";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot open the file for reading";
    return false;
  }
  out->resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
    *why = "read error";
    return false;
  }
  return true;
}

bool fsFileExists(const std::string& path, void*) {
  if (path.empty()) return false;
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// tinygltf hands us JoinPath(baseDir, uri) and then JoinPath(".", uri); we map each candidate to the
// one file we allow, or to "" (which fsFileExists rejects).
std::string fsExpandFilePath(const std::string& joined, void* user) {
  auto* ctx = static_cast<CallbackContext*>(user);
  const std::string prefix = ctx->baseDir.back() == '/' ? ctx->baseDir : ctx->baseDir + "/";
  // The "." candidate would resolve against the working directory, which has nothing to do with the model.
  if (joined.compare(0, prefix.size(), prefix) != 0) return std::string();
  const std::string uri = joined.substr(prefix.size());
  if (uri.empty()) return std::string();
  const fs::path uriPath(uri);
  bool external = uriPath.is_absolute();
  if (!external) {
    const fs::path normal = uriPath.lexically_normal();
    external = !normal.empty() && *normal.begin() == "..";
  }
  if (external && !ctx->allowExternalUris) {
    if (ctx->refusedUris.empty()) {
      ctx->refusedUris.push_back(
          "URI '" + uri + "' " +
          (uriPath.is_absolute() ? "is an absolute path" : "leaves the model's folder") +
          "; external files are refused unless allowExternalUris is set");
    }
    return std::string();
  }
  return uriPath.is_absolute() ? uri : joined;
}

bool fsReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  std::string why;
  try {
    if (readFileBytes(path, out, &why)) return true;
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (err) *err += why;
  return false;
}

bool fsWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the loader never writes files";
  return false;
}

// --- Images -----------------------------------------------------------------------------------------

void makeWhite(tinygltf::Image* image) {
  image->width = 1;
  image->height = 1;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = kUnsignedByte;
  image->image.assign(4, 255);
}

std::string imageLabel(const tinygltf::Image& image, int index) {
  std::string label = "image " + std::to_string(index);
  if (!image.name.empty()) label += " '" + image.name + "'";
  if (!image.uri.empty()) label += " (" + image.uri + ")";
  return label;
}

// Decoding failures become warnings with a white placeholder: a broken texture should not cost the user
// the geometry.
bool decodeImage(tinygltf::Image* image, const int imageIndex, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<CallbackContext*>(user);
  const std::string label = imageLabel(*image, imageIndex);
  if (image->bufferView >= 0 && ctx->model) {
    // tinygltf computes the pointer from the bufferView without checking it against the buffer.
    const tinygltf::BufferView& view = ctx->model->bufferViews[std::size_t(image->bufferView)];
    const tinygltf::Buffer& buffer = ctx->model->buffers[std::size_t(view.buffer)];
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
  try {
    int w = 0, h = 0, comp = 0;
    if (size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
      const char* reason = size <= 0 ? "no data" : stbi_failure_reason();
      ctx->warnings.push_back(label + " could not be decoded (" + std::string(reason ? reason : "unknown") +
                              "); using a white 1x1 image");
      makeWhite(image);
      return true;
    }
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
      ctx->warnings.push_back(label + " is " + std::to_string(w) + "x" + std::to_string(h) + ", outside 1.." +
                              std::to_string(kMaxImageSide) + " per side; using a white 1x1 image");
      makeWhite(image);
      return true;
    }
    unsigned char* pixels = stbi_load_from_memory(bytes, size, &w, &h, &comp, 4);
    if (!pixels) {
      const char* reason = stbi_failure_reason();
      ctx->warnings.push_back(label + " could not be decoded (" + std::string(reason ? reason : "unknown") +
                              "); using a white 1x1 image");
      makeWhite(image);
      return true;
    }
    try {
      image->image.assign(pixels, pixels + std::size_t(w) * std::size_t(h) * 4);
    } catch (...) {
      stbi_image_free(pixels);
      throw;
    }
    stbi_image_free(pixels);
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = kUnsignedByte;
    return true;
  } catch (const std::bad_alloc&) {
    ctx->warnings.push_back(label + " is too large to decode; using a white 1x1 image");
    makeWhite(image);
    return true;
  }
}

// --- GLB container and raw JSON -----------------------------------------------------------------------

std::uint32_t readLe32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

/// Validates the GLB container strictly (tinygltf 2.7 ignores the version and a short declared length)
/// and returns the JSON chunk.
std::string glbJson(const std::string& path, const std::vector<unsigned char>& bytes) {
  const std::uint64_t size = bytes.size();
  if (size < 12) {
    throw Error(path,
                "truncated GLB header: the file has " + std::to_string(size) + " bytes, the header needs 12");
  }
  if (std::memcmp(bytes.data(), "glTF", 4) != 0)
    throw Error(path, "not a GLB file (the magic is not 'glTF')");
  const std::uint32_t version = readLe32(&bytes[4]);
  if (version != 2)
    throw Error(path, "unsupported GLB container version " + std::to_string(version) + " (expected 2)");
  const std::uint32_t length = readLe32(&bytes[8]);
  if (length != size) {
    throw Error(path, "the GLB header declares " + std::to_string(length) + " bytes but the file has " +
                          std::to_string(size));
  }
  if (size < 20) throw Error(path, "the GLB file has no JSON chunk");
  const std::uint32_t jsonLength = readLe32(&bytes[12]);
  const std::uint32_t jsonType = readLe32(&bytes[16]);
  if (jsonType != 0x4E4F534Au) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08x", jsonType);
    throw Error(path, std::string("the first GLB chunk must be JSON, found chunk type ") + hex);
  }
  if (jsonLength == 0) throw Error(path, "the GLB JSON chunk is empty");
  if (20 + std::uint64_t(jsonLength) > size) {
    throw Error(
        path, "the GLB JSON chunk (" + std::to_string(jsonLength) + " bytes) runs past the end of the file");
  }
  std::uint64_t pos = 20 + std::uint64_t(jsonLength);
  while (pos < size) {
    if (pos + 8 > size) throw Error(path, "truncated GLB chunk header at byte " + std::to_string(pos));
    const std::uint32_t chunkLength = readLe32(&bytes[pos]);
    if (pos + 8 + std::uint64_t(chunkLength) > size) {
      throw Error(path, "the GLB chunk at byte " + std::to_string(pos) + " (" + std::to_string(chunkLength) +
                            " bytes) runs past the end of the file");
    }
    pos += 8 + std::uint64_t(chunkLength);
  }
  return std::string(reinterpret_cast<const char*>(&bytes[20]), jsonLength);
}

bool isSupportedRequiredExtension(const std::string& name) {
  // Extensions we can ignore without drawing the geometry wrongly.
  static const std::set<std::string> kIgnorable = {"KHR_lights_punctual", "KHR_texture_transform",
                                                   "KHR_materials_unlit", "KHR_materials_emissive_strength",
                                                   "KHR_mesh_quantization"};
  return kIgnorable.count(name) > 0 || name.rfind("KHR_materials_", 0) == 0;
}

/// Structural checks tinygltf 2.7 skips: BOM, root/collection types, asset version, required extensions.
void checkJson(const std::string& path, std::string text, bool binary) {
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    throw Error(path, "the JSON starts with a UTF-8 byte order mark, which glTF does not allow");
  }
  // GLB writers pad the JSON chunk with spaces, some with NULs.
  while (!text.empty() && (text.back() == '\0' || std::isspace(static_cast<unsigned char>(text.back())))) {
    text.pop_back();
  }
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " tag: the user cannot act on it.
    const std::size_t close = what.find("] ");
    if (what.rfind("[json.exception", 0) == 0 && close != std::string::npos) what = what.substr(close + 2);
    throw Error(path, "invalid JSON: " + oneLine(what));
  }
  if (!root.is_object()) throw Error(path, "the JSON root is not an object");
  const auto asset = root.find("asset");
  if (asset == root.end() || !asset->is_object()) throw Error(path, "the required 'asset' object is missing");
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string()) {
    throw Error(path, "asset.version is missing or not a string");
  }
  const std::string v = version->get<std::string>();
  if (v.substr(0, v.find('.')) != "2") {
    throw Error(path, "unsupported glTF version '" + v + "' (only 2.x is supported)");
  }
  const auto minVersion = asset->find("minVersion");
  if (minVersion != asset->end() && minVersion->is_string()) {
    const std::string mv = minVersion->get<std::string>();
    if (mv != "2.0") throw Error(path, "the file requires glTF " + mv + ", this loader reads 2.0");
  }
  static const char* const kCollections[] = {"accessors", "animations", "buffers", "bufferViews", "cameras",
                                             "images",    "materials",  "meshes",  "nodes",       "samplers",
                                             "scenes",    "skins",      "textures"};
  for (const char* name : kCollections) {
    const auto it = root.find(name);
    if (it == root.end()) continue;
    if (!it->is_array()) throw Error(path, std::string("'") + name + "' must be an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_object()) {
        throw Error(path, std::string(name) + "[" + std::to_string(i) + "] must be an object");
      }
    }
  }
  for (const char* name : {"extensionsUsed", "extensionsRequired"}) {
    const auto it = root.find(name);
    if (it == root.end()) continue;
    if (!it->is_array()) throw Error(path, std::string("'") + name + "' must be an array of strings");
    for (const auto& e : *it) {
      if (!e.is_string()) throw Error(path, std::string("'") + name + "' must be an array of strings");
    }
  }
  // tinygltf reports this as "File not found :" with an empty name.
  const auto buffers = root.find("buffers");
  if (buffers != root.end()) {
    for (std::size_t b = 0; b < buffers->size(); ++b) {
      if (!(*buffers)[b].contains("uri") && !(binary && b == 0)) {
        throw Error(path,
                    "buffer " + std::to_string(b) + " has no uri" +
                        (binary ? " (only buffer 0 of a .glb may omit it)" : " (only a .glb may omit it)"));
      }
    }
  }
  // Valid glTF, but tinygltf 2.7 rejects it with a cryptic "accessor[N] invalid bufferView".
  const auto meshes = root.find("meshes");
  const auto accessors = root.find("accessors");
  if (meshes != root.end() && accessors != root.end()) {
    for (std::size_t m = 0; m < meshes->size(); ++m) {
      const auto prims = (*meshes)[m].find("primitives");
      if (prims == (*meshes)[m].end() || !prims->is_array()) continue;
      for (std::size_t p = 0; p < prims->size(); ++p) {
        const auto& prim = (*prims)[p];
        if (!prim.is_object()) continue;
        const auto indices = prim.find("indices");
        if (indices == prim.end() || !indices->is_number_unsigned() || *indices >= accessors->size())
          continue;
        const std::size_t a = indices->get<std::size_t>();
        const nlohmann::json& acc = (*accessors)[a];
        const auto ct = acc.find("componentType");
        if (ct != acc.end() && ct->is_number_integer() && *ct != kUnsignedByte && *ct != kUnsignedShort &&
            *ct != kUnsignedInt) {
          throw Error(path, "accessor " + std::to_string(a) + " (indices of mesh " + std::to_string(m) +
                                " primitive " + std::to_string(p) + ") is " + componentName(ct->get<int>()) +
                                "; indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        }
        if (!acc.contains("bufferView")) {
          throw Error(path, "accessor " + std::to_string(a) + " (indices of mesh " + std::to_string(m) +
                                " primitive " + std::to_string(p) +
                                ") has no bufferView; all-zero indices are valid glTF but tinygltf 2.7 "
                                "cannot load them");
        }
      }
    }
  }
  const auto required = root.find("extensionsRequired");
  if (required != root.end()) {
    for (const auto& e : *required) {
      const std::string ext = e.get<std::string>();
      if (!isSupportedRequiredExtension(ext)) throw Error(path, "requires the unsupported extension " + ext);
    }
  }
}

// --- Model validation and conversion -----------------------------------------------------------------

class Converter {
 public:
  Converter(const std::string& path, const tinygltf::Model& model, Scene& scene)
      : m_path(path), m_model(model), m_scene(scene) {}

  void run() {
    collectAccessorUses();
    checkBufferViews();
    checkAccessors();
    checkMeshes();
    checkNodes();
    checkScenes();
    checkOtherReferences();
    checkAccessorFloats();
    convertImages();
    convertMaterials();
    convertMeshes();
    buildInstances();
    dropUnusedMeshes();
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const { throw Error(m_path, reason); }
  void warn(const std::string& text) { m_scene.warnings.push_back(text); }

  std::string accessorLabel(std::size_t i) const {
    std::string label = "accessor " + std::to_string(i);
    if (i < m_use.size() && !m_use[i].empty()) label += " (" + m_use[i] + ")";
    return label;
  }

  // Every int reference: -1 means absent only where the spec allows absence.
  void checkIndex(int index, std::size_t count, const std::string& what, bool optional) const {
    if (optional && index == -1) return;
    if (index < 0 || std::size_t(index) >= count) {
      fail(what + " refers to " + std::to_string(index) + ", which does not exist (there are " +
           std::to_string(count) + ")");
    }
  }

  void noteUse(int accessor, const std::string& use, bool asNormal) {
    if (accessor < 0 || std::size_t(accessor) >= m_model.accessors.size()) return;
    const auto i = std::size_t(accessor);
    if (m_use[i].empty()) m_use[i] = use;
    (asNormal ? m_usedAsNormal : m_usedOtherwise)[i] = true;
  }

  void collectAccessorUses() {
    const std::size_t n = m_model.accessors.size();
    m_use.assign(n, std::string());
    m_usedAsNormal.assign(n, false);
    m_usedOtherwise.assign(n, false);
    for (std::size_t m = 0; m < m_model.meshes.size(); ++m) {
      const auto& prims = m_model.meshes[m].primitives;
      for (std::size_t p = 0; p < prims.size(); ++p) {
        const std::string where = "of mesh " + std::to_string(m) + " primitive " + std::to_string(p);
        for (const auto& [name, acc] : prims[p].attributes)
          noteUse(acc, name + " " + where, name == "NORMAL");
        noteUse(prims[p].indices, "indices " + where, false);
        for (std::size_t t = 0; t < prims[p].targets.size(); ++t) {
          for (const auto& [name, acc] : prims[p].targets[t]) {
            noteUse(acc, name + " of morph target " + std::to_string(t) + " " + where, name == "NORMAL");
          }
        }
      }
    }
  }

  void checkBufferViews() {
    for (std::size_t i = 0; i < m_model.bufferViews.size(); ++i) {
      const auto& view = m_model.bufferViews[i];
      const std::string label = "bufferView " + std::to_string(i);
      checkIndex(view.buffer, m_model.buffers.size(), label + " buffer", false);
      const std::size_t bufferSize = m_model.buffers[std::size_t(view.buffer)].data.size();
      if (view.byteLength == 0) fail(label + " has byteLength 0");
      if (!fitsIn(view.byteOffset, view.byteLength, 1, bufferSize)) {
        fail(label + " (offset " + std::to_string(view.byteOffset) + ", length " +
             std::to_string(view.byteLength) + ") does not fit buffer " + std::to_string(view.buffer) + " (" +
             std::to_string(bufferSize) + " bytes)");
      }
      if (view.byteStride != 0) {
        if (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0) {
          fail(label + " byteStride " + std::to_string(view.byteStride) +
               " must be a multiple of 4 in 4..252");
        }
        if (view.byteStride > view.byteLength) {
          fail(label + " byteStride " + std::to_string(view.byteStride) + " is greater than its byteLength " +
               std::to_string(view.byteLength));
        }
        if (view.target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER) {
          fail(label + " holds indices (ELEMENT_ARRAY_BUFFER) but has byteStride " +
               std::to_string(view.byteStride) + "; index views must be tightly packed");
        }
      }
    }
  }

  void checkAccessors() {
    for (std::size_t i = 0; i < m_model.accessors.size(); ++i) {
      const auto& acc = m_model.accessors[i];
      const std::string label = accessorLabel(i);
      const int cs = componentSize(acc.componentType);
      if (cs == 0) fail(label + " has invalid componentType " + componentName(acc.componentType));
      if (componentCount(acc.type) == 0) fail(label + " has invalid type " + std::to_string(acc.type));
      if (acc.count == 0) fail(label + " has count 0");
      if (acc.normalized && (acc.componentType == kFloat || acc.componentType == kUnsignedInt)) {
        fail(label + " is normalized, which " + componentName(acc.componentType) + " cannot be");
      }
      const std::uint64_t elem = elementSize(acc.componentType, acc.type);
      if (acc.byteOffset % std::size_t(cs) != 0) {
        fail(label + " byteOffset " + std::to_string(acc.byteOffset) +
             " is not a multiple of its component size " + std::to_string(cs));
      }
      if (acc.bufferView == -1) {
        if (!fitsIn(0, acc.count, elem, kMaxImplicitBytes)) {
          fail(label + " has no bufferView and declares " + std::to_string(acc.count) + " elements of " +
               std::to_string(elem) + " bytes (the limit for implicit zeros is " +
               std::to_string(kMaxImplicitBytes) + " bytes)");
        }
      } else {
        checkIndex(acc.bufferView, m_model.bufferViews.size(), label + " bufferView", false);
        const auto& view = m_model.bufferViews[std::size_t(acc.bufferView)];
        const std::uint64_t stride = view.byteStride ? view.byteStride : elem;
        if (stride < elem) {
          fail(label + " element is " + std::to_string(elem) + " bytes but bufferView " +
               std::to_string(acc.bufferView) + " has byteStride " + std::to_string(stride));
        }
        if (stride % std::uint64_t(cs) != 0 || (view.byteOffset + acc.byteOffset) % std::size_t(cs) != 0) {
          fail(label + " is not aligned to its " + std::to_string(cs) + "-byte components in bufferView " +
               std::to_string(acc.bufferView));
        }
        if (!fitsIn(acc.byteOffset + elem, acc.count - 1, stride, view.byteLength)) {
          // Report the need only when it is representable; a huge count just "does not fit".
          std::string need = "more than 2^64";
          if (fitsIn(acc.byteOffset + elem, acc.count - 1, stride,
                     std::numeric_limits<std::uint64_t>::max())) {
            need = std::to_string(acc.byteOffset + elem + (acc.count - 1) * stride);
          }
          fail(label + " needs " + need + " bytes (offset " + std::to_string(acc.byteOffset) + ", " +
               std::to_string(acc.count) + " elements, stride " + std::to_string(stride) +
               ") but bufferView " + std::to_string(acc.bufferView) + " holds " +
               std::to_string(view.byteLength));
        }
      }
      if (acc.sparse.isSparse) checkSparse(i);
    }
  }

  void checkSparse(std::size_t i) {
    const auto& acc = m_model.accessors[i];
    const auto& sparse = acc.sparse;
    const std::string label = accessorLabel(i) + " sparse";
    if (sparse.count < 1 || std::uint64_t(sparse.count) > acc.count) {
      fail(label + " count " + std::to_string(sparse.count) + " must be in 1.." + std::to_string(acc.count));
    }
    const auto count = std::uint64_t(sparse.count);
    checkIndex(sparse.indices.bufferView, m_model.bufferViews.size(), label + " indices bufferView", false);
    checkIndex(sparse.values.bufferView, m_model.bufferViews.size(), label + " values bufferView", false);
    const int ict = sparse.indices.componentType;
    if (ict != kUnsignedByte && ict != kUnsignedShort && ict != kUnsignedInt) {
      fail(label + " indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not " +
           componentName(ict));
    }
    struct Part {
      const char* name;
      int view;
      int offset;
      std::uint64_t elem;
    };
    const Part parts[] = {
        {"indices", sparse.indices.bufferView, sparse.indices.byteOffset, std::uint64_t(componentSize(ict))},
        {"values", sparse.values.bufferView, sparse.values.byteOffset,
         elementSize(acc.componentType, acc.type)}};
    for (const Part& part : parts) {
      const auto& view = m_model.bufferViews[std::size_t(part.view)];
      if (part.offset < 0) fail(label + " " + part.name + " byteOffset is negative");
      if (view.byteStride != 0) {
        fail(label + " " + part.name + " bufferView " + std::to_string(part.view) +
             " must not have a byteStride");
      }
      if (!fitsIn(std::uint64_t(part.offset), count, part.elem, view.byteLength)) {
        fail(label + " " + part.name + " need " +
             std::to_string(std::uint64_t(part.offset) + count * part.elem) + " bytes but bufferView " +
             std::to_string(part.view) + " holds " + std::to_string(view.byteLength));
      }
    }
  }

  const unsigned char* viewData(int viewIndex) const {
    const auto& view = m_model.bufferViews[std::size_t(viewIndex)];
    return m_model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset;
  }

  /// The sparse indices of accessor i, checked to be strictly increasing and in range.
  std::vector<std::uint32_t> sparseIndices(std::size_t i) const {
    const auto& acc = m_model.accessors[i];
    const auto& sp = acc.sparse;
    const int ct = sp.indices.componentType;
    const unsigned char* base = viewData(sp.indices.bufferView) + sp.indices.byteOffset;
    std::vector<std::uint32_t> out(std::size_t(sp.count));
    for (std::size_t k = 0; k < out.size(); ++k) {
      out[k] = readUint(base + k * std::size_t(componentSize(ct)), ct);
      if (out[k] >= acc.count) {
        fail(accessorLabel(i) + " sparse index " + std::to_string(out[k]) + " is not below its count " +
             std::to_string(acc.count));
      }
      if (k > 0 && out[k] <= out[k - 1])
        fail(accessorLabel(i) + " sparse indices are not strictly increasing");
    }
    return out;
  }

  /// Accessor i as floats, count * components, sparse substitution applied. Only for non-matrix types
  /// and float matrices (which have no column padding).
  std::vector<float> readFloats(std::size_t i) const {
    const auto& acc = m_model.accessors[i];
    std::vector<float> out(acc.count * std::size_t(componentCount(acc.type)));
    readFloatsInto(i, out.data());
    return out;
  }

  // Reads accessor i as floats into out[count * components] (zeros where it has no bufferView), so
  // the converter can fill a Mesh's vectors without an intermediate copy.
  void readFloatsInto(std::size_t i, float* out) const {
    const auto& acc = m_model.accessors[i];
    const int nc = componentCount(acc.type);
    const std::size_t cs = std::size_t(componentSize(acc.componentType));
    if (acc.bufferView < 0) std::fill(out, out + acc.count * std::size_t(nc), 0.0f);
    if (acc.bufferView >= 0) {
      const auto& view = m_model.bufferViews[std::size_t(acc.bufferView)];
      const std::size_t stride =
          view.byteStride ? view.byteStride : std::size_t(elementSize(acc.componentType, acc.type));
      const unsigned char* base = viewData(acc.bufferView) + acc.byteOffset;
      if (acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        // Plain floats (every POSITION and NORMAL): copied as bytes, the bulk of a large model's load.
        const std::size_t bytes = std::size_t(nc) * sizeof(float);
        if (stride == bytes) {
          std::memcpy(out, base, acc.count * bytes);
        } else {
          for (std::size_t e = 0; e < acc.count; ++e)
            std::memcpy(&out[e * std::size_t(nc)], base + e * stride, bytes);
        }
      } else {
        for (std::size_t e = 0; e < acc.count; ++e) {
          for (int c = 0; c < nc; ++c) {
            out[e * std::size_t(nc) + std::size_t(c)] =
                readComponent(base + e * stride + std::size_t(c) * cs, acc.componentType, acc.normalized);
          }
        }
      }
    }
    if (acc.sparse.isSparse) {
      const std::vector<std::uint32_t> idx = sparseIndices(i);
      const unsigned char* values = viewData(acc.sparse.values.bufferView) + acc.sparse.values.byteOffset;
      const std::size_t elem = std::size_t(elementSize(acc.componentType, acc.type));
      for (std::size_t k = 0; k < idx.size(); ++k) {
        for (int c = 0; c < nc; ++c) {
          out[idx[k] * std::size_t(nc) + std::size_t(c)] =
              readComponent(values + k * elem + std::size_t(c) * cs, acc.componentType, acc.normalized);
        }
      }
    }
  }

  std::vector<std::uint32_t> readIndexValues(std::size_t i) const {
    const auto& acc = m_model.accessors[i];
    const std::size_t cs = std::size_t(componentSize(acc.componentType));
    std::vector<std::uint32_t> out(acc.count, 0);
    if (acc.bufferView >= 0) {
      const unsigned char* base = viewData(acc.bufferView) + acc.byteOffset;
      if (acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)  // index views have no byteStride
        std::memcpy(out.data(), base, acc.count * sizeof(std::uint32_t));
      else
        for (std::size_t e = 0; e < acc.count; ++e) out[e] = readUint(base + e * cs, acc.componentType);
    }
    if (acc.sparse.isSparse) {
      const std::vector<std::uint32_t> idx = sparseIndices(i);
      const unsigned char* values = viewData(acc.sparse.values.bufferView) + acc.sparse.values.byteOffset;
      for (std::size_t k = 0; k < idx.size(); ++k) out[idx[k]] = readUint(values + k * cs, acc.componentType);
    }
    return out;
  }

  void checkAttributeFormat(const std::string& name, std::size_t accIndex, const std::string& where) const {
    const auto& acc = m_model.accessors[accIndex];
    const int ct = acc.componentType;
    const int t = acc.type;
    const bool quantized = std::find(m_model.extensionsUsed.begin(), m_model.extensionsUsed.end(),
                                     "KHR_mesh_quantization") != m_model.extensionsUsed.end();
    const bool floatOrUnorm =
        ct == kFloat || (acc.normalized && (ct == kUnsignedByte || ct == kUnsignedShort));
    const bool snorm = acc.normalized && (ct == kByte || ct == kShort);
    bool ok = true;
    std::string expected;
    if (name == "POSITION") {
      ok = t == TINYGLTF_TYPE_VEC3 && ct == kFloat;
      expected = "VEC3 FLOAT";
    } else if (name == "NORMAL") {
      ok = t == TINYGLTF_TYPE_VEC3 && (ct == kFloat || (quantized && snorm));
      expected = "VEC3 FLOAT";
    } else if (name == "TANGENT") {
      ok = t == TINYGLTF_TYPE_VEC4 && (ct == kFloat || (quantized && snorm));
      expected = "VEC4 FLOAT";
    } else if (name.rfind("TEXCOORD_", 0) == 0) {
      ok = t == TINYGLTF_TYPE_VEC2 && (floatOrUnorm || (quantized && snorm));
      expected = "VEC2 FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
    } else if (name.rfind("COLOR_", 0) == 0) {
      ok = (t == TINYGLTF_TYPE_VEC3 || t == TINYGLTF_TYPE_VEC4) && floatOrUnorm;
      expected = "VEC3/VEC4 FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
    } else if (name.rfind("JOINTS_", 0) == 0) {
      ok = t == TINYGLTF_TYPE_VEC4 && !acc.normalized && (ct == kUnsignedByte || ct == kUnsignedShort);
      expected = "VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT";
    } else if (name.rfind("WEIGHTS_", 0) == 0) {
      ok = t == TINYGLTF_TYPE_VEC4 && floatOrUnorm;
      expected = "VEC4 FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
    }
    if (!ok) {
      fail("accessor " + std::to_string(accIndex) + " (" + name + " " + where + ") is " + typeName(t) + " " +
           (acc.normalized ? "normalized " : "") + componentName(ct) + ", must be " + expected);
    }
  }

  void checkMeshes() {
    for (std::size_t m = 0; m < m_model.meshes.size(); ++m) {
      const auto& mesh = m_model.meshes[m];
      if (mesh.primitives.empty()) fail("mesh " + std::to_string(m) + " has no primitives");
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const auto& prim = mesh.primitives[p];
        const std::string where = "of mesh " + std::to_string(m) + " primitive " + std::to_string(p);
        if (prim.attributes.empty())
          fail("primitive " + std::to_string(p) + " of mesh " + std::to_string(m) + " has no attributes");
        if (prim.mode < 0 || prim.mode > 6)
          fail("mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " has invalid " +
               modeName(prim.mode));
        checkIndex(prim.material, m_model.materials.size(),
                   "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " material", true);
        std::string firstName;
        std::size_t firstCount = 0;
        const auto pos = prim.attributes.find("POSITION");
        if (pos != prim.attributes.end()) {
          checkIndex(pos->second, m_model.accessors.size(), "POSITION " + where, false);
          firstName = "POSITION";
          firstCount = m_model.accessors[std::size_t(pos->second)].count;
        }
        for (const auto& [name, accIndex] : prim.attributes) {
          checkIndex(accIndex, m_model.accessors.size(), name + " " + where, false);
          checkAttributeFormat(name, std::size_t(accIndex), where);
          const std::size_t count = m_model.accessors[std::size_t(accIndex)].count;
          if (firstName.empty()) {
            firstName = name;
            firstCount = count;
          } else if (count != firstCount) {
            fail("mesh " + std::to_string(m) + " primitive " + std::to_string(p) + ": " + name +
                 " (accessor " + std::to_string(accIndex) + ") has " + std::to_string(count) +
                 " elements but " + firstName + " has " + std::to_string(firstCount) +
                 "; all attributes of a primitive must have the same count");
          }
          if (name == "TANGENT") checkTangentSigns(std::size_t(accIndex), where);
        }
        if (prim.indices != -1) {
          checkIndex(prim.indices, m_model.accessors.size(), "indices " + where, false);
          const auto& acc = m_model.accessors[std::size_t(prim.indices)];
          if (acc.type != TINYGLTF_TYPE_SCALAR || acc.normalized ||
              (acc.componentType != kUnsignedByte && acc.componentType != kUnsignedShort &&
               acc.componentType != kUnsignedInt)) {
            fail(accessorLabel(std::size_t(prim.indices)) + " is " + typeName(acc.type) + " " +
                 componentName(acc.componentType) +
                 "; indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
          }
          if (acc.bufferView >= 0 && m_model.bufferViews[std::size_t(acc.bufferView)].byteStride != 0) {
            fail(accessorLabel(std::size_t(prim.indices)) + ": bufferView " + std::to_string(acc.bufferView) +
                 " has a byteStride, which index data must not have");
          }
          checkIndexValues(std::size_t(prim.indices), firstCount, where);
        }
        if (!mesh.weights.empty() && mesh.weights.size() != prim.targets.size()) {
          fail("mesh " + std::to_string(m) + " has " + std::to_string(mesh.weights.size()) +
               " weights but primitive " + std::to_string(p) + " has " + std::to_string(prim.targets.size()) +
               " morph targets");
        }
        for (std::size_t t = 0; t < prim.targets.size(); ++t) {
          for (const auto& [name, accIndex] : prim.targets[t]) {
            const std::string what = name + " of morph target " + std::to_string(t) + " " + where;
            checkIndex(accIndex, m_model.accessors.size(), what, false);
            const auto& acc = m_model.accessors[std::size_t(accIndex)];
            if ((name == "POSITION" || name == "NORMAL" || name == "TANGENT") &&
                (acc.type != TINYGLTF_TYPE_VEC3 || acc.componentType != kFloat)) {
              fail(accessorLabel(std::size_t(accIndex)) + " is " + typeName(acc.type) + " " +
                   componentName(acc.componentType) + ", must be VEC3 FLOAT");
            }
            if (acc.count != firstCount) {
              fail(accessorLabel(std::size_t(accIndex)) + " has " + std::to_string(acc.count) +
                   " elements but the primitive has " + std::to_string(firstCount) + " vertices");
            }
          }
        }
      }
    }
  }

  void checkTangentSigns(std::size_t accIndex, const std::string& where) const {
    if (m_model.accessors[accIndex].componentType != kFloat) return;
    const std::vector<float> t = readFloats(accIndex);
    for (std::size_t e = 0; e * 4 < t.size(); ++e) {
      const float w = t[e * 4 + 3];
      if (w != 1.0f && w != -1.0f) {
        fail("TANGENT " + where + " (accessor " + std::to_string(accIndex) + ") element " +
             std::to_string(e) + " has w = " + formatNumber(w) + "; it must be +1 or -1");
      }
    }
  }

  void checkIndexValues(std::size_t accIndex, std::size_t vertexCount, const std::string& where) const {
    const auto& acc = m_model.accessors[accIndex];
    const std::uint32_t restart = acc.componentType == kUnsignedByte    ? 0xFFu
                                  : acc.componentType == kUnsignedShort ? 0xFFFFu
                                                                        : 0xFFFFFFFFu;
    std::vector<std::uint32_t> indices = readIndexValues(accIndex);
    for (std::size_t k = 0; k < indices.size(); ++k) {
      if (indices[k] == restart) {
        fail("indices " + where + " (accessor " + std::to_string(accIndex) + ") element " +
             std::to_string(k) + " is the primitive restart value " + std::to_string(restart) +
             ", which glTF does not allow");
      }
      if (indices[k] >= vertexCount) {
        fail("indices " + where + " (accessor " + std::to_string(accIndex) + ") element " +
             std::to_string(k) + " is " + std::to_string(indices[k]) + " but there are only " +
             std::to_string(vertexCount) + " vertices");
      }
    }
    m_checkedIndices[accIndex] = std::move(indices);
  }

  void checkNumbers(const std::vector<double>& values, std::size_t expected, const std::string& what) const {
    if (!values.empty() && values.size() != expected) {
      fail(what + " has " + std::to_string(values.size()) + " numbers, needs " + std::to_string(expected));
    }
    for (double v : values) {
      if (!std::isfinite(v)) fail(what + " contains a non-finite value");
    }
  }

  void checkNodes() {
    const std::size_t n = m_model.nodes.size();
    m_parent.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& node = m_model.nodes[i];
      const std::string label = "node " + std::to_string(i);
      checkIndex(node.mesh, m_model.meshes.size(), label + " mesh", true);
      checkIndex(node.skin, m_model.skins.size(), label + " skin", true);
      checkIndex(node.camera, m_model.cameras.size(), label + " camera", true);
      checkNumbers(node.matrix, 16, label + " matrix");
      checkNumbers(node.translation, 3, label + " translation");
      checkNumbers(node.rotation, 4, label + " rotation");
      checkNumbers(node.scale, 3, label + " scale");
      if (!node.weights.empty()) {
        if (node.mesh < 0) fail(label + " has morph weights but no mesh");
        const auto& prims = m_model.meshes[std::size_t(node.mesh)].primitives;
        for (std::size_t p = 0; p < prims.size(); ++p) {
          if (prims[p].targets.size() != node.weights.size()) {
            fail(label + " has " + std::to_string(node.weights.size()) + " morph weights but mesh " +
                 std::to_string(node.mesh) + " primitive " + std::to_string(p) + " has " +
                 std::to_string(prims[p].targets.size()) + " morph targets");
          }
        }
        checkNumbers(node.weights, node.weights.size(), label + " morph weights");
      }
      for (int child : node.children) {
        checkIndex(child, n, label + " child", false);
        if (std::size_t(child) == i) fail(label + " lists itself as a child (node loop)");
        int& parent = m_parent[std::size_t(child)];
        if (parent != -1) {
          fail("node " + std::to_string(child) + " has two parents (nodes " + std::to_string(parent) +
               " and " + std::to_string(i) + ")");
        }
        parent = int(i);
      }
      const auto light = node.extensions.find("KHR_lights_punctual");
      if (light != node.extensions.end()) {
        const tinygltf::Value& v = light->second;
        if (!v.IsObject() || !v.Has("light") || !v.Get("light").IsNumber()) {
          fail(label + " KHR_lights_punctual has no light index");
        }
        checkIndex(v.Get("light").GetNumberAsInt(), m_model.lights.size(),
                   label + " KHR_lights_punctual light", false);
      }
    }
    // With at most one parent each, a node not reachable from a root hangs off a cycle.
    std::vector<bool> reached(n, false);
    std::vector<std::pair<int, int>> stack;
    for (std::size_t i = 0; i < n; ++i) {
      if (m_parent[i] == -1) stack.emplace_back(int(i), 1);
    }
    while (!stack.empty()) {
      const auto [node, depth] = stack.back();
      stack.pop_back();
      reached[std::size_t(node)] = true;
      if (depth > kMaxNodeDepth) {
        fail("node " + std::to_string(node) + " is nested deeper than " + std::to_string(kMaxNodeDepth) +
             " levels");
      }
      for (int child : m_model.nodes[std::size_t(node)].children) stack.emplace_back(child, depth + 1);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!reached[i])
        fail("node " + std::to_string(i) + " is part of a node loop (its ancestors form a cycle)");
    }
  }

  void checkScenes() {
    const int def = m_model.defaultScene;
    if (def != -1 && (def < 0 || std::size_t(def) >= m_model.scenes.size())) {
      fail("the default scene " + std::to_string(def) + " does not exist (there are " +
           std::to_string(m_model.scenes.size()) + " scenes)");
    }
    for (std::size_t s = 0; s < m_model.scenes.size(); ++s) {
      std::set<int> seen;
      for (int node : m_model.scenes[s].nodes) {
        const std::string label = "scene " + std::to_string(s) + " node";
        checkIndex(node, m_model.nodes.size(), label, false);
        if (m_parent[std::size_t(node)] != -1) {
          fail("scene " + std::to_string(s) + " lists node " + std::to_string(node) +
               ", which is a child of node " + std::to_string(m_parent[std::size_t(node)]) +
               " (scene nodes must be roots)");
        }
        if (!seen.insert(node).second)
          fail("scene " + std::to_string(s) + " lists node " + std::to_string(node) + " twice");
      }
    }
  }

  void checkOtherReferences() {
    const auto texInfo = [&](int index, const std::string& what) {
      checkIndex(index, m_model.textures.size(), what, true);
    };
    for (std::size_t i = 0; i < m_model.materials.size(); ++i) {
      const auto& mat = m_model.materials[i];
      const std::string label = "material " + std::to_string(i);
      checkNumbers(mat.pbrMetallicRoughness.baseColorFactor, 4, label + " baseColorFactor");
      texInfo(mat.pbrMetallicRoughness.baseColorTexture.index, label + " baseColorTexture");
      texInfo(mat.pbrMetallicRoughness.metallicRoughnessTexture.index, label + " metallicRoughnessTexture");
      texInfo(mat.normalTexture.index, label + " normalTexture");
      texInfo(mat.occlusionTexture.index, label + " occlusionTexture");
      texInfo(mat.emissiveTexture.index, label + " emissiveTexture");
    }
    for (std::size_t i = 0; i < m_model.textures.size(); ++i) {
      const std::string label = "texture " + std::to_string(i);
      checkIndex(m_model.textures[i].source, m_model.images.size(), label + " source", true);
      checkIndex(m_model.textures[i].sampler, m_model.samplers.size(), label + " sampler", true);
    }
    for (std::size_t i = 0; i < m_model.skins.size(); ++i) {
      const auto& skin = m_model.skins[i];
      const std::string label = "skin " + std::to_string(i);
      checkIndex(skin.inverseBindMatrices, m_model.accessors.size(), label + " inverseBindMatrices", true);
      checkIndex(skin.skeleton, m_model.nodes.size(), label + " skeleton", true);
      for (int joint : skin.joints) checkIndex(joint, m_model.nodes.size(), label + " joint", false);
    }
    for (std::size_t a = 0; a < m_model.animations.size(); ++a) {
      const auto& anim = m_model.animations[a];
      const std::string label = "animation " + std::to_string(a);
      for (const auto& sampler : anim.samplers) {
        checkIndex(sampler.input, m_model.accessors.size(), label + " sampler input", false);
        checkIndex(sampler.output, m_model.accessors.size(), label + " sampler output", false);
      }
      for (const auto& channel : anim.channels) {
        checkIndex(channel.sampler, anim.samplers.size(), label + " channel sampler", false);
        checkIndex(channel.target_node, m_model.nodes.size(), label + " channel target node", true);
      }
    }
  }

  // NaN/Inf anywhere poisons bounds, normals or animation; NORMALs alone are kept with a warning
  // because the normals module can recompute them.
  void checkAccessorFloats() {
    for (std::size_t i = 0; i < m_model.accessors.size(); ++i) {
      const auto& acc = m_model.accessors[i];
      if (acc.componentType != kFloat || (acc.bufferView == -1 && !acc.sparse.isSparse)) continue;
      if (m_usedAsNormal[i] && !m_usedOtherwise[i]) continue;
      const int nc = componentCount(acc.type);
      const auto reject = [&](std::size_t element, float value) {
        fail(accessorLabel(i) + " element " + std::to_string(element) + " contains " + formatNumber(value) +
             " (glTF floats must be finite)");
      };
      if (!acc.sparse.isSparse) {  // scanned in place: no copy of what may be most of the file
        const auto& view = m_model.bufferViews[std::size_t(acc.bufferView)];
        const std::size_t bytes = std::size_t(nc) * sizeof(float);
        const std::size_t stride = view.byteStride ? view.byteStride : bytes;
        const unsigned char* base = viewData(acc.bufferView) + acc.byteOffset;
        for (std::size_t e = 0; e < acc.count; ++e) {
          float v[16];  // up to MAT4
          std::memcpy(v, base + e * stride, bytes);
          for (int c = 0; c < nc; ++c)
            if (!std::isfinite(v[c])) reject(e, v[c]);
        }
        continue;
      }
      const std::vector<float> values = readFloats(i);
      for (std::size_t k = 0; k < values.size(); ++k)
        if (!std::isfinite(values[k])) reject(k / std::size_t(nc), values[k]);
    }
  }

  void convertImages() {
    for (std::size_t i = 0; i < m_model.images.size(); ++i) {
      const auto& src = m_model.images[i];
      Image img;
      img.name = !src.name.empty() ? src.name : !src.uri.empty() ? src.uri : "image " + std::to_string(i);
      img.srgb = true;
      const bool decoded = src.width > 0 && src.height > 0 && src.component == 4 && src.bits == 8 &&
                           src.image.size() == std::size_t(src.width) * std::size_t(src.height) * 4;
      if (decoded) {
        img.width = src.width;
        img.height = src.height;
        img.rgba = src.image;
      } else {
        warn(imageLabel(src, int(i)) + " could not be loaded; using a white 1x1 image");
        img.width = 1;
        img.height = 1;
        img.rgba.assign(4, 255);
      }
      m_scene.images.push_back(std::move(img));
    }
  }

  void convertMaterials() {
    for (std::size_t i = 0; i < m_model.materials.size(); ++i) {
      const auto& src = m_model.materials[i];
      Material mat;
      const auto& f = src.pbrMetallicRoughness.baseColorFactor;
      if (f.size() == 4) mat.baseColorFactor = glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3]));
      mat.doubleSided = src.doubleSided;
      const auto& info = src.pbrMetallicRoughness.baseColorTexture;
      if (info.index >= 0) {
        const int source = m_model.textures[std::size_t(info.index)].source;
        if (source < 0) {
          warn("material " + std::to_string(i) + ": texture " + std::to_string(info.index) +
               " has no image this loader can read; drawn without it");
        } else {
          mat.baseColorTexture = source;
          if (info.texCoord != 0) {
            warn("material " + std::to_string(i) + " base colour texture uses TEXCOORD_" +
                 std::to_string(info.texCoord) + "; only TEXCOORD_0 is loaded");
          }
        }
      }
      m_scene.materials.push_back(mat);
    }
  }

  void convertMeshes() {
    m_firstMesh.assign(m_model.meshes.size(), {});
    for (std::size_t m = 0; m < m_model.meshes.size(); ++m)
      m_firstMesh[m] = convertMesh(m, m_model.meshes[m].weights, true);
  }

  // Converts glTF mesh `m` with its morph targets at `weights` (missing ones count as 0) and returns the
  // indices of the LightLab meshes made, one per drawn primitive.
  std::vector<int> convertMesh(std::size_t m, const std::vector<double>& weights, bool warnSkipped) {
    const auto& mesh = m_model.meshes[m];
    std::vector<int> made;
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const auto& prim = mesh.primitives[p];
      const std::string where = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        if (warnSkipped) warn(where + ": " + modeName(prim.mode) + " skipped (only triangles are drawn)");
        continue;
      }
      if (prim.attributes.find("POSITION") == prim.attributes.end()) {
        if (warnSkipped) warn(where + " has no POSITION; skipped");
        continue;
      }
      Mesh out = convertPrimitive(prim, weights, where);
      out.name = mesh.name.empty() ? where
                                   : mesh.name + (mesh.primitives.size() > 1 ? "#" + std::to_string(p) : "");
      made.push_back(int(m_scene.meshes.size()));
      m_scene.meshes.push_back(std::move(out));
    }
    return made;
  }

  // The LightLab meshes of glTF mesh `m` as node `node` shows them: the node's own morph weights, when
  // it has some that differ from the mesh's, make a morphed copy (shared by nodes with the same weights).
  const std::vector<int>& meshesForNode(const tinygltf::Node& node) {
    const auto m = std::size_t(node.mesh);
    const std::vector<double>& defaults = m_model.meshes[m].weights;
    bool same = true;
    for (std::size_t t = 0; t < node.weights.size(); ++t)
      same = same && node.weights[t] == (t < defaults.size() ? defaults[t] : 0.0);
    if (same) return m_firstMesh[m];
    auto& variants = m_weightedMeshes[m];
    const auto known = variants.find(node.weights);
    if (known != variants.end()) return known->second;
    // Each distinct set of weights costs a copy of the mesh; a file of many nodes must not multiply it
    // without bound.
    for (int made : m_firstMesh[m]) m_morphedVertices += m_scene.meshes[std::size_t(made)].positions.size();
    if (++m_morphedCopies > kMaxMorphedCopies || m_morphedVertices > kMaxMorphedVertices) {
      fail("the nodes' own morph weights need more than " + std::to_string(kMaxMorphedCopies) +
           " morphed copies or " + std::to_string(kMaxMorphedVertices) +
           " morphed vertices in all (one copy of the mesh per distinct set of weights)");
    }
    // A copy repeats whatever the mesh's own conversion already warned about.
    const std::size_t warnings = m_scene.warnings.size();
    std::vector<int> made = convertMesh(m, node.weights, false);
    m_scene.warnings.resize(warnings);
    return variants.emplace(node.weights, std::move(made)).first->second;
  }

  Mesh convertPrimitive(const tinygltf::Primitive& prim, const std::vector<double>& weights,
                        const std::string& where) {
    Mesh out;
    const auto attr = [&](const std::string& name) -> int {
      const auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    // glm::vec3 is three tightly packed floats, so the accessors are read straight into the Mesh.
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec2) == 2 * sizeof(float));
    const std::size_t n = m_model.accessors[std::size_t(attr("POSITION"))].count;
    out.positions.resize(n);
    readFloatsInto(std::size_t(attr("POSITION")), glm::value_ptr(out.positions[0]));
    if (attr("NORMAL") >= 0) {
      out.normals.resize(n);
      readFloatsInto(std::size_t(attr("NORMAL")), glm::value_ptr(out.normals[0]));
    }
    // POSITION itself was checked finite; only morphing can make it otherwise.
    if (applyMorphTargets(prim, weights, out, where)) {
      for (std::size_t v = 0; v < n; ++v) {
        const glm::vec3& p = out.positions[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
          fail(where + " POSITION " + std::to_string(v) + " is not finite after applying morph targets");
        }
      }
    }
    checkNormals(out.normals, where);
    if (attr("TEXCOORD_0") >= 0) {
      out.texcoords.resize(n);
      readFloatsInto(std::size_t(attr("TEXCOORD_0")), glm::value_ptr(out.texcoords[0]));
    }
    if (attr("COLOR_0") >= 0) {
      const std::size_t acc = std::size_t(attr("COLOR_0"));
      const std::vector<float> col = readFloats(acc);
      const std::size_t nc = std::size_t(componentCount(m_model.accessors[acc].type));
      out.colors.resize(n);
      for (std::size_t v = 0; v < n; ++v) {
        const float* c = &col[nc * v];
        out.colors[v] = glm::vec4(c[0], c[1], c[2], nc == 4 ? c[3] : 1.0f);
      }
    }
    std::vector<std::uint32_t> vertexOrder;
    if (prim.indices >= 0) {
      const auto checked = m_checkedIndices.find(std::size_t(prim.indices));
      if (checked != m_checkedIndices.end()) {
        vertexOrder = std::move(checked->second);
        m_checkedIndices.erase(checked);
      } else {
        vertexOrder = readIndexValues(std::size_t(prim.indices));
      }
    } else {
      vertexOrder.resize(n);
      for (std::size_t v = 0; v < n; ++v) vertexOrder[v] = std::uint32_t(v);
    }
    out.indices = toTriangleList(std::move(vertexOrder), prim.mode, where);
    out.material = prim.material;
    return out;
  }

  // Returns whether any target had a non-zero weight.
  bool applyMorphTargets(const tinygltf::Primitive& prim, const std::vector<double>& weights, Mesh& out,
                         const std::string& where) {
    bool applied = false;
    for (std::size_t t = 0; t < prim.targets.size(); ++t) {
      const float w = t < weights.size() ? float(weights[t]) : 0.0f;
      if (w == 0.0f) continue;
      applied = true;
      if (!std::isfinite(w)) fail(where + " morph weight " + std::to_string(t) + " is not finite");
      for (const auto& [name, acc] : prim.targets[t]) {
        std::vector<glm::vec3>* dst = name == "POSITION" ? &out.positions
                                      : name == "NORMAL" ? &out.normals
                                                         : nullptr;
        if (!dst || dst->empty()) continue;
        const std::vector<float> d = readFloats(std::size_t(acc));
        for (std::size_t v = 0; v < dst->size(); ++v)
          (*dst)[v] += w * glm::vec3(d[3 * v], d[3 * v + 1], d[3 * v + 2]);
      }
    }
    return applied;
  }

  void checkNormals(const std::vector<glm::vec3>& normals, const std::string& where) {
    std::size_t broken = 0, nonUnit = 0;
    for (const glm::vec3& nv : normals) {
      const float len = glm::length(nv);
      if (!std::isfinite(len) || len == 0.0f) {
        ++broken;
      } else if (std::abs(len - 1.0f) > kUnitTolerance) {
        ++nonUnit;
      }
    }
    if (broken > 0) {
      warn(where + ": " + std::to_string(broken) + " of " + std::to_string(normals.size()) +
           " NORMALs have zero or non-finite length");
    }
    if (nonUnit > 0) {
      warn(where + ": " + std::to_string(nonUnit) + " of " + std::to_string(normals.size()) +
           " NORMALs are not unit length");
    }
  }

  // Takes the vertex order by value: a triangle list, the common case, is moved through uncopied.
  std::vector<std::uint32_t> toTriangleList(std::vector<std::uint32_t> v, int mode,
                                            const std::string& where) {
    std::vector<std::uint32_t> tri;
    const std::size_t n = v.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (n % 3 != 0)
        warn(where + ": " + std::to_string(n) +
             " TRIANGLES vertices is not a multiple of 3; the rest is dropped");
      v.resize(n - n % 3);
      return v;
    }
    if (n >= 3) {
      tri.reserve((n - 2) * 3);
      for (std::size_t i = 0; i + 2 < n; ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
          // Every other strip triangle is flipped so all keep the first one's winding.
          tri.insert(tri.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
        } else {
          tri.insert(tri.end(), {v[i + 1], v[i + 2], v[0]});
        }
      }
    }
    return tri;
  }

  glm::dmat4 localMatrix(const tinygltf::Node& node, std::size_t index) const {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3) {
      m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.rotation.size() == 4) {
      glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      const double len = glm::length(q);
      if (!(len > 0.0) || !std::isfinite(len))
        fail("node " + std::to_string(index) + " rotation is not a valid quaternion");
      m *= glm::mat4_cast(q / len);
    }
    if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
  }

  void buildInstances() {
    std::vector<int> roots;
    if (!m_model.scenes.empty()) {
      const std::size_t s = m_model.defaultScene >= 0 ? std::size_t(m_model.defaultScene) : 0;
      roots = m_model.scenes[s].nodes;
    } else {
      for (std::size_t i = 0; i < m_model.nodes.size(); ++i) {
        if (m_parent[i] == -1) roots.push_back(int(i));
      }
    }
    // Node checks already ruled out cycles and deep nesting, so this walk terminates.
    std::vector<std::pair<int, glm::dmat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
    while (!stack.empty()) {
      const auto [index, parentWorld] = stack.back();
      stack.pop_back();
      const auto& node = m_model.nodes[std::size_t(index)];
      const glm::dmat4 world = parentWorld * localMatrix(node, std::size_t(index));
      const glm::mat4 worldF(world);
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
          if (!std::isfinite(worldF[c][r]))
            fail("node " + std::to_string(index) + " world transform is not finite");
        }
      }
      if (node.mesh >= 0) {
        for (int meshIndex : meshesForNode(node)) m_scene.instances.push_back({meshIndex, worldF});
      }
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.emplace_back(*it, world);
    }
  }

  // Meshes outside the default scene were converted to validate them, but nobody draws them.
  void dropUnusedMeshes() {
    std::vector<int> remap(m_scene.meshes.size(), -1);
    for (const MeshInstance& inst : m_scene.instances) remap[std::size_t(inst.mesh)] = 0;
    std::vector<Mesh> kept;
    for (std::size_t i = 0; i < m_scene.meshes.size(); ++i) {
      if (remap[i] == -1) continue;
      remap[i] = int(kept.size());
      kept.push_back(std::move(m_scene.meshes[i]));
    }
    m_scene.meshes = std::move(kept);
    for (MeshInstance& inst : m_scene.instances) inst.mesh = remap[std::size_t(inst.mesh)];
  }

  const std::string& m_path;
  const tinygltf::Model& m_model;
  Scene& m_scene;
  std::vector<std::string> m_use;  // first use of each accessor, for messages
  std::vector<bool> m_usedAsNormal;
  std::vector<bool> m_usedOtherwise;
  std::vector<int> m_parent;
  std::size_t m_morphedVertices = 0;           // vertices in the copies made for node weights
  std::size_t m_morphedCopies = 0;             // and how many copies
  std::vector<std::vector<int>> m_firstMesh;  // glTF mesh -> its lightlab meshes at the mesh's weights
  // glTF mesh -> (node weights, its lightlab meshes at those weights), for nodes that set their own.
  std::map<std::size_t, std::map<std::vector<double>, std::vector<int>>> m_weightedMeshes;
  // Index lists read once: range-checked by checkIndexValues, then moved into the mesh.
  mutable std::unordered_map<std::size_t, std::vector<std::uint32_t>> m_checkedIndices;
};

/// What the triangle primitives of `model` will need from the shader, read defensively (the references
/// are not validated yet); mirrors what convertMaterials and convertMeshes keep.
std::vector<ShadingNeeds> predictShadingNeeds(const tinygltf::Model& model) {
  std::vector<ShadingNeeds> needs;
  for (const auto& mesh : model.meshes) {
    for (const auto& prim : mesh.primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          prim.mode != TINYGLTF_MODE_TRIANGLE_FAN)
        continue;
      const bool hasMaterial = prim.material >= 0 && std::size_t(prim.material) < model.materials.size();
      const tinygltf::Material* material = hasMaterial ? &model.materials[std::size_t(prim.material)] : nullptr;
      ShadingNeeds n;
      if (material != nullptr) {
        const int texture = material->pbrMetallicRoughness.baseColorTexture.index;
        n.texture = texture >= 0 && std::size_t(texture) < model.textures.size() &&
                    model.textures[std::size_t(texture)].source >= 0 && prim.attributes.count("TEXCOORD_0") > 0;
        n.doubleSided = material->doubleSided;
      }
      n.color = prim.attributes.count("COLOR_0") > 0;
      if (std::find(needs.begin(), needs.end(), n) == needs.end()) needs.push_back(n);
    }
  }
  return needs;
}

Scene loadGltfUnchecked(const std::string& path, const LoadOptions& options) {
  std::vector<unsigned char> bytes;
  std::string why;
  if (!readFileBytes(path, &bytes, &why)) throw Error(path, why);
  if (bytes.empty()) throw Error(path, "file is empty");

  const bool binary =
      lowerExtension(path) == ".glb" || (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0);
  const std::string json = binary ? glbJson(path, bytes) : std::string(bytes.begin(), bytes.end());
  checkJson(path, json, binary);

  CallbackContext ctx;
  ctx.allowExternalUris = options.allowExternalUris;
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(path), ec).parent_path();
  if (ec || dir.empty()) dir = fs::path(path).parent_path();
  ctx.baseDir = dir.empty() ? "." : dir.lexically_normal().string();
  if (ctx.baseDir.size() > 1 && ctx.baseDir.back() == '/') ctx.baseDir.pop_back();

  tinygltf::Model model;
  ctx.model = &model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(decodeImage, &ctx);
  loader.SetFsCallbacks({fsFileExists, fsExpandFilePath, fsReadWholeFile, fsWriteWholeFile, &ctx});
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                       static_cast<unsigned int>(bytes.size()), ctx.baseDir)
                         : loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                                      static_cast<unsigned int>(json.size()), ctx.baseDir);
  if (!ctx.refusedUris.empty()) {
    throw Error(path, ctx.refusedUris.front());
  }
  // tinygltf 2.7 sometimes returns true with an error set (e.g. primitives without attributes).
  if (!ok || !err.empty()) {
    const std::string reason = oneLine(err);
    throw Error(path, reason.empty() ? "tinygltf could not parse the file" : reason);
  }

  if (options.onParsed) options.onParsed(predictShadingNeeds(model));

  Scene scene;
  scene.source = path;
  if (!warn.empty()) scene.warnings.push_back("tinygltf: " + oneLine(warn));
  scene.warnings.insert(scene.warnings.end(), ctx.warnings.begin(), ctx.warnings.end());
  Converter(path, model, scene).run();
  scene.bounds = computeWorldBounds(scene);
  if (scene.triangleCount() == 0) scene.warnings.push_back("the scene has no triangles to draw");
  return scene;
}

}  // namespace

Scene loadGltf(const std::string& path, const LoadOptions& options) {
  try {
    return loadGltfUnchecked(path, options);
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Error(path, "out of memory while loading");
  } catch (const std::exception& e) {
    throw Error(path, oneLine(e.what()));
  }
}

}  // namespace lightlab
