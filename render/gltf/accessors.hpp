#pragma once
// Internal to the render library: reading accessor data as floats or indices, through views whose byte
// ranges validation has checked.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "internal.hpp"

namespace lightlab::gltf {

/// An accessor resolved to bytes, every range of it checked to lie inside its buffer.
struct AccessorView {
  const unsigned char* data = nullptr;  // element 0; null without a bufferView (all zeros)
  std::size_t stride = 0;               // bytes from one element to the next
  std::size_t count = 0;
  int componentType = 0;
  int components = 0;  // per element
  bool normalized = false;
  // Sparse substitution, applied on top of the elements when sparseCount > 0.
  std::size_t sparseCount = 0;
  const unsigned char* sparseIndices = nullptr;
  int sparseIndexType = 0;
  const unsigned char* sparseValues = nullptr;  // tightly packed elements
  std::size_t sparseValueStride = 0;
};

/// Where a decoding failure is reported: the file and the accessor's label.
struct AccessorContext {
  const std::string& path;
  const std::string& label;
};

std::uint32_t readUint(const unsigned char* p, int componentType);
float readComponent(const unsigned char* p, int componentType, bool normalized);

/// The sparse indices of `view`; throws Error unless they are strictly increasing and below the count.
/// They are data, not ranges, so they are checked where they are applied.
std::vector<std::uint32_t> sparseIndices(const AccessorView& view, const AccessorContext& where);

/// Reads `view` as floats into out[count * components], sparse substitution applied. Only for
/// non-matrix types and float matrices (which have no column padding).
void readFloatsInto(const AccessorView& view, float* out, const AccessorContext& where);
std::vector<float> readFloats(const AccessorView& view, const AccessorContext& where);

/// Reads an index accessor (SCALAR, unsigned, tightly packed), sparse substitution applied.
std::vector<std::uint32_t> readIndexValues(const AccessorView& view, const AccessorContext& where);

}  // namespace lightlab::gltf
