// Every error the glTF loader can report, each from a small model written by this test: a valid
// one-triangle document changed by one JSON Patch (RFC 6902), raw text, or raw GLB bytes. Each case
// asserts a one-line Error that names the file and gives the expected reason. Needs no corpus.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "error.hpp"
#include "gltf_loader.hpp"
#include "load_error.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::loadError;

const fs::path kOut = fs::path(LIGHTLAB_TEST_OUTPUT_DIR) / "loader_errors";
const float kInf = std::numeric_limits<float>::infinity();

/// The bytes behind the base document: 3 VEC3 positions (bufferView 0, 36 bytes), 3 UNSIGNED_SHORT
/// indices padded to 8 (bufferView 1) and 12 spare floats (bufferView 2, 48 bytes) for tangents,
/// morph targets and sparse values.
struct Buffer {
  std::vector<float> positions{0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<std::uint16_t> indices{0, 1, 2, 0};
  std::vector<float> spare = std::vector<float>(12, 0.5f);
};

std::string base64(const std::string& in) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    std::uint32_t v = std::uint32_t(std::uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) v |= std::uint32_t(std::uint8_t(in[i + 1])) << 8;
    if (i + 2 < in.size()) v |= std::uint8_t(in[i + 2]);
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < in.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

std::string bytesOf(const Buffer& b) {
  std::string bytes(92, '\0');
  std::memcpy(&bytes[0], b.positions.data(), 36);
  std::memcpy(&bytes[36], b.indices.data(), 8);
  std::memcpy(&bytes[44], b.spare.data(), 48);
  return bytes;
}

/// One triangle, indexed, in the default scene: loads cleanly (see BaseDocument).
json baseDocument(const Buffer& buffer = {}) {
  json doc = json::parse(R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "buffers": [{"byteLength": 92}],
    "bufferViews": [
      {"buffer": 0, "byteOffset": 0, "byteLength": 36, "target": 34962},
      {"buffer": 0, "byteOffset": 36, "byteLength": 6, "target": 34963},
      {"buffer": 0, "byteOffset": 44, "byteLength": 48}],
    "accessors": [
      {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]
  })");
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bytesOf(buffer));
  return doc;
}

