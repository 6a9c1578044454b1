#include "gltf/accessors.hpp"

#include <algorithm>
#include <cstring>

#include "error.hpp"
#include "gltf/common.hpp"

namespace lightlab::gltf {

std::uint32_t readUint(const unsigned char* p, int componentType) {
  switch (componentType) {
    case kUnsignedByte:
      return p[0];
    case kUnsignedShort: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

float readComponent(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case kFloat: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case kUnsignedByte:
      return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case kByte: {
      const auto v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case kUnsignedShort: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case kShort: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case kUnsignedInt: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    default:
      return 0.0f;
  }
}

std::vector<std::uint32_t> sparseIndices(const AccessorView& view, const AccessorContext& where) {
  const int ct = view.sparseIndexType;
  const std::size_t size = std::size_t(componentSize(ct));
  std::vector<std::uint32_t> out(view.sparseCount);
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = readUint(view.sparseIndices + k * size, ct);
    if (out[k] >= view.count) {
      throw Error(where.path, where.label + " sparse index " + std::to_string(out[k]) +
                                  " is not below its count " + std::to_string(view.count));
    }
    if (k > 0 && out[k] <= out[k - 1])
      throw Error(where.path, where.label + " sparse indices are not strictly increasing");
  }
  return out;
}

void readFloatsInto(const AccessorView& view, float* out, const AccessorContext& where) {
  const std::size_t nc = std::size_t(view.components);
  const std::size_t cs = std::size_t(componentSize(view.componentType));
  if (!view.data) {
    std::fill(out, out + view.count * nc, 0.0f);
  } else if (view.componentType == kFloat) {
    // Plain floats (every POSITION and NORMAL): copied as bytes, the bulk of a large model's load.
    const std::size_t bytes = nc * sizeof(float);
    if (view.stride == bytes) {
      std::memcpy(out, view.data, view.count * bytes);
    } else {
      for (std::size_t e = 0; e < view.count; ++e)
        std::memcpy(&out[e * nc], view.data + e * view.stride, bytes);
    }
  } else {
    for (std::size_t e = 0; e < view.count; ++e) {
      for (std::size_t c = 0; c < nc; ++c) {
        out[e * nc + c] =
            readComponent(view.data + e * view.stride + c * cs, view.componentType, view.normalized);
      }
    }
  }
  if (view.sparseCount == 0) return;
  const std::vector<std::uint32_t> idx = sparseIndices(view, where);
  for (std::size_t k = 0; k < idx.size(); ++k) {
    for (std::size_t c = 0; c < nc; ++c) {
      out[idx[k] * nc + c] = readComponent(view.sparseValues + k * view.sparseValueStride + c * cs,
                                           view.componentType, view.normalized);
    }
  }
}

std::vector<float> readFloats(const AccessorView& view, const AccessorContext& where) {
  std::vector<float> out(view.count * std::size_t(view.components));
  readFloatsInto(view, out.data(), where);
  return out;
}

std::vector<std::uint32_t> readIndexValues(const AccessorView& view, const AccessorContext& where) {
  const int ct = view.componentType;
  const std::size_t cs = std::size_t(componentSize(ct));
  std::vector<std::uint32_t> out(view.count, 0);
  if (view.data) {
    if (ct == kUnsignedInt)  // index views have no byteStride
      std::memcpy(out.data(), view.data, view.count * sizeof(std::uint32_t));
    else
      for (std::size_t e = 0; e < view.count; ++e) out[e] = readUint(view.data + e * cs, ct);
  }
  if (view.sparseCount == 0) return out;
  const std::vector<std::uint32_t> idx = sparseIndices(view, where);
  for (std::size_t k = 0; k < idx.size(); ++k) out[idx[k]] = readUint(view.sparseValues + k * cs, ct);
  return out;
}

}  // namespace lightlab::gltf
