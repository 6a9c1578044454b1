#pragma once
// Internal to the render library: the checks of the file's container that tinygltf 2.7 skips, the GLB
// framing and the JSON's structure, before tinygltf parses it.
#include <string>
#include <vector>

#include "gltf/buffer_lengths.hpp"
#include "internal.hpp"

namespace lightlab::gltf {

/// Whether `bytes` are to be read as GLB: by extension or by magic.
bool isGlb(const std::string& path, const std::vector<unsigned char>& bytes);

/// Validates the GLB container strictly (tinygltf 2.7 ignores the version and a short declared length)
/// and returns the JSON chunk. Throws Error(path, reason).
std::string glbJson(const std::string& path, const std::vector<unsigned char>& bytes);

/// Structural checks tinygltf 2.7 skips: BOM, root/collection types, asset version, required extensions,
/// buffers' declared lengths against their data (gltf/buffer_lengths). Throws Error(path, reason);
/// returns warnings.
std::vector<std::string> checkJson(const std::string& path, const std::string& text, const BufferSources& buffers);

}  // namespace lightlab::gltf