std::string write(const std::string& name, const std::string& bytes) {
  fs::create_directories(kOut);
  const std::string path = (kOut / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

void expectOneLineError(const std::string& path, const std::string& reason) {
  const std::string message = loadError(path);
  ASSERT_FALSE(message.empty()) << path << " loaded; expected: " << reason;
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(reason), std::string::npos) << message << "\nexpected: " << reason;
}

TEST(LoaderErrors, BaseDocumentLoads) {
  // Every patched case below fails because of its patch alone.
  const std::string path = write("base.gltf", baseDocument().dump());
  const Scene scene = loadScene(path);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(scene.instances.size(), 1u);
}

// --- The base document, patched -------------------------------------------------------------------

struct PatchCase {
  const char* name;
  json patch;  // RFC 6902 operations on baseDocument()
  const char* reason;
  Buffer buffer = {};
};

json ops(const char* text) {
  return json::parse(text);
}

/// A chain of `n` nodes under node 0, each the only child of the one before.
json deepChain(int n) {
  json nodes = json::array();
  for (int i = 0; i < n; ++i) nodes.push_back(i + 1 < n ? json{{"children", {i + 1}}} : json::object());
  nodes[0]["mesh"] = 0;
  return json::array({{{"op", "replace"}, {"path", "/nodes"}, {"value", nodes}}});
}

/// `n` root nodes drawing the morphed mesh, each with its own weight.
json manyMorphWeights(int n) {
  json patch = ops(R"([
    {"op": "add", "path": "/accessors/-", "value": {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"}},
    {"op": "add", "path": "/meshes/0/primitives/0/targets", "value": [{"POSITION": 2}]},
    {"op": "replace", "path": "/scenes/0/nodes", "value": []}])");
  json nodes = json::array();
  for (int i = 0; i < n; ++i) {
    nodes.push_back({{"mesh", 0}, {"weights", {1.0 + i}}});
    patch[2]["value"].push_back(i);
  }
  patch.push_back({{"op", "replace"}, {"path", "/nodes"}, {"value", nodes}});
  return patch;
}

const PatchCase kPatchCases[] = {
    // asset and the JSON's structure
    {"version_missing", ops(R"([{"op": "remove", "path": "/asset/version"}])"),
     "asset.version is missing or not a string"},
    {"version_1", ops(R"([{"op": "replace", "path": "/asset/version", "value": "1.0"}])"),
     "unsupported glTF version \"1.0\" (only 2.x is supported)"},
    {"min_version", ops(R"([{"op": "add", "path": "/asset/minVersion", "value": "2.1"}])"),
     "the file requires glTF \"2.1\", this loader reads 2.0"},
    {"collection_not_array", ops(R"([{"op": "replace", "path": "/nodes", "value": {"mesh": 0}}])"),
     "'nodes' must be an array"},
    {"collection_element", ops(R"([{"op": "add", "path": "/samplers", "value": [1]}])"),
     "samplers[0] must be an object"},
    {"extensions_not_strings", ops(R"([{"op": "add", "path": "/extensionsUsed", "value": [1]}])"),
     "'extensionsUsed' must be an array of strings"},
    {"required_extension", ops(R"([{"op": "add", "path": "/extensionsUsed", "value": ["EXT_unknown"]},
                                   {"op": "add", "path": "/extensionsRequired", "value": ["EXT_unknown"]}])"),
     "requires the unsupported extension \"EXT_unknown\""},
    {"number_overflow", ops(R"([{"op": "add", "path": "/nodes/0/scale", "value": "@1e309@"}])"),
     "number overflow parsing '1e309'"},
    // buffers and URIs
    {"buffer_without_uri", ops(R"([{"op": "remove", "path": "/buffers/0/uri"}])"),
     "buffer 0 has no uri (only a .glb may omit it)"},
    {"uri_absolute",
     ops(R"([{"op": "replace", "path": "/buffers/0/uri", "value": "/nonexistent/lightlab.bin"}])"),
     "URI \"/nonexistent/lightlab.bin\" is an absolute path; external files are refused"},
    {"uri_climbs_out", ops(R"([{"op": "replace", "path": "/buffers/0/uri", "value": "../lightlab.bin"}])"),
     "URI \"../lightlab.bin\" leaves the model's folder"},
    {"buffer_file_missing", ops(R"([{"op": "replace", "path": "/buffers/0/uri", "value": "missing.bin"}])"),
     "missing.bin"},
    // what tinygltf itself refuses
    {"no_attributes_property", ops(R"([{"op": "remove", "path": "/meshes/0/primitives/0/attributes"}])"),
     "'attributes' property is missing"},
    // buffer views
    {"view_buffer_missing", ops(R"([{"op": "replace", "path": "/bufferViews/0/buffer", "value": 3}])"),
     "bufferView 0 buffer refers to 3, which does not exist (there are 1)"},
    {"view_zero_length", ops(R"([{"op": "replace", "path": "/bufferViews/2/byteLength", "value": 0}])"),
     "bufferView 2 has byteLength 0"},
    {"view_past_buffer", ops(R"([{"op": "replace", "path": "/bufferViews/2/byteLength", "value": 100}])"),
     "bufferView 2 (offset 44, length 100) does not fit buffer 0 (92 bytes)"},
    {"view_stride_odd", ops(R"([{"op": "add", "path": "/bufferViews/0/byteStride", "value": 14}])"),
     "`byteStride' must be the multiple of 4 : 14"},  // tinygltf refuses it before the loader's own check
    {"view_stride_past_length", ops(R"([{"op": "add", "path": "/bufferViews/0/byteStride", "value": 40}])"),
     "bufferView 0 byteStride 40 is greater than its byteLength 36"},
    {"index_view_stride", ops(R"([{"op": "add", "path": "/bufferViews/1/byteStride", "value": 4}])"),
     "index views must be tightly packed"},
    // accessors
    {"accessor_component_type",
     ops(R"([{"op": "replace", "path": "/accessors/0/componentType", "value": 5130}])"), "accessor 0"},
    {"accessor_count_zero", ops(R"([{"op": "replace", "path": "/accessors/0/count", "value": 0}])"),
     "accessor 0 (POSITION of mesh 0 primitive 0) has count 0"},
    {"accessor_normalized_float", ops(R"([{"op": "add", "path": "/accessors/0/normalized", "value": true}])"),
     "is normalized, which FLOAT cannot be"},
    {"accessor_offset_misaligned", ops(R"([{"op": "add", "path": "/accessors/0/byteOffset", "value": 2}])"),
     "byteOffset 2 is not a multiple of its component size 4"},
    {"accessor_implicit_too_big", ops(R"([{"op": "remove", "path": "/accessors/0/bufferView"},
                                          {"op": "replace", "path": "/accessors/0/count", "value": 100000000}])"),
     "has no bufferView and declares 100000000 elements of 12 bytes"},
    {"accessor_view_missing", ops(R"([{"op": "replace", "path": "/accessors/0/bufferView", "value": 7}])"),
     "accessor 0 (POSITION of mesh 0 primitive 0) bufferView refers to 7, which does not exist (there are "
     "3)"},
    {"accessor_stride_below_element",
     ops(R"([{"op": "add", "path": "/bufferViews/0/byteStride", "value": 4}])"),
     "element is 12 bytes but bufferView 0 has byteStride 4"},
    {"accessor_view_misaligned",
     ops(R"([{"op": "replace", "path": "/bufferViews/0/byteOffset", "value": 2}])"),
     "is not aligned to its 4-byte components in bufferView 0"},
    {"accessor_out_of_range", ops(R"([{"op": "replace", "path": "/accessors/0/count", "value": 4}])"),
     "needs 48 bytes (offset 0, 4 elements, stride 12) but bufferView 0 holds 36"},
    {"accessor_count_overflows",
     ops(R"([{"op": "replace", "path": "/accessors/0/count", "value": 4611686018427387904}])"),
     "needs more than 2^64 bytes"},
    // sparse accessors (on the positions of a non-indexed triangle)
    {"sparse_count", ops(R"([{"op": "add", "path": "/accessors/0/sparse", "value":
        {"count": 5, "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 2}}}])"),
     "sparse count 5 must be in 1..3"},
    {"sparse_index_type", ops(R"([{"op": "add", "path": "/accessors/0/sparse", "value":
        {"count": 1, "indices": {"bufferView": 1, "componentType": 5126}, "values": {"bufferView": 2}}}])"),
     "sparse indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"},
    {"sparse_values_stride", ops(R"([{"op": "add", "path": "/bufferViews/2/byteStride", "value": 12},
                                     {"op": "add", "path": "/accessors/0/sparse", "value":
        {"count": 1, "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 2}}}])"),
     "sparse values bufferView 2 must not have a byteStride"},
    {"sparse_values_short", ops(R"([{"op": "add", "path": "/accessors/0/sparse", "value":
        {"count": 3, "indices": {"bufferView": 1, "componentType": 5123},
         "values": {"bufferView": 2, "byteOffset": 24}}}])"),
     "sparse values need 60 bytes but bufferView 2 holds 48"},
    {"sparse_index_past_count", ops(R"([{"op": "remove", "path": "/meshes/0/primitives/0/indices"},
                                        {"op": "add", "path": "/accessors/0/sparse", "value":
        {"count": 1, "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 2}}}])"),
     "sparse index 5 is not below its count 3", Buffer{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {5, 1, 2, 0}}},
    {"sparse_not_increasing", ops(R"([{"op": "remove", "path": "/meshes/0/primitives/0/indices"},
                                      {"op": "add", "path": "/accessors/0/sparse", "value":
        {"count": 2, "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 2}}}])"),
     "sparse indices are not strictly increasing", Buffer{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {2, 1, 0, 0}}},
    // meshes and their attributes
    {"position_format", ops(R"([{"op": "replace", "path": "/accessors/0/type", "value": "VEC2"}])"),
     "accessor 0 (POSITION of mesh 0 primitive 0) is VEC2 FLOAT, must be VEC3 FLOAT"},
    {"no_primitives", ops(R"([{"op": "replace", "path": "/meshes/0/primitives", "value": []}])"),
     "mesh 0 has no primitives"},
    {"no_attributes", ops(R"([{"op": "replace", "path": "/meshes/0/primitives/0/attributes", "value": {}}])"),
     "primitive 0 of mesh 0 has no attributes"},
    {"primitive_mode", ops(R"([{"op": "add", "path": "/meshes/0/primitives/0/mode", "value": 9}])"),
     "mesh 0 primitive 0 has invalid"},
    {"material_missing", ops(R"([{"op": "add", "path": "/meshes/0/primitives/0/material", "value": 3}])"),
     "mesh 0 primitive 0 material refers to 3, which does not exist (there are 0)"},
    {"position_missing",
     ops(R"([{"op": "replace", "path": "/meshes/0/primitives/0/attributes/POSITION", "value": 9}])"),
     "POSITION of mesh 0 primitive 0 refers to 9"},
    {"attribute_counts_differ", ops(R"([
        {"op": "add", "path": "/accessors/-", "value": {"bufferView": 2, "componentType": 5126, "count": 2, "type": "VEC3"}},
        {"op": "add", "path": "/meshes/0/primitives/0/attributes/NORMAL", "value": 2}])"),
     "NORMAL (accessor 2) has 2 elements but POSITION has 3"},
    {"tangent_sign", ops(R"([
        {"op": "add", "path": "/accessors/-", "value": {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"}},
        {"op": "add", "path": "/meshes/0/primitives/0/attributes/TANGENT", "value": 2}])"),
     "element 0 has w = 0.5; it must be +1 or -1"},
    {"indices_normalized", ops(R"([{"op": "add", "path": "/accessors/1/normalized", "value": true}])"),
     "indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"},
    {"indices_float", ops(R"([{"op": "replace", "path": "/accessors/1/componentType", "value": 5126}])"),
     "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"},
    {"indices_without_view", ops(R"([{"op": "remove", "path": "/accessors/1/bufferView"}])"),
     "has no bufferView; all-zero indices are valid glTF but tinygltf 2.7 cannot load them"},
    {"index_restart", ops("[]"), "element 2 is the primitive restart value 65535",
     Buffer{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 65535, 0}}},
    {"index_out_of_range", ops("[]"), "element 2 is 5 but there are only 3 vertices",
     Buffer{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 5, 0}}},
    {"non_finite_position", ops("[]"),
     "accessor 0 (POSITION of mesh 0 primitive 0) element 1 contains inf (glTF floats must be finite)",
     Buffer{{0, 0, 0, kInf, 0, 0, 0, 1, 0}, {0, 1, 2, 0}}},
    // morph targets and weights
    {"mesh_weights_without_targets", ops(R"([{"op": "add", "path": "/meshes/0/weights", "value": [0.5]}])"),
     "mesh 0 has 1 weights but primitive 0 has 0 morph targets"},
    {"morph_target_format",
     ops(R"([{"op": "add", "path": "/meshes/0/primitives/0/targets", "value": [{"POSITION": 1}]}])"),
     "accessor 1 (indices of mesh 0 primitive 0) is SCALAR UNSIGNED_SHORT, must be VEC3 FLOAT"},
    {"morph_target_count", ops(R"([
        {"op": "add", "path": "/accessors/-", "value": {"bufferView": 2, "componentType": 5126, "count": 2, "type": "VEC3"}},
        {"op": "add", "path": "/meshes/0/primitives/0/targets", "value": [{"POSITION": 2}]}])"),
     "accessor 2 (POSITION of morph target 0 of mesh 0 primitive 0) has 2 elements but the primitive has 3 "
     "vertices"},
    {"morph_weight_overflows_float", ops(R"([
        {"op": "add", "path": "/accessors/-", "value": {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"}},
        {"op": "add", "path": "/meshes/0/primitives/0/targets", "value": [{"POSITION": 2}]},
        {"op": "add", "path": "/meshes/0/weights", "value": [1e39]}])"),
     "morph weight 0 is not finite"},
    {"morphed_position_overflows", ops(R"([
        {"op": "add", "path": "/accessors/-", "value": {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"}},
        {"op": "add", "path": "/meshes/0/primitives/0/targets", "value": [{"POSITION": 2}]},
        {"op": "add", "path": "/meshes/0/weights", "value": [1e38]}])"),
     "POSITION 0 is not finite after applying morph targets",
     Buffer{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2, 0}, std::vector<float>(12, 1e38f)}},
    {"node_weights_without_mesh", ops(R"([{"op": "remove", "path": "/nodes/0/mesh"},
                                          {"op": "add", "path": "/nodes/0/weights", "value": [1]}])"),
     "node 0 has morph weights but no mesh"},
    {"node_weights_count", ops(R"([{"op": "add", "path": "/nodes/0/weights", "value": [1, 2]}])"),
     "node 0 has 2 morph weights but mesh 0 primitive 0 has 0 morph targets"},
    {"too_many_morphed_copies", manyMorphWeights(4100), "need more than 4096 morphed copies"},
    // nodes
    {"node_mesh_missing", ops(R"([{"op": "replace", "path": "/nodes/0/mesh", "value": 4}])"),
     "node 0 mesh refers to 4, which does not exist (there are 1)"},
    {"node_skin_missing", ops(R"([{"op": "add", "path": "/nodes/0/skin", "value": 2}])"),
     "node 0 skin refers to 2"},
    {"node_camera_missing", ops(R"([{"op": "add", "path": "/nodes/0/camera", "value": 1}])"),
     "node 0 camera refers to 1"},
    {"node_matrix_size", ops(R"([{"op": "add", "path": "/nodes/0/matrix", "value": [1, 0, 0]}])"),
     "node 0 matrix has 3 numbers, needs 16"},
    {"node_rotation_zero", ops(R"([{"op": "add", "path": "/nodes/0/rotation", "value": [0, 0, 0, 0]}])"),
     "node 0 rotation is not a valid quaternion"},
    {"node_transform_overflows",
     ops(R"([{"op": "add", "path": "/nodes/0/translation", "value": [1e300, 0, 0]}])"),
     "node 0 world transform is not finite"},
    {"node_child_missing", ops(R"([{"op": "add", "path": "/nodes/0/children", "value": [5]}])"),
     "node 0 child refers to 5"},
    {"node_own_child", ops(R"([{"op": "add", "path": "/nodes/0/children", "value": [0]}])"),
     "node 0 lists itself as a child (node loop)"},
    {"node_two_parents", ops(R"([{"op": "replace", "path": "/nodes", "value":
        [{"mesh": 0, "children": [2]}, {"children": [2]}, {}]},
        {"op": "replace", "path": "/scenes/0/nodes", "value": [0, 1]}])"),
     "node 2 has two parents (nodes 0 and 1)"},
    {"node_cycle",
     ops(R"([{"op": "replace", "path": "/nodes", "value": [{"mesh": 0, "children": [1]}, {"children": [0]}]}])"),
     "node 0 is part of a node loop (its ancestors form a cycle)"},
    {"node_too_deep", deepChain(70), "is nested deeper than 64 levels"},
    {"light_without_index",
     ops(R"([{"op": "add", "path": "/nodes/0/extensions", "value": {"KHR_lights_punctual": {}}}])"),
     "node 0 KHR_lights_punctual has no light index"},
    {"light_missing",
     ops(R"([{"op": "add", "path": "/nodes/0/extensions", "value": {"KHR_lights_punctual": {"light": 3}}}])"),
     "node 0 KHR_lights_punctual light refers to 3"},
    // scenes
    {"default_scene_missing", ops(R"([{"op": "replace", "path": "/scene", "value": 5}])"),
     "the default scene 5 does not exist (there are 1 scenes)"},
    {"scene_node_missing", ops(R"([{"op": "replace", "path": "/scenes/0/nodes", "value": [4]}])"),
     "scene 0 node refers to 4"},
    {"scene_node_not_root", ops(R"([{"op": "add", "path": "/nodes/-", "value": {}},
                                    {"op": "add", "path": "/nodes/0/children", "value": [1]},
                                    {"op": "replace", "path": "/scenes/0/nodes", "value": [0, 1]}])"),
     "scene 0 lists node 1, which is a child of node 0 (scene nodes must be roots)"},
    {"scene_node_twice", ops(R"([{"op": "replace", "path": "/scenes/0/nodes", "value": [0, 0]}])"),
     "scene 0 lists node 0 twice"},
    // materials, textures, skins, animations
    {"base_color_factor_size", ops(R"([{"op": "add", "path": "/materials", "value":
        [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1]}}]}])"),
     "Array length of `baseColorFactor` parameter in pbrMetallicRoughness must be 4, but got 2"},  // tinygltf's
    {"base_color_texture_missing", ops(R"([{"op": "add", "path": "/materials", "value":
        [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 2}}}]}])"),
     "material 0 baseColorTexture refers to 2"},
    {"texture_source_missing", ops(R"([{"op": "add", "path": "/textures", "value": [{"source": 3}]}])"),
     "texture 0 source refers to 3"},
    {"texture_sampler_missing", ops(R"([{"op": "add", "path": "/textures", "value": [{"sampler": 1}]}])"),
     "texture 0 sampler refers to 1"},
    {"skin_joint_missing",
     ops(R"([{"op": "add", "path": "/skins", "value": [{"joints": [7], "inverseBindMatrices": 0}]}])"),
     "skin 0 joint refers to 7"},
    {"skin_matrices_missing",
     ops(R"([{"op": "add", "path": "/skins", "value": [{"joints": [0], "inverseBindMatrices": 9}]}])"),
     "skin 0 inverseBindMatrices refers to 9"},
    {"animation_input_missing", ops(R"([{"op": "add", "path": "/animations", "value": [{
        "samplers": [{"input": 9, "output": 0}],
        "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]}])"),
     "animation 0 sampler input refers to 9"},
    {"animation_target_missing", ops(R"([{"op": "add", "path": "/animations", "value": [{
        "samplers": [{"input": 0, "output": 0}],
        "channels": [{"sampler": 0, "target": {"node": 9, "path": "translation"}}]}]}])"),
     "animation 0 channel target node refers to 9"},
};

