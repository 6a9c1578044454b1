#include "gltf/raw_json.hpp"

#include <cstdint>

#include "error.hpp"
#include "gltf/file_access.hpp"

namespace lightlab::gltf {
namespace {

using nlohmann::json;

enum class Kind {
  Index,   ///< a reference, an enum or a count: an integer >= 0
  Size,    ///< a byte offset, length, stride or count: an integer in 0..kMaxFileBytes
  Numbers  ///< an array of numbers
};

struct Field {
  const char* name;
  Kind kind;
};

/// The fields of one collection's objects (a dotted name reaches into a nested object).
struct Collection {
  const char* name;
  std::initializer_list<Field> fields;
};

const Collection kCollections[] = {
    {"accessors",
     {{"bufferView", Kind::Index},
      {"byteOffset", Kind::Size},
      {"componentType", Kind::Index},
      {"count", Kind::Index},
      {"min", Kind::Numbers},
      {"max", Kind::Numbers},
      {"sparse.count", Kind::Index},
      {"sparse.indices.bufferView", Kind::Index},
      {"sparse.indices.byteOffset", Kind::Size},
      {"sparse.indices.componentType", Kind::Index},
      {"sparse.values.bufferView", Kind::Index},
      {"sparse.values.byteOffset", Kind::Size}}},
    {"bufferViews",
     {{"buffer", Kind::Index},
      {"byteOffset", Kind::Size},
      {"byteLength", Kind::Size},
      {"byteStride", Kind::Size},
      {"target", Kind::Index}}},
    {"buffers", {{"byteLength", Kind::Size}}},
    {"images", {{"bufferView", Kind::Index}}},
    {"materials",
     {{"pbrMetallicRoughness.baseColorFactor", Kind::Numbers},
      {"pbrMetallicRoughness.baseColorTexture.index", Kind::Index},
      {"pbrMetallicRoughness.baseColorTexture.texCoord", Kind::Index}}},
    {"meshes", {{"weights", Kind::Numbers}}},
    {"nodes",
     {{"camera", Kind::Index},
      {"mesh", Kind::Index},
      {"skin", Kind::Index},
      {"matrix", Kind::Numbers},
      {"translation", Kind::Numbers},
      {"rotation", Kind::Numbers},
      {"scale", Kind::Numbers},
      {"weights", Kind::Numbers}}},
    {"textures", {{"sampler", Kind::Index}, {"source", Kind::Index}}},
};

/// The value at a dotted `name` under `object`, or null when any part is absent.
const json* find(const json& object, const std::string& name) {
  const json* node = &object;
  std::size_t start = 0;
  while (true) {
    if (!node->is_object()) return nullptr;
    const std::size_t dot = name.find('.', start);
    const auto it = node->find(name.substr(start, dot == std::string::npos ? dot : dot - start));
    if (it == node->end()) return nullptr;
    if (dot == std::string::npos) return &*it;
    node = &*it;
    start = dot + 1;
  }
}

std::string describe(const json& value) {
  if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
  if (value.is_number()) return json(value).dump();
  if (value.is_string()) return "a string";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  if (value.is_boolean()) return "a boolean";
  return "null";
}

void checkField(const std::string& path, const json& value, const std::string& label, Kind kind) {
  if (kind == Kind::Numbers) {
    bool ok = value.is_array();
    for (std::size_t i = 0; ok && i < value.size(); ++i) ok = value[i].is_number();
    if (!ok) throw Error(path, label + " must be an array of numbers, not " + describe(value));
    return;
  }
  if (!value.is_number_integer() ||
      (value.is_number_integer() && !value.is_number_unsigned() && value.get<std::int64_t>() < 0)) {
    throw Error(path, label + " must be a non-negative integer, not " + describe(value));
  }
  if (kind == Kind::Size && value.get<std::uint64_t>() > kMaxFileBytes) {
    throw Error(path, label + " is " + std::to_string(value.get<std::uint64_t>()) +
                          ", larger than any file this loader reads (" + std::to_string(kMaxFileBytes) +
                          " bytes)");
  }
}

// Primitive fields sit two arrays deep: meshes[m].primitives[p].
void checkPrimitives(const std::string& path, const json& root) {
  const auto meshes = root.find("meshes");
  if (meshes == root.end() || !meshes->is_array()) return;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const json* prims = find((*meshes)[m], "primitives");
    if (!prims || !prims->is_array()) continue;
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const std::string label = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].";
      for (const char* name : {"indices", "material", "mode"}) {
        if (const json* value = find((*prims)[p], name)) checkField(path, *value, label + name, Kind::Index);
      }
      const json* attributes = find((*prims)[p], "attributes");
      if (!attributes || !attributes->is_object()) continue;
      for (const auto& [name, value] : attributes->items())
        checkField(path, value, label + "attributes." + name, Kind::Index);
    }
  }
}

}  // namespace

void checkRawFields(const std::string& path, const json& root) {
  for (const Collection& collection : kCollections) {
    const auto items = root.find(collection.name);
    if (items == root.end() || !items->is_array()) continue;
    for (std::size_t i = 0; i < items->size(); ++i) {
      for (const Field& field : collection.fields) {
        const json* value = find((*items)[i], field.name);
        if (!value) continue;
        checkField(path, *value, std::string(collection.name) + "[" + std::to_string(i) + "]." + field.name,
                   field.kind);
      }
    }
  }
  checkPrimitives(path, root);
}

}  // namespace lightlab::gltf
