#include "gltf/budget.hpp"

#include <map>
#include <set>
#include <vector>

#include "gltf/common.hpp"

namespace lightlab::gltf {
namespace {

// Per vertex: the Scene's positions, normals, texcoords and colours, then the shaded streams and their
// GL copies; per triangle, three indices in each of those places.
constexpr std::uint64_t kBytesPerVertex = 120;
constexpr std::uint64_t kBytesPerTriangle = 36;

struct Counts {
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
};

Counts meshCounts(const ValidatedModel& validated, const tinygltf::Mesh& mesh) {
  Counts c;
  for (const auto& prim : mesh.primitives) {
    const auto pos = prim.attributes.find("POSITION");
    if (!isTriangleMode(prim.mode) || pos == prim.attributes.end()) continue;
    const std::uint64_t vertices = validated.accessors[std::size_t(pos->second)].count;
    const std::uint64_t order =
        prim.indices >= 0 ? validated.accessors[std::size_t(prim.indices)].count : vertices;
    c.vertices += vertices;
    c.triangles += prim.mode == TINYGLTF_MODE_TRIANGLES ? order / 3 : order >= 3 ? order - 2 : 0;
  }
  return c;
}

}  // namespace

std::uint64_t costBytes(const MeshCost& cost) {
  return cost.vertices * kBytesPerVertex + cost.triangles * kBytesPerTriangle;
}

// Mirrors SceneBuilder: every mesh is converted at its own weights, and a node of the default scene whose
// own weights differ from its mesh's gets one copy per distinct set.
MeshCost meshCost(const ValidatedModel& validated) {
  const tinygltf::Model& model = *validated.model;
  std::vector<Counts> perMesh;
  MeshCost cost;
  for (const auto& mesh : model.meshes) {
    perMesh.push_back(meshCounts(validated, mesh));
    cost.vertices += perMesh.back().vertices;
    cost.triangles += perMesh.back().triangles;
  }
  std::vector<int> stack;
  if (!model.scenes.empty()) {
    stack = model.scenes[model.defaultScene >= 0 ? std::size_t(model.defaultScene) : 0].nodes;
  } else {
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (validated.parent[i] == -1) stack.push_back(int(i));
  }
  std::map<int, std::set<std::vector<double>>> copies;
  while (!stack.empty()) {  // a validated forest: every node is met once
    const tinygltf::Node& node = model.nodes[std::size_t(stack.back())];
    stack.pop_back();
    stack.insert(stack.end(), node.children.begin(), node.children.end());
    if (node.mesh < 0) continue;
    const Counts& c = perMesh[std::size_t(node.mesh)];
    cost.drawnTriangles += c.triangles;
    const std::vector<double>& defaults = model.meshes[std::size_t(node.mesh)].weights;
    bool same = true;
    for (std::size_t t = 0; t < node.weights.size(); ++t)
      same = same && node.weights[t] == (t < defaults.size() ? defaults[t] : 0.0);
    if (!same && copies[node.mesh].insert(node.weights).second) {
      cost.vertices += c.vertices;
      cost.triangles += c.triangles;
    }
  }
  return cost;
}

}  // namespace lightlab::gltf
