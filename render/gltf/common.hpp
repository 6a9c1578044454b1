#pragma once
// Internal to the render library: glTF enum sizes and names, and the message helpers the loader's
// steps share.
#include <tiny_gltf.h>

#include <cstdint>
#include <string>

#include "internal.hpp"
#include "quote.hpp"  // oneLine and quote, for the loader's messages

namespace lightlab::gltf {

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

std::string formatNumber(double v);

/// Bytes of one component; 0 for anything glTF 2.0 accessors may not use (including INT).
int componentSize(int componentType);
/// Components of one element; 0 for an unknown type.
int componentCount(int type);
/// Bytes of one element, with the spec's padding of 1- and 2-byte matrix columns to 4 bytes.
std::uint64_t elementSize(int componentType, int type);

std::string typeName(int type);
std::string componentName(int componentType);
std::string modeName(int mode);
bool isTriangleMode(int mode);

/// The little-endian 32-bit word at p (a GLB header or chunk field).
inline std::uint32_t readLe32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

/// a + b * c <= limit without overflowing 64 bits.
bool fitsIn(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t limit);

}  // namespace lightlab::gltf