class PatchedDocument : public testing::TestWithParam<PatchCase> {};

TEST_P(PatchedDocument, IsOneLineNamingFileAndReason) {
  const PatchCase& c = GetParam();
  std::string text = baseDocument(c.buffer).patch(c.patch).dump();
  // JSON cannot hold a number nlohmann would refuse to write; "@TEXT@" strings are written bare.
  for (std::size_t at; (at = text.find("\"@")) != std::string::npos;) {
    const std::size_t end = text.find("@\"", at + 2);
    text = text.substr(0, at) + text.substr(at + 2, end - at - 2) + text.substr(end + 2);
  }
  expectOneLineError(write(std::string(c.name) + ".gltf", text), c.reason);
}

INSTANTIATE_TEST_SUITE_P(Loader, PatchedDocument, testing::ValuesIn(kPatchCases),
                         [](const testing::TestParamInfo<PatchCase>& p) {
                           return std::string(p.param.name);
                         });

// --- Raw files: text, GLB containers, the file itself ----------------------------------------------------

struct RawCase {
  const char* name;  // the file name; its extension picks .gltf or .glb
  std::string bytes;
  const char* reason;
};

std::string le32(std::uint32_t v) {
  return std::string{char(v & 0xFF), char((v >> 8) & 0xFF), char((v >> 16) & 0xFF), char(v >> 24)};
}

