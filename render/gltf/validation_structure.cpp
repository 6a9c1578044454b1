// The checks of meshes, nodes, scenes and the references between them.
#include <cmath>
#include <set>
#include <utility>

#include "gltf/common.hpp"
#include "gltf/validation_steps.hpp"

namespace lightlab::gltf {
namespace {

// Deeper hierarchies are almost certainly malformed and would make a recursive consumer overflow.
constexpr int kMaxNodeDepth = 64;

/// Checks the attributes of mesh m primitive p and returns their common count.
std::size_t checkAttributes(const Validation& v, const tinygltf::Primitive& prim, std::size_t m,
                            std::size_t p, const std::string& where) {
  std::string firstName;
  std::size_t firstCount = 0;
  const auto pos = prim.attributes.find("POSITION");
  if (pos != prim.attributes.end()) {
    v.checkIndex(pos->second, v.model.accessors.size(), "POSITION " + where, false);
    firstName = "POSITION";
    firstCount = v.model.accessors[std::size_t(pos->second)].count;
  }
  for (const auto& [name, accIndex] : prim.attributes) {
    v.checkIndex(accIndex, v.model.accessors.size(), name + " " + where, false);
    checkAttributeFormat(v, name, std::size_t(accIndex), where);
    const std::size_t count = v.model.accessors[std::size_t(accIndex)].count;
    if (firstName.empty()) {
      firstName = name;
      firstCount = count;
    } else if (count != firstCount) {
      v.fail("mesh " + std::to_string(m) + " primitive " + std::to_string(p) + ": " + name + " (accessor " +
             std::to_string(accIndex) + ") has " + std::to_string(count) + " elements but " + firstName +
             " has " + std::to_string(firstCount) +
             "; all attributes of a primitive must have the same count");
    }
    if (name == "TANGENT") checkTangentSigns(v, std::size_t(accIndex), where);
  }
  return firstCount;
}

void checkIndices(const Validation& v, const tinygltf::Primitive& prim, std::size_t vertexCount,
                  const std::string& where) {
  v.checkIndex(prim.indices, v.model.accessors.size(), "indices " + where, false);
  const auto index = std::size_t(prim.indices);
  const auto& acc = v.model.accessors[index];
  if (acc.type != TINYGLTF_TYPE_SCALAR || acc.normalized ||
      (acc.componentType != kUnsignedByte && acc.componentType != kUnsignedShort &&
       acc.componentType != kUnsignedInt)) {
    v.fail(v.out.accessorLabel(index) + " is " + typeName(acc.type) + " " + componentName(acc.componentType) +
           "; indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  if (acc.bufferView >= 0 && v.model.bufferViews[std::size_t(acc.bufferView)].byteStride != 0) {
    v.fail(v.out.accessorLabel(index) + ": bufferView " + std::to_string(acc.bufferView) +
           " has a byteStride, which index data must not have");
  }
  checkIndexValues(v, index, vertexCount, where);
}

void checkTargets(const Validation& v, const tinygltf::Primitive& prim, std::size_t vertexCount,
                  const std::string& where) {
  for (std::size_t t = 0; t < prim.targets.size(); ++t) {
    for (const auto& [name, accIndex] : prim.targets[t]) {
      const std::string what = name + " of morph target " + std::to_string(t) + " " + where;
      v.checkIndex(accIndex, v.model.accessors.size(), what, false);
      const auto& acc = v.model.accessors[std::size_t(accIndex)];
      if ((name == "POSITION" || name == "NORMAL" || name == "TANGENT") &&
          (acc.type != TINYGLTF_TYPE_VEC3 || acc.componentType != kFloat)) {
        v.fail(v.out.accessorLabel(std::size_t(accIndex)) + " is " + typeName(acc.type) + " " +
               componentName(acc.componentType) + ", must be VEC3 FLOAT");
      }
      if (acc.count != vertexCount) {
        v.fail(v.out.accessorLabel(std::size_t(accIndex)) + " has " + std::to_string(acc.count) +
               " elements but the primitive has " + std::to_string(vertexCount) + " vertices");
      }
    }
  }
}

void checkNumbers(const Validation& v, const std::vector<double>& values, std::size_t expected,
                  const std::string& what) {
  if (!values.empty() && values.size() != expected) {
    v.fail(what + " has " + std::to_string(values.size()) + " numbers, needs " + std::to_string(expected));
  }
  for (double x : values) {
    if (!std::isfinite(x)) v.fail(what + " contains a non-finite value");
  }
}

void checkNodeWeights(const Validation& v, const tinygltf::Node& node, const std::string& label) {
  if (node.mesh < 0) v.fail(label + " has morph weights but no mesh");
  const auto& prims = v.model.meshes[std::size_t(node.mesh)].primitives;
  for (std::size_t p = 0; p < prims.size(); ++p) {
    if (prims[p].targets.size() != node.weights.size()) {
      v.fail(label + " has " + std::to_string(node.weights.size()) + " morph weights but mesh " +
             std::to_string(node.mesh) + " primitive " + std::to_string(p) + " has " +
             std::to_string(prims[p].targets.size()) + " morph targets");
    }
  }
  checkNumbers(v, node.weights, node.weights.size(), label + " morph weights");
}

/// Checks node i's own fields and records it as its children's parent.
void checkNode(const Validation& v, std::size_t i) {
  const auto& node = v.model.nodes[i];
  const std::string label = "node " + std::to_string(i);
  v.checkIndex(node.mesh, v.model.meshes.size(), label + " mesh", true);
  v.checkIndex(node.skin, v.model.skins.size(), label + " skin", true);
  v.checkIndex(node.camera, v.model.cameras.size(), label + " camera", true);
  checkNumbers(v, node.matrix, 16, label + " matrix");
  checkNumbers(v, node.translation, 3, label + " translation");
  checkNumbers(v, node.rotation, 4, label + " rotation");
  checkNumbers(v, node.scale, 3, label + " scale");
  if (!node.weights.empty()) checkNodeWeights(v, node, label);
  for (int child : node.children) {
    v.checkIndex(child, v.model.nodes.size(), label + " child", false);
    if (std::size_t(child) == i) v.fail(label + " lists itself as a child (node loop)");
    int& parent = v.out.parent[std::size_t(child)];
    if (parent != -1) {
      v.fail("node " + std::to_string(child) + " has two parents (nodes " + std::to_string(parent) + " and " +
             std::to_string(i) + ")");
    }
    parent = int(i);
  }
  const auto light = node.extensions.find("KHR_lights_punctual");
  if (light != node.extensions.end()) {
    const tinygltf::Value& value = light->second;
    if (!value.IsObject() || !value.Has("light") || !value.Get("light").IsNumber()) {
      v.fail(label + " KHR_lights_punctual has no light index");
    }
    v.checkIndex(value.Get("light").GetNumberAsInt(), v.model.lights.size(),
                 label + " KHR_lights_punctual light", false);
  }
}

}  // namespace

void checkMeshes(const Validation& v) {
  for (std::size_t m = 0; m < v.model.meshes.size(); ++m) {
    const auto& mesh = v.model.meshes[m];
    if (mesh.primitives.empty()) v.fail("mesh " + std::to_string(m) + " has no primitives");
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const auto& prim = mesh.primitives[p];
      const std::string where = "of mesh " + std::to_string(m) + " primitive " + std::to_string(p);
      if (prim.attributes.empty())
        v.fail("primitive " + std::to_string(p) + " of mesh " + std::to_string(m) + " has no attributes");
      if (prim.mode < 0 || prim.mode > 6)
        v.fail("mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " has invalid " +
               modeName(prim.mode));
      v.checkIndex(prim.material, v.model.materials.size(),
                   "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " material", true);
      const std::size_t vertexCount = checkAttributes(v, prim, m, p, where);
      if (prim.indices != -1) checkIndices(v, prim, vertexCount, where);
      if (!mesh.weights.empty() && mesh.weights.size() != prim.targets.size()) {
        v.fail("mesh " + std::to_string(m) + " has " + std::to_string(mesh.weights.size()) +
               " weights but primitive " + std::to_string(p) + " has " + std::to_string(prim.targets.size()) +
               " morph targets");
      }
      checkTargets(v, prim, vertexCount, where);
    }
  }
}

void checkNodes(const Validation& v) {
  const std::size_t n = v.model.nodes.size();
  v.out.parent.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) checkNode(v, i);
  // With at most one parent each, a node not reachable from a root hangs off a cycle.
  std::vector<bool> reached(n, false);
  std::vector<std::pair<int, int>> stack;
  for (std::size_t i = 0; i < n; ++i) {
    if (v.out.parent[i] == -1) stack.emplace_back(int(i), 1);
  }
  while (!stack.empty()) {
    const auto [node, depth] = stack.back();
    stack.pop_back();
    reached[std::size_t(node)] = true;
    if (depth > kMaxNodeDepth) {
      v.fail("node " + std::to_string(node) + " is nested deeper than " + std::to_string(kMaxNodeDepth) +
             " levels");
    }
    for (int child : v.model.nodes[std::size_t(node)].children) stack.emplace_back(child, depth + 1);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!reached[i])
      v.fail("node " + std::to_string(i) + " is part of a node loop (its ancestors form a cycle)");
  }
}

