// The loader's entry points and its order of steps: read the file (gltf/file_access), check the container
// (gltf/container), let tinygltf parse it with our file access and image decoder (gltf/image_decoding),
// predict the shading needs, validate (gltf/validation), check the budget (gltf/budget), convert
// (gltf/conversion). Each step adds what it will need to an estimate, so running out of memory says how
// much the load needed.
#include "gltf_loader.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstdint>
#include <new>
#include <string>
#include <vector>

#include "error.hpp"
#include "gltf/budget.hpp"
#include "gltf/common.hpp"
#include "gltf/container.hpp"
#include "gltf/conversion.hpp"
#include "gltf/file_access.hpp"
#include "gltf/image_decoding.hpp"
#include "gltf/lights.hpp"
#include "gltf/load_context.hpp"
#include "gltf/validation.hpp"

namespace lightlab {
namespace {

/// What the triangle primitives of `model` will need from the shader, read defensively (the references
/// are not validated yet); mirrors what the conversion of materials and meshes keeps.
std::vector<ShadingNeeds> predictShadingNeeds(const tinygltf::Model& model) {
  std::vector<ShadingNeeds> needs;
  for (const auto& mesh : model.meshes) {
    for (const auto& prim : mesh.primitives) {
      if (!gltf::isTriangleMode(prim.mode)) continue;
      const bool hasMaterial = prim.material >= 0 && std::size_t(prim.material) < model.materials.size();
      const tinygltf::Material* material =
          hasMaterial ? &model.materials[std::size_t(prim.material)] : nullptr;
      ShadingNeeds n;
      if (material != nullptr) {
        const int texture = material->pbrMetallicRoughness.baseColorTexture.index;
        n.texture = texture >= 0 && std::size_t(texture) < model.textures.size() &&
                    model.textures[std::size_t(texture)].source >= 0 &&
                    prim.attributes.count("TEXCOORD_0") > 0;
        n.doubleSided = material->doubleSided;
      }
      n.color = prim.attributes.count("COLOR_0") > 0;
      if (std::find(needs.begin(), needs.end(), n) == needs.end()) needs.push_back(n);
    }
  }
  return needs;
}

constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;

/// Parses the checked file with tinygltf under the URI rule and the texture budget; warnings of the
/// parse go to `warnings`, the decoded images to `images`.
void parseModel(const std::string& path, const std::vector<unsigned char>& bytes, bool binary,
                const std::string& json, const LoadOptions& options, tinygltf::Model& model,
                gltf::ImageDecoding& images, std::vector<std::string>& warnings) {
  gltf::FileAccess access = gltf::fileAccessFor(path, options.allowExternalUris);
  images.model = &model;
  tinygltf::TinyGLTF loader;
  gltf::setImageDecoder(loader, images);
  loader.SetFsCallbacks(gltf::fileCallbacks(access));
  std::string err, warn;
  const bool ok = binary
                      ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                    static_cast<unsigned int>(bytes.size()), access.baseDir)
                      : loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                                   static_cast<unsigned int>(json.size()), access.baseDir);
  if (!access.refusedUris.empty()) throw Error(path, access.refusedUris.front());
  const std::string overBudget =
      gltf::checkTextureBudget(images, std::uint64_t(std::max(options.budget.textureMB, 0)) * kMiB);
  if (!overBudget.empty()) throw Error(path, overBudget);
  // tinygltf 2.7 sometimes returns true with an error set (e.g. primitives without attributes).
  if (!ok || !err.empty()) {
    const std::string reason = oneLine(err);
    throw Error(path, reason.empty() ? "tinygltf could not parse the file" : reason);
  }
  if (!warn.empty()) warnings.push_back("tinygltf: " + oneLine(warn));
}

// `needBytes` is the estimate of what the load takes, raised as each step learns more.
Scene loadGltfUnchecked(const std::string& path, const LoadOptions& options, std::uint64_t& needBytes) {
  gltf::LoadContext context(path, options);
  context.report(gltf::LoadStage::Parsing, 0.0);
  std::vector<unsigned char> bytes;
  std::string why;
  if (!gltf::readFileBytes(path, &bytes, &why)) throw Error(path, why);
  context.report(gltf::LoadStage::Parsing, 0.1);
  if (bytes.empty()) throw Error(path, "file is empty");
  // The bytes, their JSON text and its parsed trees.
  needBytes = 8 * std::uint64_t(bytes.size());
  const bool binary = gltf::isGlb(path, bytes);
  std::string json = binary ? gltf::glbJson(path, bytes) : std::string(bytes.begin(), bytes.end());
  const gltf::FileAccess access = gltf::fileAccessFor(path, options.allowExternalUris);
  gltf::BufferSources buffers{binary, binary ? gltf::glbBinChunkBytes(bytes) : std::nullopt, &access};
  std::vector<std::string> warnings = gltf::checkJson(path, json, buffers);

  tinygltf::Model model;
  gltf::ImageDecoding images;
  context.report(gltf::LoadStage::Parsing, 0.15);
  parseModel(path, bytes, binary, json, options, model, images, warnings);
  // tinygltf holds its own copy of everything now: the file's bytes go before the meshes are made, so
  // the load's peak is one copy of the file lower (the editor holds its current scene meanwhile).
  std::vector<unsigned char>().swap(bytes);
  std::string().swap(json);
  needBytes += images.decodedBytes;
  context.report(gltf::LoadStage::Parsing, 0.5);
  if (options.onParsed) options.onParsed(predictShadingNeeds(model));
  gltf::decodePendingImages(images, context);
  warnings.insert(warnings.end(), images.warnings.begin(), images.warnings.end());

  Scene scene;
  scene.source = path;
  scene.warnings = std::move(warnings);
  gltf::ValidatedModel validated = gltf::validateModel(model, context);
  const MeshCost cost = gltf::meshCost(validated);
  needBytes += gltf::costBytes(cost);
  checkLoadBudget(path, cost, options.budget);
  gltf::convertModel(context, std::move(validated), std::move(images.images), scene);
  gltf::importLights(model, scene);
  rescaleTinyMeshes(scene);
  scene.bounds = computeWorldBounds(scene);
  if (scene.triangleCount() == 0) scene.warnings.push_back("the scene has no triangles to draw");
  context.report(gltf::LoadStage::Converting, 1.0);
  return scene;
}

}  // namespace

Scene loadGltf(const std::string& path, const LoadOptions& options) {
  std::uint64_t needBytes = 0;
  try {
    return loadGltfUnchecked(path, options, needBytes);
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw Error(path, "out of memory while loading (about " + std::to_string((needBytes + kMiB - 1) / kMiB) +
                          " MB needed)");
  } catch (const std::exception& e) {
    throw Error(path, oneLine(e.what()));
  }
}

}  // namespace lightlab