/// A GLB: header (magic, version, declared length or the real one) and chunks as given.
std::string glb(const std::string& chunks, std::uint32_t version = 2, const char* magic = "glTF",
                std::int64_t declared = -1) {
  const std::uint32_t length = declared >= 0 ? std::uint32_t(declared) : std::uint32_t(12 + chunks.size());
  return std::string(magic, 4) + le32(version) + le32(length) + chunks;
}

std::string chunk(const std::string& data, std::uint32_t type, std::int64_t declared = -1) {
  return le32(declared >= 0 ? std::uint32_t(declared) : std::uint32_t(data.size())) + le32(type) + data;
}

constexpr std::uint32_t kJson = 0x4E4F534A, kBin = 0x004E4942;
const std::string kGlbJson = R"({"asset": {"version": "2.0"}})";  // 29 bytes: chunks end at byte 49

const RawCase kRawCases[] = {
    {"empty.gltf", "", "file is empty"},
    {"bom.gltf", "\xEF\xBB\xBF{}", "the JSON starts with a UTF-8 byte order mark, which glTF does not allow"},
    {"invalid_json.gltf", R"({"asset": )", "invalid JSON: "},
    {"root_not_object.gltf", "[1, 2]", "the JSON root is not an object"},
    {"asset_missing.gltf", "{}", "the required 'asset' object is missing"},
    {"glb_truncated_header.glb", std::string("glTF\x02\x00\x00\x00", 8),
     "truncated GLB header: the file has 8 bytes, the header needs 12"},
    {"glb_magic.glb", glb("", 2, "glXF"), "not a GLB file (the magic is not 'glTF')"},
    {"glb_version.glb", glb("", 1), "unsupported GLB container version 1 (expected 2)"},
    {"glb_length.glb", glb(chunk(kGlbJson, kJson), 2, "glTF", 99),
     "the GLB header declares 99 bytes but the file has 49"},
    {"glb_no_json_chunk.glb", glb(""), "the GLB file has no JSON chunk"},
    {"glb_first_chunk_binary.glb", glb(chunk(kGlbJson, kBin)),
     "the first GLB chunk must be JSON, found chunk type 0x004e4942"},
    {"glb_json_chunk_empty.glb", glb(chunk("", kJson)), "the GLB JSON chunk is empty"},
    {"glb_json_chunk_too_long.glb", glb(chunk(kGlbJson, kJson, 100)),
     "the GLB JSON chunk (100 bytes) runs past the end of the file"},
    {"glb_truncated_chunk_header.glb", glb(chunk(kGlbJson, kJson) + "abcd"),
     "truncated GLB chunk header at byte 49"},
    {"glb_bin_chunk_too_long.glb", glb(chunk(kGlbJson, kJson) + chunk("abcd", kBin, 100)),
     "the GLB chunk at byte 49 (100 bytes) runs past the end of the file"},
    {"glb_second_buffer_without_uri.glb",
     glb(chunk(R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4}, {"byteLength": 4}]})", kJson) +
         chunk("abcd", kBin)),
     "buffer 1 has no uri (only buffer 0 of a .glb may omit it)"},
};

