#pragma once
// Internal to the render library: a validated model to LightLab's Scene.
#include <string>

#include "gltf/image_codecs.hpp"
#include "gltf/load_context.hpp"
#include "gltf/validation.hpp"
#include "internal.hpp"
#include "scene.hpp"

namespace lightlab::gltf {

/// Converts `validated` (consumed: its checked index lists move into the meshes) and the decoded
/// `images` (by image index; consumed) into `scene`'s images, materials, meshes and instances of the
/// default scene, appending warnings. Throws Error(path, reason) for what only conversion shows (see
/// ValidatedModel), LoadCancelled once the context's flag is set.
void convertModel(LoadContext& context, ValidatedModel validated, std::vector<DecodedImage> images,
                  Scene& scene);

}  // namespace lightlab::gltf
