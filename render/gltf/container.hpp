#pragma once
// Internal to the render library: the checks of the file's container that tinygltf 2.7 skips, the GLB
// framing and the JSON's structure, before tinygltf parses it.
#include <string>
#include <vector>

#include "internal.hpp"

namespace lightlab::gltf {

/// Whether `bytes` are to be read as GLB: by extension or by magic.
bool isGlb(const std::string& path, const std::vector<unsigned char>& bytes);

/// Validates the GLB container strictly (tinygltf 2.7 ignores the version and a short declared length)
/// and returns the JSON chunk. Throws Error(path, reason).
std::string glbJson(const std::string& path, const std::vector<unsigned char>& bytes);

/// Structural checks tinygltf 2.7 skips: BOM, root/collection types, asset version, required extensions.
/// Throws Error(path, reason).
void checkJson(const std::string& path, const std::string& text, bool binary);

}  // namespace lightlab::gltf
