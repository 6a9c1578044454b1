#include "gltf/primitive_conversion.hpp"

#include <cmath>
#include <exception>
#include <glm/gtc/type_ptr.hpp>

#include "error.hpp"
#include "gltf/common.hpp"
#include "gltf/two_threads.hpp"

namespace lightlab::gltf {
namespace {

constexpr double kUnitTolerance = 1e-3;

// Returns whether any target had a non-zero weight.
bool applyMorphTargets(const ValidatedModel& validated, const tinygltf::Primitive& prim,
                       const std::vector<double>& weights, Mesh& mesh, const std::string& where,
                       const ConversionOutput& out) {
  bool applied = false;
  for (std::size_t t = 0; t < prim.targets.size(); ++t) {
    const float w = t < weights.size() ? float(weights[t]) : 0.0f;
    if (w == 0.0f) continue;
    applied = true;
    if (!std::isfinite(w))
      throw Error(out.path, where + " morph weight " + std::to_string(t) + " is not finite");
    for (const auto& [name, acc] : prim.targets[t]) {
      std::vector<glm::vec3>* dst = name == "POSITION" ? &mesh.positions
                                    : name == "NORMAL" ? &mesh.normals
                                                       : nullptr;
      if (!dst || dst->empty()) continue;
      const auto i = std::size_t(acc);
      const std::vector<float> d = readFloats(validated.accessors[i], {out.path, validated.accessorLabel(i)});
      for (std::size_t v = 0; v < dst->size(); ++v)
        (*dst)[v] += w * glm::vec3(d[3 * v], d[3 * v + 1], d[3 * v + 2]);
    }
  }
  return applied;
}

struct NormalCounts {
  std::size_t broken = 0, nonUnit = 0;
};

NormalCounts countBadNormals(const std::vector<glm::vec3>& normals) {
  NormalCounts counts;
  for (const glm::vec3& nv : normals) {
    const float len = glm::length(nv);
    if (!std::isfinite(len) || len == 0.0f) {
      ++counts.broken;
    } else if (std::abs(len - 1.0f) > kUnitTolerance) {
      ++counts.nonUnit;
    }
  }
  return counts;
}

void warnAboutNormals(const NormalCounts& counts, std::size_t total, const std::string& where,
                      const ConversionOutput& out) {
  if (counts.broken > 0) {
    out.warnings.push_back(where + ": " + std::to_string(counts.broken) + " of " + std::to_string(total) +
                           " NORMALs have zero or non-finite length");
  }
  if (counts.nonUnit > 0) {
    out.warnings.push_back(where + ": " + std::to_string(counts.nonUnit) + " of " + std::to_string(total) +
                           " NORMALs are not unit length");
  }
}

// Takes the vertex order by value: a triangle list, the common case, is moved through uncopied.
std::vector<std::uint32_t> toTriangleList(std::vector<std::uint32_t> v, int mode, const std::string& where,
                                          const ConversionOutput& out) {
  std::vector<std::uint32_t> tri;
  const std::size_t n = v.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (n % 3 != 0)
      out.warnings.push_back(where + ": " + std::to_string(n) +
                             " TRIANGLES vertices is not a multiple of 3; the rest is dropped");
    v.resize(n - n % 3);
    return v;
  }
  if (n >= 3) {
    tri.reserve((n - 2) * 3);
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Every other strip triangle is flipped so all keep the first one's winding.
        tri.insert(tri.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
      } else {
        tri.insert(tri.end(), {v[i + 1], v[i + 2], v[0]});
      }
    }
  }
  return tri;
}

std::vector<std::uint32_t> vertexOrder(ValidatedModel& validated, const tinygltf::Primitive& prim,
                                       std::size_t vertexCount, const std::string& path) {
  std::vector<std::uint32_t> order;
  if (prim.indices < 0) {
    order.resize(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) order[v] = std::uint32_t(v);
    return order;
  }
  const auto i = std::size_t(prim.indices);
  const auto checked = validated.checkedIndices.find(i);
  if (checked == validated.checkedIndices.end())
    return readIndexValues(validated.accessors[i], {path, validated.accessorLabel(i)});
  order = std::move(checked->second);
  validated.checkedIndices.erase(checked);
  return order;
}

}  // namespace

