#include "gltf/container.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "error.hpp"
#include "gltf/common.hpp"
#include "gltf/file_access.hpp"
#include "gltf/raw_json.hpp"
#include "json_bounds.hpp"

namespace lightlab::gltf {
namespace {

using nlohmann::json;

void checkGlbChunks(const std::string& path, const std::vector<unsigned char>& bytes, std::uint64_t pos) {
  const std::uint64_t size = bytes.size();
  while (pos < size) {
    if (pos + 8 > size) throw Error(path, "truncated GLB chunk header at byte " + std::to_string(pos));
    const std::uint32_t chunkLength = readLe32(&bytes[pos]);
    if (pos + 8 + std::uint64_t(chunkLength) > size) {
      throw Error(path, "the GLB chunk at byte " + std::to_string(pos) + " (" + std::to_string(chunkLength) +
                            " bytes) runs past the end of the file");
    }
    pos += 8 + std::uint64_t(chunkLength);
  }
}

bool isSupportedRequiredExtension(const std::string& name) {
  // Extensions we can ignore without drawing the geometry wrongly.
  static const std::set<std::string> kIgnorable = {"KHR_lights_punctual", "KHR_texture_transform",
                                                   "KHR_materials_unlit", "KHR_materials_emissive_strength",
                                                   "KHR_mesh_quantization"};
  return kIgnorable.count(name) > 0 || name.rfind("KHR_materials_", 0) == 0;
}

/// The JSON document, refused with a BOM or nested too deeply for tinygltf.
json parseJson(const std::string& path, const std::string& text) {
  checkJsonBounds(path, text, kMaxJsonDepth, kMaxFileBytes);
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    throw Error(path, "the JSON starts with a UTF-8 byte order mark, which glTF does not allow");
  }
  // GLB writers pad the JSON chunk with spaces, some with NULs.
  std::size_t end = text.size();
  while (end > 0 && (text[end - 1] == '\0' || std::isspace(static_cast<unsigned char>(text[end - 1])))) --end;
  try {
    return json::parse(text.begin(), text.begin() + std::ptrdiff_t(end));
  } catch (const json::exception& e) {
    std::string what = e.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " tag: the user cannot act on it.
    const std::size_t close = what.find("] ");
    if (what.rfind("[json.exception", 0) == 0 && close != std::string::npos) what = what.substr(close + 2);
    throw Error(path, "invalid JSON: " + oneLine(what));
  }
}

void checkAsset(const std::string& path, const json& root) {
  if (!root.is_object()) throw Error(path, "the JSON root is not an object");
  const auto asset = root.find("asset");
  if (asset == root.end() || !asset->is_object()) throw Error(path, "the required 'asset' object is missing");
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string()) {
    throw Error(path, "asset.version is missing or not a string");
  }
  const std::string v = version->get<std::string>();
  if (v.substr(0, v.find('.')) != "2") {
    throw Error(path, "unsupported glTF version " + quote(v) + " (only 2.x is supported)");
  }
  const auto minVersion = asset->find("minVersion");
  if (minVersion != asset->end() && minVersion->is_string()) {
    const std::string mv = minVersion->get<std::string>();
    if (mv != "2.0") throw Error(path, "the file requires glTF " + quote(mv) + ", this loader reads 2.0");
  }
}

void checkCollections(const std::string& path, const json& root) {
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
}

void checkBuffers(const std::string& path, const json& root, bool binary) {
  // tinygltf reports this as "File not found :" with an empty name.
  const auto buffers = root.find("buffers");
  if (buffers == root.end()) return;
  for (std::size_t b = 0; b < buffers->size(); ++b) {
    if (!(*buffers)[b].contains("uri") && !(binary && b == 0)) {
      throw Error(path,
                  "buffer " + std::to_string(b) + " has no uri" +
                      (binary ? " (only buffer 0 of a .glb may omit it)" : " (only a .glb may omit it)"));
    }
  }
}

// Valid glTF, but tinygltf 2.7 rejects it with a cryptic "accessor[N] invalid bufferView".
void checkIndexAccessors(const std::string& path, const json& root) {
  const auto meshes = root.find("meshes");
  const auto accessors = root.find("accessors");
  if (meshes == root.end() || accessors == root.end()) return;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const auto prims = (*meshes)[m].find("primitives");
    if (prims == (*meshes)[m].end() || !prims->is_array()) continue;
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const auto& prim = (*prims)[p];
      if (!prim.is_object()) continue;
      const auto indices = prim.find("indices");
      if (indices == prim.end() || !indices->is_number_unsigned() || *indices >= accessors->size()) continue;
      const std::size_t a = indices->get<std::size_t>();
      const json& acc = (*accessors)[a];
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

void checkRequiredExtensions(const std::string& path, const json& root) {
  const auto required = root.find("extensionsRequired");
  if (required == root.end()) return;
  for (const auto& e : *required) {
    const std::string ext = e.get<std::string>();
    if (!isSupportedRequiredExtension(ext))
      throw Error(path, "requires the unsupported extension " + quote(ext));
  }
}

}  // namespace

bool isGlb(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".glb" || (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0);
}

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
  checkGlbChunks(path, bytes, 20 + std::uint64_t(jsonLength));
  return std::string(reinterpret_cast<const char*>(&bytes[20]), jsonLength);
}

std::vector<std::string> checkJson(const std::string& path, const std::string& text, const BufferSources& buffers) {
  const json root = parseJson(path, text);
  checkAsset(path, root);
  checkCollections(path, root);
  checkRawFields(path, root);
  checkBuffers(path, root, buffers.binary);
  std::vector<std::string> warnings = checkBufferLengths(path, root, buffers);
  checkIndexAccessors(path, root);
  checkRequiredExtensions(path, root);
  return warnings;
}

}  // namespace lightlab::gltf
