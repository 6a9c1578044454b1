#include "gltf/conversion.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>

#include "error.hpp"
#include "gltf/common.hpp"
#include "gltf/image_decoding.hpp"
#include "gltf/primitive_conversion.hpp"

namespace lightlab::gltf {
namespace {

// Nodes with morph weights of their own each get a morphed copy of their mesh; this bounds the copies.
constexpr std::size_t kMaxMorphedVertices = std::size_t(1) << 24;
constexpr std::size_t kMaxMorphedCopies = 4096;

/// Builds the Scene from a validated model: images and materials, then every mesh at its own weights,
/// then the default scene's instances with the morphed copies their nodes' weights call for.
class SceneBuilder {
 public:
  SceneBuilder(LoadContext& context, ValidatedModel validated, std::vector<DecodedImage> images, Scene& scene)
      : m_context(context),
        m_path(context.path()),
        m_validated(std::move(validated)),
        m_images(std::move(images)),
        m_model(*m_validated.model),
        m_scene(scene) {}

  void run() {
    convertImages();
    convertMaterials();
    convertMeshes();
    buildInstances();
    dropUnusedMeshes();
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const { throw Error(m_path, reason); }
  void warn(const std::string& text) { m_scene.warnings.push_back(text); }

  void convertImages() {
    for (std::size_t i = 0; i < m_model.images.size(); ++i) {
      const auto& src = m_model.images[i];
      Image img;
      img.name = !src.name.empty() ? src.name : !src.uri.empty() ? src.uri : "image " + std::to_string(i);
      img.srgb = true;
      DecodedImage* decoded = i < m_images.size() ? &m_images[i] : nullptr;
      if (decoded && decoded->width > 0 && decoded->height > 0 &&
          decoded->rgba.size() == std::size_t(decoded->width) * std::size_t(decoded->height) * 4) {
        img.width = decoded->width;
        img.height = decoded->height;
        img.rgba = std::move(decoded->rgba);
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
      if (f.size() == 4) {
        const glm::vec4 given{float(f[0]), float(f[1]), float(f[2]), float(f[3])};
        // Outside 0..1 is invalid glTF; a negative factor would draw the surface pure black.
        mat.baseColorFactor = glm::clamp(given, 0.0f, 1.0f);
        if (mat.baseColorFactor != given)
          warn("material " + std::to_string(i) + " baseColorFactor is outside 0..1; clamped to 0..1");
      }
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
    m_context.report(LoadStage::Converting, 0.0);
    for (const auto& mesh : m_model.meshes) {
      for (const auto& prim : mesh.primitives) m_totalVertices += primitiveVertices(prim);
    }
    m_firstMesh.assign(m_model.meshes.size(), {});
    for (std::size_t m = 0; m < m_model.meshes.size(); ++m)
      m_firstMesh[m] = convertMesh(m, m_model.meshes[m].weights, true);
  }

  // What a primitive weighs in the conversion's progress: its vertex count, if it is drawn.
  std::size_t primitiveVertices(const tinygltf::Primitive& prim) const {
    const auto pos = prim.attributes.find("POSITION");
    if (!isTriangleMode(prim.mode) || pos == prim.attributes.end()) return 0;
    return m_validated.accessors[std::size_t(pos->second)].count;
  }

  // Converts glTF mesh `m` with its morph targets at `weights` (missing ones count as 0) and returns the
  // indices of the LightLab meshes made, one per drawn primitive.
  std::vector<int> convertMesh(std::size_t m, const std::vector<double>& weights, bool warnSkipped) {
    const auto& mesh = m_model.meshes[m];
    std::vector<int> made;
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const auto& prim = mesh.primitives[p];
      const std::string where = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
      if (!isTriangleMode(prim.mode)) {
        if (warnSkipped) warn(where + ": " + modeName(prim.mode) + " skipped (only triangles are drawn)");
        continue;
      }
      if (prim.attributes.find("POSITION") == prim.attributes.end()) {
        if (warnSkipped) warn(where + " has no POSITION; skipped");
        continue;
      }
      m_context.poll();
      const std::size_t n = primitiveVertices(prim);
      Mesh out = convertPrimitive(m_validated, prim, weights, where, {m_path, m_scene.warnings}, m_context);
      out.name =
          mesh.name.empty() ? where : mesh.name + (mesh.primitives.size() > 1 ? "#" + std::to_string(p) : "");
      made.push_back(int(m_scene.meshes.size()));
      m_scene.meshes.push_back(std::move(out));
      if (warnSkipped) {  // the mesh's own conversion, not a morphed copy
        m_doneVertices += n;
        m_context.report(LoadStage::Converting, 0.95 * double(m_doneVertices) / double(m_totalVertices));
      }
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

  std::vector<int> sceneRoots() const {
    if (!m_model.scenes.empty()) {
      const std::size_t s = m_model.defaultScene >= 0 ? std::size_t(m_model.defaultScene) : 0;
      return m_model.scenes[s].nodes;
    }
    std::vector<int> roots;
    for (std::size_t i = 0; i < m_model.nodes.size(); ++i) {
      if (m_validated.parent[i] == -1) roots.push_back(int(i));
    }
    return roots;
  }

  void buildInstances() {
    const std::vector<int> roots = sceneRoots();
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

  LoadContext& m_context;
  const std::string& m_path;
  ValidatedModel m_validated;          // owned: conversion moves its checked index lists out
  std::vector<DecodedImage> m_images;  // owned: their pixels move into the scene
  const tinygltf::Model& m_model;
  Scene& m_scene;
  std::size_t m_morphedVertices = 0;  // vertices in the copies made for node weights
  std::size_t m_morphedCopies = 0;    // and how many copies
  std::size_t m_totalVertices = 0;    // of the drawn primitives, for progress
  std::size_t m_doneVertices = 0;
  std::vector<std::vector<int>> m_firstMesh;  // glTF mesh -> its lightlab meshes at the mesh's weights
  // glTF mesh -> (node weights, its lightlab meshes at those weights), for nodes that set their own.
  std::map<std::size_t, std::map<std::vector<double>, std::vector<int>>> m_weightedMeshes;
};

}  // namespace

void convertModel(LoadContext& context, ValidatedModel validated, std::vector<DecodedImage> images,
                  Scene& scene) {
  SceneBuilder(context, std::move(validated), std::move(images), scene).run();
}

}  // namespace lightlab::gltf