// The three plain attribute copies are independent of each other, so a large primitive makes them on
// both threads; they are numbered in the order a serial run reads them, and morphing (which can fail)
// comes between the normals and the texture coordinates.
Mesh convertPrimitive(ValidatedModel& validated, const tinygltf::Primitive& prim,
                      const std::vector<double>& weights, const std::string& where,
                      const ConversionOutput& out, const LoadContext& context) {
  Mesh mesh;
  const auto attr = [&](const std::string& name) -> int {
    const auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  // Reads accessor `acc` straight into `dst`: glm vectors are tightly packed floats.
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec2) == 2 * sizeof(float));
  const auto read = [&](int acc, float* dst) {
    const auto i = std::size_t(acc);
    readFloatsInto(validated.accessors[i], dst, {out.path, validated.accessorLabel(i)});
  };
  const std::size_t n = validated.accessors[std::size_t(attr("POSITION"))].count;
  NormalCounts normalCounts;
  const TaskFailure copies = runTasks(
      3,
      [&](std::size_t task) {
        context.poll();
        if (task == 0) {
          mesh.positions.resize(n);
          read(attr("POSITION"), glm::value_ptr(mesh.positions[0]));
        } else if (task == 1 && attr("NORMAL") >= 0) {
          mesh.normals.resize(n);
          read(attr("NORMAL"), glm::value_ptr(mesh.normals[0]));
          normalCounts = countBadNormals(mesh.normals);
        } else if (task == 2 && attr("TEXCOORD_0") >= 0) {
          mesh.texcoords.resize(n);
          read(attr("TEXCOORD_0"), glm::value_ptr(mesh.texcoords[0]));
        }
      },
      context.twoThreads(2 * n));
  if (copies && copies.task < 2) std::rethrow_exception(copies.error);
  // POSITION itself was checked finite; only morphing can make it otherwise.
  if (applyMorphTargets(validated, prim, weights, mesh, where, out)) {
    for (std::size_t v = 0; v < n; ++v) {
      const glm::vec3& p = mesh.positions[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(out.path,
                    where + " POSITION " + std::to_string(v) + " is not finite after applying morph targets");
    }
    normalCounts = countBadNormals(mesh.normals);
  }
  warnAboutNormals(normalCounts, mesh.normals.size(), where, out);
  if (copies) std::rethrow_exception(copies.error);
  if (attr("COLOR_0") >= 0) {
    const auto acc = std::size_t(attr("COLOR_0"));
    const AccessorView& view = validated.accessors[acc];
    const std::vector<float> col = readFloats(view, {out.path, validated.accessorLabel(acc)});
    const auto nc = std::size_t(view.components);
    mesh.colors.resize(n);
    std::size_t clamped = 0;
    for (std::size_t v = 0; v < n; ++v) {
      const float* c = &col[nc * v];
      const glm::vec4 given(c[0], c[1], c[2], nc == 4 ? c[3] : 1.0f);
      // Float colours outside 0..1 are invalid glTF; negative ones would draw pure black.
      mesh.colors[v] = glm::clamp(given, 0.0f, 1.0f);
      clamped += mesh.colors[v] != given;
    }
    if (clamped > 0) {
      out.warnings.push_back(where + ": " + std::to_string(clamped) + " of " + std::to_string(n) +
                             " COLOR_0 values are outside 0..1; clamped to 0..1");
    }
  }
  mesh.indices = toTriangleList(vertexOrder(validated, prim, n, out.path), prim.mode, where, out);
  mesh.material = prim.material;
  return mesh;
}

}  // namespace lightlab::gltf
