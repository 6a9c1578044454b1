// The normal arrows: one world-space line segment per vertex or per face.
#include <cmath>
#include <limits>

#include "normals.hpp"
#include "triangle_weights.hpp"

namespace lightlab {

using normals_detail::dot3;

std::vector<glm::vec3> normalArrowLines(const ShadedMesh& shaded, const glm::mat4& world,
                                        const glm::mat3& normalMatrix, float length) {
  std::vector<glm::vec3> lines;
  auto arrow = [&](const glm::vec3& p, const glm::vec3& n) {
    const glm::vec3 base = glm::vec3(world * glm::vec4(p, 1.0f));
    glm::vec3 d = normalMatrix * n;
    const float len2 = dot3(d, d);
    d = (len2 > 0.0f && len2 <= std::numeric_limits<float>::max()) ? d * (1.0f / std::sqrt(len2))
                                                                   : kFallbackNormal;
    lines.push_back(base);
    lines.push_back(base + d * length);
  };
  if (shaded.mode == NormalMode::Face) {
    const std::size_t triangles = shaded.indices.size() / 3;
    lines.reserve(2 * triangles);
    for (std::size_t f = 0; f < triangles; ++f) {
      const Vertex& a = shaded.vertices[shaded.indices[3 * f]];
      const Vertex& b = shaded.vertices[shaded.indices[3 * f + 1]];
      const Vertex& c = shaded.vertices[shaded.indices[3 * f + 2]];
      arrow((a.m_pos + b.m_pos + c.m_pos) * (1.0f / 3.0f), a.m_normal);
    }
  } else {
    lines.reserve(2 * shaded.vertices.size());
    for (const Vertex& v : shaded.vertices) arrow(v.m_pos, v.m_normal);
  }
  return lines;
}

}  // namespace lightlab
