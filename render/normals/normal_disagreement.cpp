#include "normal_disagreement.hpp"

#include <algorithm>
#include <cmath>

#include "normals.hpp"

namespace lightlab {

std::vector<bool> usedVertices(const Mesh& mesh) {
  std::vector<bool> used(mesh.positions.size(), false);
  for (std::uint32_t i : mesh.indices)
    if (i < used.size()) used[i] = true;
  return used;
}

std::vector<float> largestAngleDeg(const std::vector<std::vector<glm::vec3>>& normals,
                                   const std::vector<bool>& used) {
  std::vector<float> out(used.size(), 0.0f);
  for (std::size_t v = 0; v < out.size(); ++v) {
    if (!used[v]) continue;
    double worst = 0.0;
    for (std::size_t a = 0; a < normals.size(); ++a)
      for (std::size_t b = a + 1; b < normals.size(); ++b) {
        // atan2 keeps the small angles that matter here exact (acos near 1 does not).
        const glm::dvec3 p(normals[a][v]), q(normals[b][v]);
        worst = std::max(worst, std::atan2(glm::length(glm::cross(p, q)), glm::dot(p, q)));
      }
    out[v] = float(glm::degrees(worst));
  }
  return out;
}

std::vector<float> weightingDisagreementDeg(const Mesh& mesh, bool weld) {
  std::vector<std::vector<glm::vec3>> normals;
  for (Weighting w : enumValues<Weighting>())
    normals.push_back(weld ? weldedVertexNormals(mesh.positions, mesh.indices, w)
                           : vertexNormals(mesh.positions, mesh.indices, w));
  return largestAngleDeg(normals, usedVertices(mesh));
}

}  // namespace lightlab
