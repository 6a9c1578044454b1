// The loader's entry points and its order of steps: read the file (gltf/file_access), check the container
// (gltf/container), let tinygltf parse it with our file access and image decoder (gltf/image_decoding),
// predict the shading needs, validate (gltf/validation), convert (gltf/conversion).
#include "gltf_loader.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <new>
#include <string>
#include <vector>

#include "error.hpp"
#include "gltf/common.hpp"
#include "gltf/container.hpp"
#include "gltf/conversion.hpp"
#include "gltf/file_access.hpp"
#include "gltf/image_decoding.hpp"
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

/// Parses the checked file with tinygltf under the URI rule; warnings of the parse go to `warnings`.
void parseModel(const std::string& path, const std::vector<unsigned char>& bytes, bool binary,
                const std::string& json, const LoadOptions& options, tinygltf::Model& model,
                std::vector<std::string>& warnings) {
  gltf::FileAccess access = gltf::fileAccessFor(path, options.allowExternalUris);
  gltf::ImageDecoding images;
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
  // tinygltf 2.7 sometimes returns true with an error set (e.g. primitives without attributes).
  if (!ok || !err.empty()) {
    const std::string reason = oneLine(err);
    throw Error(path, reason.empty() ? "tinygltf could not parse the file" : reason);
  }
  if (!warn.empty()) warnings.push_back("tinygltf: " + oneLine(warn));
  warnings.insert(warnings.end(), images.warnings.begin(), images.warnings.end());
}

Scene loadGltfUnchecked(const std::string& path, const LoadOptions& options) {
  std::vector<unsigned char> bytes;
  std::string why;
  if (!gltf::readFileBytes(path, &bytes, &why)) throw Error(path, why);
  if (bytes.empty()) throw Error(path, "file is empty");
  const bool binary = gltf::isGlb(path, bytes);
  const std::string json = binary ? gltf::glbJson(path, bytes) : std::string(bytes.begin(), bytes.end());
  gltf::checkJson(path, json, binary);

  tinygltf::Model model;
  std::vector<std::string> warnings;
  parseModel(path, bytes, binary, json, options, model, warnings);
  if (options.onParsed) options.onParsed(predictShadingNeeds(model));

  Scene scene;
  scene.source = path;
  scene.warnings = std::move(warnings);
  gltf::convertModel(path, gltf::validateModel(path, model), scene);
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
