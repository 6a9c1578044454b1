// The checks of buffers, accessors and the values they hold.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "gltf/common.hpp"
#include "gltf/validation_steps.hpp"

namespace lightlab::gltf {
namespace {

// An accessor without a bufferView is all zeros, so nothing in the file bounds its count.
constexpr std::uint64_t kMaxImplicitBytes = std::uint64_t(1) << 26;

const unsigned char* viewData(const tinygltf::Model& model, int viewIndex) {
  const auto& view = model.bufferViews[std::size_t(viewIndex)];
  return model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset;
}

void checkAccessorRange(const Validation& v, const tinygltf::Accessor& acc, const std::string& label,
                        std::uint64_t elem, int cs) {
  if (acc.bufferView == -1) {
    if (!fitsIn(0, acc.count, elem, kMaxImplicitBytes)) {
      v.fail(label + " has no bufferView and declares " + std::to_string(acc.count) + " elements of " +
             std::to_string(elem) + " bytes (the limit for implicit zeros is " +
             std::to_string(kMaxImplicitBytes) + " bytes)");
    }
    return;
  }
  v.checkIndex(acc.bufferView, v.model.bufferViews.size(), label + " bufferView", false);
  const auto& view = v.model.bufferViews[std::size_t(acc.bufferView)];
  const std::uint64_t stride = view.byteStride ? view.byteStride : elem;
  if (stride < elem) {
    v.fail(label + " element is " + std::to_string(elem) + " bytes but bufferView " +
           std::to_string(acc.bufferView) + " has byteStride " + std::to_string(stride));
  }
  if (stride % std::uint64_t(cs) != 0 || (view.byteOffset + acc.byteOffset) % std::size_t(cs) != 0) {
    v.fail(label + " is not aligned to its " + std::to_string(cs) + "-byte components in bufferView " +
           std::to_string(acc.bufferView));
  }
  if (!fitsIn(acc.byteOffset + elem, acc.count - 1, stride, view.byteLength)) {
    // Report the need only when it is representable; a huge count just "does not fit".
    std::string need = "more than 2^64";
    if (fitsIn(acc.byteOffset + elem, acc.count - 1, stride, std::numeric_limits<std::uint64_t>::max())) {
      need = std::to_string(acc.byteOffset + elem + (acc.count - 1) * stride);
    }
    v.fail(label + " needs " + need + " bytes (offset " + std::to_string(acc.byteOffset) + ", " +
           std::to_string(acc.count) + " elements, stride " + std::to_string(stride) + ") but bufferView " +
           std::to_string(acc.bufferView) + " holds " + std::to_string(view.byteLength));
  }
}

void checkSparse(const Validation& v, std::size_t i) {
  const auto& acc = v.model.accessors[i];
  const auto& sparse = acc.sparse;
  const std::string label = v.out.accessorLabel(i) + " sparse";
  if (sparse.count < 1 || std::uint64_t(sparse.count) > acc.count) {
    v.fail(label + " count " + std::to_string(sparse.count) + " must be in 1.." + std::to_string(acc.count));
  }
  const auto count = std::uint64_t(sparse.count);
  v.checkIndex(sparse.indices.bufferView, v.model.bufferViews.size(), label + " indices bufferView", false);
  v.checkIndex(sparse.values.bufferView, v.model.bufferViews.size(), label + " values bufferView", false);
  const int ict = sparse.indices.componentType;
  if (ict != kUnsignedByte && ict != kUnsignedShort && ict != kUnsignedInt) {
    v.fail(label + " indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not " +
           componentName(ict));
  }
  struct Part {
    const char* name;
    int view;
    int offset;
    std::uint64_t elem;
  };
  const Part parts[] = {
      {"indices", sparse.indices.bufferView, sparse.indices.byteOffset, std::uint64_t(componentSize(ict))},
      {"values", sparse.values.bufferView, sparse.values.byteOffset,
       elementSize(acc.componentType, acc.type)}};
  for (const Part& part : parts) {
    const auto& view = v.model.bufferViews[std::size_t(part.view)];
    if (part.offset < 0) v.fail(label + " " + part.name + " byteOffset is negative");
    if (view.byteStride != 0) {
      v.fail(label + " " + part.name + " bufferView " + std::to_string(part.view) +
             " must not have a byteStride");
    }
    if (!fitsIn(std::uint64_t(part.offset), count, part.elem, view.byteLength)) {
      v.fail(label + " " + part.name + " need " +
             std::to_string(std::uint64_t(part.offset) + count * part.elem) + " bytes but bufferView " +
             std::to_string(part.view) + " holds " + std::to_string(view.byteLength));
    }
  }
}

// Only after the checks above: every range the view describes lies inside its buffer.
AccessorView makeView(const tinygltf::Model& model, const tinygltf::Accessor& acc) {
  AccessorView view;
  const std::size_t elem = std::size_t(elementSize(acc.componentType, acc.type));
  if (acc.bufferView >= 0) {
    const std::size_t byteStride = model.bufferViews[std::size_t(acc.bufferView)].byteStride;
    view.data = viewData(model, acc.bufferView) + acc.byteOffset;
    view.stride = byteStride ? byteStride : elem;
  }
  view.count = acc.count;
  view.componentType = acc.componentType;
  view.components = componentCount(acc.type);
  view.normalized = acc.normalized;
  if (acc.sparse.isSparse) {
    const auto& sp = acc.sparse;
    view.sparseCount = std::size_t(sp.count);
    view.sparseIndices = viewData(model, sp.indices.bufferView) + sp.indices.byteOffset;
    view.sparseIndexType = sp.indices.componentType;
    view.sparseValues = viewData(model, sp.values.bufferView) + sp.values.byteOffset;
    view.sparseValueStride = elem;
  }
  return view;
}

}  // namespace

void checkBufferViews(const Validation& v) {
  for (std::size_t i = 0; i < v.model.bufferViews.size(); ++i) {
    const auto& view = v.model.bufferViews[i];
    const std::string label = "bufferView " + std::to_string(i);
    v.checkIndex(view.buffer, v.model.buffers.size(), label + " buffer", false);
    const std::size_t bufferSize = v.model.buffers[std::size_t(view.buffer)].data.size();
    if (view.byteLength == 0) v.fail(label + " has byteLength 0");
    if (!fitsIn(view.byteOffset, view.byteLength, 1, bufferSize)) {
      v.fail(label + " (offset " + std::to_string(view.byteOffset) + ", length " +
             std::to_string(view.byteLength) + ") does not fit buffer " + std::to_string(view.buffer) + " (" +
             std::to_string(bufferSize) + " bytes)");
    }
    if (view.byteStride == 0) continue;
    if (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0) {
      v.fail(label + " byteStride " + std::to_string(view.byteStride) + " must be a multiple of 4 in 4..252");
    }
    if (view.byteStride > view.byteLength) {
      v.fail(label + " byteStride " + std::to_string(view.byteStride) + " is greater than its byteLength " +
             std::to_string(view.byteLength));
    }
    if (view.target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER) {
      v.fail(label + " holds indices (ELEMENT_ARRAY_BUFFER) but has byteStride " +
             std::to_string(view.byteStride) + "; index views must be tightly packed");
    }
  }
}

void checkAccessors(const Validation& v) {
  v.out.accessors.reserve(v.model.accessors.size());
  for (std::size_t i = 0; i < v.model.accessors.size(); ++i) {
    const auto& acc = v.model.accessors[i];
    const std::string label = v.out.accessorLabel(i);
    const int cs = componentSize(acc.componentType);
    if (cs == 0) v.fail(label + " has invalid componentType " + componentName(acc.componentType));
    if (componentCount(acc.type) == 0) v.fail(label + " has invalid type " + std::to_string(acc.type));
    if (acc.count == 0) v.fail(label + " has count 0");
    if (acc.normalized && (acc.componentType == kFloat || acc.componentType == kUnsignedInt)) {
      v.fail(label + " is normalized, which " + componentName(acc.componentType) + " cannot be");
    }
    if (acc.byteOffset % std::size_t(cs) != 0) {
      v.fail(label + " byteOffset " + std::to_string(acc.byteOffset) +
             " is not a multiple of its component size " + std::to_string(cs));
    }
    checkAccessorRange(v, acc, label, elementSize(acc.componentType, acc.type), cs);
    if (acc.sparse.isSparse) checkSparse(v, i);
    v.out.accessors.push_back(makeView(v.model, acc));
  }
}

void checkAttributeFormat(const Validation& v, const std::string& name, std::size_t accIndex,
                          const std::string& where) {
  const auto& acc = v.model.accessors[accIndex];
  const int ct = acc.componentType;
  const int t = acc.type;
  const auto& used = v.model.extensionsUsed;
  const bool quantized = std::find(used.begin(), used.end(), "KHR_mesh_quantization") != used.end();
  const bool floatOrUnorm = ct == kFloat || (acc.normalized && (ct == kUnsignedByte || ct == kUnsignedShort));
  const bool snorm = acc.normalized && (ct == kByte || ct == kShort);
  bool ok = true;
  std::string expected;
  if (name == "POSITION") {
    ok = t == TINYGLTF_TYPE_VEC3 && ct == kFloat;
    expected = "VEC3 FLOAT";
  } else if (name == "NORMAL") {
    ok = t == TINYGLTF_TYPE_VEC3 && (ct == kFloat || (quantized && snorm));
    expected = "VEC3 FLOAT";
  } else if (name == "TANGENT") {
    ok = t == TINYGLTF_TYPE_VEC4 && (ct == kFloat || (quantized && snorm));
    expected = "VEC4 FLOAT";
  } else if (name.rfind("TEXCOORD_", 0) == 0) {
    ok = t == TINYGLTF_TYPE_VEC2 && (floatOrUnorm || (quantized && snorm));
    expected = "VEC2 FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
  } else if (name.rfind("COLOR_", 0) == 0) {
    ok = (t == TINYGLTF_TYPE_VEC3 || t == TINYGLTF_TYPE_VEC4) && floatOrUnorm;
    expected = "VEC3/VEC4 FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
  } else if (name.rfind("JOINTS_", 0) == 0) {
    ok = t == TINYGLTF_TYPE_VEC4 && !acc.normalized && (ct == kUnsignedByte || ct == kUnsignedShort);
    expected = "VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT";
  } else if (name.rfind("WEIGHTS_", 0) == 0) {
    ok = t == TINYGLTF_TYPE_VEC4 && floatOrUnorm;
    expected = "VEC4 FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
  }
  if (!ok) {
    v.fail("accessor " + std::to_string(accIndex) + " (" + name + " " + where + ") is " + typeName(t) + " " +
           (acc.normalized ? "normalized " : "") + componentName(ct) + ", must be " + expected);
  }
}

void checkTangentSigns(const Validation& v, std::size_t accIndex, const std::string& where) {
  if (v.model.accessors[accIndex].componentType != kFloat) return;
  const std::vector<float> t =
      readFloats(v.out.accessors[accIndex], v.context(v.out.accessorLabel(accIndex)));
  for (std::size_t e = 0; e * 4 < t.size(); ++e) {
    const float w = t[e * 4 + 3];
    if (w != 1.0f && w != -1.0f) {
      v.fail("TANGENT " + where + " (accessor " + std::to_string(accIndex) + ") element " +
             std::to_string(e) + " has w = " + formatNumber(w) + "; it must be +1 or -1");
    }
  }
}

void checkIndexValues(const Validation& v, std::size_t accIndex, std::size_t vertexCount,
                      const std::string& where) {
  v.indexChecks->push_back({accIndex, vertexCount, where});
}

}  // namespace lightlab::gltf