class RawFile : public testing::TestWithParam<RawCase> {};

TEST_P(RawFile, IsOneLineNamingFileAndReason) {
  expectOneLineError(write(GetParam().name, GetParam().bytes), GetParam().reason);
}

INSTANTIATE_TEST_SUITE_P(Loader, RawFile, testing::ValuesIn(kRawCases),
                         [](const testing::TestParamInfo<RawCase>& p) {
                           return fs::path(p.param.name).stem().string();
                         });

TEST(LoaderErrors, MissingFile) {
  expectOneLineError((kOut / "does_not_exist.gltf").string(), "file not found");
}

TEST(LoaderErrors, DirectoryInsteadOfFile) {
  fs::create_directories(kOut / "folder.gltf");
  expectOneLineError((kOut / "folder.gltf").string(), "is a directory, not a file");
}

TEST(LoaderErrors, FileOverTheSizeLimit) {
  // A sparse file: 2 GiB + 1 byte of nothing, refused before it is read.
  const std::string path = write("too_large.glb", "");
  std::error_code ec;
  fs::resize_file(path, (std::uintmax_t(1) << 31) + 1, ec);
  if (ec) GTEST_SKIP() << "cannot make a sparse file in " << kOut << ": " << ec.message();
  expectOneLineError(path, "file is too large (2147483649 bytes; the limit is 2147483648)");
  fs::remove(path);
}

}  // namespace
}  // namespace lightlab
