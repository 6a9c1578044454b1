#pragma once
// The bounds every JSON text LightLab reads is held to before any parser sees it: its size and how deep
// its arrays and objects nest. Parsers (nlohmann's tree with a callback, tinygltf's recursive conversion)
// spend memory and stack on each level: a megabyte of '[' took gigabytes and half a minute.
#include <cstdint>
#include <string>
#include <string_view>

namespace lightlab {

/// Throws Error(source, reason) if `text` holds more than `maxBytes` bytes or its arrays and objects
/// nest deeper than `maxDepth` levels. A linear scan that skips strings (with their escapes) and stops at
/// the first level past the bound, so an unterminated or megabytes-deep text is refused in milliseconds.
void checkJsonBounds(const std::string& source, std::string_view text, int maxDepth, std::uint64_t maxBytes);

}  // namespace lightlab
