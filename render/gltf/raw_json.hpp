#pragma once
// Internal to the render library: checks of the raw JSON text and values that tinygltf 2.7 cannot be
// trusted with: nesting depth (it converts values recursively) and wrongly typed or out-of-range fields
// (it skips them silently). The depth is checked on the text by checkJsonBounds (json_bounds.hpp).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "internal.hpp"

namespace lightlab::gltf {

/// Deeper JSON is certainly not a real model, and tinygltf's recursion would overflow the stack.
constexpr int kMaxJsonDepth = 512;

/// Throws Error(path, reason) for a field tinygltf would skip or misread: a byte offset, length, stride
/// or count that is not a non-negative integer or is larger than any file this loader reads, a
/// reference that is not an index, a number array that is not one.
void checkRawFields(const std::string& path, const nlohmann::json& root);

}  // namespace lightlab::gltf