void checkScenes(const Validation& v) {
  const int def = v.model.defaultScene;
  if (def != -1 && (def < 0 || std::size_t(def) >= v.model.scenes.size())) {
    v.fail("the default scene " + std::to_string(def) + " does not exist (there are " +
           std::to_string(v.model.scenes.size()) + " scenes)");
  }
  for (std::size_t s = 0; s < v.model.scenes.size(); ++s) {
    std::set<int> seen;
    for (int node : v.model.scenes[s].nodes) {
      v.checkIndex(node, v.model.nodes.size(), "scene " + std::to_string(s) + " node", false);
      const int parent = v.out.parent[std::size_t(node)];
      if (parent != -1) {
        v.fail("scene " + std::to_string(s) + " lists node " + std::to_string(node) +
               ", which is a child of node " + std::to_string(parent) + " (scene nodes must be roots)");
      }
      if (!seen.insert(node).second)
        v.fail("scene " + std::to_string(s) + " lists node " + std::to_string(node) + " twice");
    }
  }
}

void checkOtherReferences(const Validation& v) {
  const tinygltf::Model& model = v.model;
  const auto texInfo = [&](int index, const std::string& what) {
    v.checkIndex(index, model.textures.size(), what, true);
  };
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const auto& mat = model.materials[i];
    const std::string label = "material " + std::to_string(i);
    checkNumbers(v, mat.pbrMetallicRoughness.baseColorFactor, 4, label + " baseColorFactor");
    texInfo(mat.pbrMetallicRoughness.baseColorTexture.index, label + " baseColorTexture");
    texInfo(mat.pbrMetallicRoughness.metallicRoughnessTexture.index, label + " metallicRoughnessTexture");
    texInfo(mat.normalTexture.index, label + " normalTexture");
    texInfo(mat.occlusionTexture.index, label + " occlusionTexture");
    texInfo(mat.emissiveTexture.index, label + " emissiveTexture");
  }
  for (std::size_t i = 0; i < model.textures.size(); ++i) {
    const std::string label = "texture " + std::to_string(i);
    v.checkIndex(model.textures[i].source, model.images.size(), label + " source", true);
    v.checkIndex(model.textures[i].sampler, model.samplers.size(), label + " sampler", true);
  }
  for (std::size_t i = 0; i < model.skins.size(); ++i) {
    const auto& skin = model.skins[i];
    const std::string label = "skin " + std::to_string(i);
    v.checkIndex(skin.inverseBindMatrices, model.accessors.size(), label + " inverseBindMatrices", true);
    v.checkIndex(skin.skeleton, model.nodes.size(), label + " skeleton", true);
    for (int joint : skin.joints) v.checkIndex(joint, model.nodes.size(), label + " joint", false);
  }
  for (std::size_t a = 0; a < model.animations.size(); ++a) {
    const auto& anim = model.animations[a];
    const std::string label = "animation " + std::to_string(a);
    for (const auto& sampler : anim.samplers) {
      v.checkIndex(sampler.input, model.accessors.size(), label + " sampler input", false);
      v.checkIndex(sampler.output, model.accessors.size(), label + " sampler output", false);
    }
    for (const auto& channel : anim.channels) {
      v.checkIndex(channel.sampler, anim.samplers.size(), label + " channel sampler", false);
      v.checkIndex(channel.target_node, model.nodes.size(), label + " channel target node", true);
    }
  }
}

}  // namespace lightlab::gltf
