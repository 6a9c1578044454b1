// The normal arrows: which vertices or faces get one, how long they are, and their screen-facing
// triangles (core profile has no wide lines).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "normal_matrix.hpp"
#include "normals.hpp"
#include "triangle_weights.hpp"

namespace lightlab {

using normals_detail::dot3;

double meanEdgeLength(const Mesh& mesh, const glm::mat4& world) {
  const std::size_t triangles = mesh.indices.size() / 3;
  if (triangles == 0) return 0.0;
  const glm::dmat4 w(world);
  auto at = [&](std::uint32_t i) { return glm::dvec3(w * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0)); };
  double sum = 0.0;
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::dvec3 a = at(mesh.indices[3 * t]), b = at(mesh.indices[3 * t + 1]),
                     c = at(mesh.indices[3 * t + 2]);
    sum += glm::length(b - a) + glm::length(c - b) + glm::length(a - c);
  }
  return sum / double(3 * triangles);
}

std::size_t arrowStride(std::size_t candidates, int maxArrows) {
  if (maxArrows <= 0 || candidates <= std::size_t(maxArrows)) return 1;
  return (candidates + std::size_t(maxArrows) - 1) / std::size_t(maxArrows);
}

double autoArrowLength(double meanEdge, double thinning) {
  return kArrowEdgeLengths * meanEdge * std::sqrt(std::max(thinning, 1.0));
}

double surfaceArea(const Mesh& mesh, const glm::mat4& world) {
  const glm::dmat4 w(world);
  auto at = [&](std::uint32_t i) { return glm::dvec3(w * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0)); };
  double sum = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a = at(mesh.indices[t]), b = at(mesh.indices[t + 1]), c = at(mesh.indices[t + 2]);
    sum += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return sum;
}

namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    return std::size_t(c[0] * 73856093) ^ std::size_t(c[1] * 19349663) ^ std::size_t(c[2] * 83492791);
  }
};

// The foot nearest each occupied cell's centre, so the kept feet form a jittered grid rather than
// clustering at the cells' shared corners; in the arrows' order.
std::vector<NormalArrow> onePerCell(const std::vector<NormalArrow>& arrows, double cell) {
  struct Best {
    std::size_t index;
    double distance2;
  };
  std::unordered_map<std::array<std::int64_t, 3>, Best, CellHash> best;
  for (std::size_t i = 0; i < arrows.size(); ++i) {
    const glm::dvec3 q = glm::dvec3(arrows[i].base) / cell, p = glm::floor(q);
    if (!(std::abs(p.x) < 4e18 && std::abs(p.y) < 4e18 && std::abs(p.z) < 4e18)) continue;
    const glm::dvec3 d = q - p - glm::dvec3(0.5);
    const Best candidate{i, glm::dot(d, d)};
    const auto [it, added] =
        best.try_emplace({std::int64_t(p.x), std::int64_t(p.y), std::int64_t(p.z)}, candidate);
    if (!added && candidate.distance2 < it->second.distance2) it->second = candidate;
  }
  std::vector<std::size_t> kept;
  kept.reserve(best.size());
  for (const auto& entry : best) kept.push_back(entry.second.index);
  std::sort(kept.begin(), kept.end());
  std::vector<NormalArrow> out;
  out.reserve(kept.size());
  for (std::size_t i : kept) out.push_back(arrows[i]);
  return out;
}

}  // namespace

std::vector<NormalArrow> spreadArrows(const std::vector<NormalArrow>& arrows, int maxArrows, double area) {
  if (maxArrows <= 0 || arrows.size() <= std::size_t(maxArrows)) return arrows;
  std::vector<NormalArrow> kept = arrows;
  double cell = std::sqrt(area / double(maxArrows));
  // A surface crosses more cells than its area in cells (a sphere about 1.5x): widen a few times.
  for (int round = 0; round < 4 && cell > 0.0 && std::isfinite(cell) && kept.size() > std::size_t(maxArrows);
       ++round) {
    kept = onePerCell(arrows, cell);
    cell *= 1.05 * std::sqrt(double(kept.size()) / double(maxArrows));
  }
  const std::size_t stride = arrowStride(kept.size(), maxArrows);  // the limit holds whatever the grid did
  if (stride > 1) {
    std::vector<NormalArrow> thinned;
    for (std::size_t i = 0; i < kept.size(); i += stride) thinned.push_back(kept[i]);
    kept = std::move(thinned);
  }
  return kept;
}

std::vector<NormalArrow> normalArrows(const ShadedMesh& shaded, const glm::mat4& world,
                                      const glm::mat3& normalMatrix, float length, std::size_t stride) {
  stride = std::max<std::size_t>(stride, 1);
  std::vector<NormalArrow> arrows;
  auto arrow = [&](const glm::vec3& p, const glm::vec3& n) {
    const glm::vec3 base = glm::vec3(world * glm::vec4(p, 1.0f));
    glm::vec3 d = normalMatrix * n;
    const float len2 = dot3(d, d);
    d = (len2 > 0.0f && len2 <= std::numeric_limits<float>::max()) ? d * (1.0f / std::sqrt(len2))
                                                                   : kFallbackNormal;
    arrows.push_back({base, base + d * length});
  };
  if (shaded.mode == NormalMode::Face) {
    const std::size_t triangles = shaded.indices.size() / 3;
    arrows.reserve(triangles / stride + 1);
    for (std::size_t f = 0; f < triangles; f += stride) {
      const Vertex& a = shaded.vertices[shaded.indices[3 * f]];
      const Vertex& b = shaded.vertices[shaded.indices[3 * f + 1]];
      const Vertex& c = shaded.vertices[shaded.indices[3 * f + 2]];
      arrow((a.m_pos + b.m_pos + c.m_pos) * (1.0f / 3.0f), a.m_normal);
    }
  } else {
    arrows.reserve(shaded.vertices.size() / stride + 1);
    for (std::size_t i = 0; i < shaded.vertices.size(); i += stride)
      arrow(shaded.vertices[i].m_pos, shaded.vertices[i].m_normal);
  }
  return arrows;
}

std::vector<NormalArrow> sceneArrows(const Scene& scene, const ArrowSettings& settings, NormalMatrixMode mode,
                                     const std::function<const ShadedMesh&(int mesh)>& shaded) {
  // Every arrow at unit length first, then the limit over the whole scene, spread over its surface.
  std::vector<NormalArrow> all;
  double edgeSum = 0.0, triangles = 0.0, area = 0.0;
  for (const MeshInstance& instance : scene.instances) {
    const std::vector<NormalArrow> part =
        normalArrows(shaded(instance.mesh), instance.world, normalMatrix(instance.world, mode), 1.0f);
    all.insert(all.end(), part.begin(), part.end());
    const Mesh& mesh = scene.meshes[std::size_t(instance.mesh)];
    area += surfaceArea(mesh, instance.world);
    if (settings.length > 0.0f) continue;
    edgeSum += meanEdgeLength(mesh, instance.world) * double(mesh.triangleCount());
    triangles += double(mesh.triangleCount());
  }
  std::vector<NormalArrow> arrows = spreadArrows(all, settings.maxArrows, area);
  const double thinning = arrows.empty() ? 1.0 : double(all.size()) / double(arrows.size());
  const float length = settings.length > 0.0f ? settings.length * scene.bounds.radius()
                       : triangles > 0.0
                           ? float(std::min(autoArrowLength(edgeSum / triangles, thinning),
                                            kArrowMaxRadiusShare * double(scene.bounds.radius())))
                           : 0.1f * scene.bounds.radius();
  for (NormalArrow& a : arrows) a.tip = a.base + (a.tip - a.base) * length;
  return arrows;
}

std::vector<glm::vec3> arrowLinePoints(const std::vector<NormalArrow>& arrows) {
  std::vector<glm::vec3> lines;
  lines.reserve(2 * arrows.size());
  for (const NormalArrow& a : arrows) {
    lines.push_back(a.base);
    lines.push_back(a.tip);
  }
  return lines;
}

std::vector<glm::vec3> normalArrowLines(const ShadedMesh& shaded, const glm::mat4& world,
                                        const glm::mat3& normalMatrix, float length) {
  return arrowLinePoints(normalArrows(shaded, world, normalMatrix, length));
}

namespace {

// Offsets are in pixels, so the triangles are built in NDC, where a pixel is 2 / viewport; the depth
// stays the projected one (z / w is affine over a screen-space triangle, so nothing is lost by w = 1).
struct ScreenArrow {
  std::vector<glm::vec3>& out;
  glm::vec2 toNdc;  // NDC per pixel

  void quad(const glm::vec3& a, const glm::vec3& b, const glm::vec2& side) {
    const glm::vec3 s(side * toNdc, 0.0f);
    out.insert(out.end(), {a - s, a + s, b + s, a - s, b + s, b - s});
  }
};

}  // namespace

std::vector<glm::vec3> arrowTriangles(const std::vector<NormalArrow>& arrows, const glm::mat4& viewProj,
                                      const glm::vec2& viewportPx, float widthPx, bool heads) {
  std::vector<glm::vec3> tris;
  tris.reserve(arrows.size() * (heads ? 9 : 6));
  ScreenArrow screen{tris, 2.0f / viewportPx};
  const float half = 0.5f * std::max(widthPx, 1.0f);
  const float headHalf = half * kArrowHeadWidths;
  for (const NormalArrow& a : arrows) {
    const glm::vec4 c0 = viewProj * glm::vec4(a.base, 1.0f), c1 = viewProj * glm::vec4(a.tip, 1.0f);
    if (!(c0.w > 1e-20f && c1.w > 1e-20f)) continue;  // an end at or behind the eye
    const glm::vec3 n0 = glm::vec3(c0) / c0.w, n1 = glm::vec3(c1) / c1.w;
    const glm::vec2 px = (glm::vec2(n1) - glm::vec2(n0)) / screen.toNdc;  // the arrow on screen, pixels
    const float lenPx = glm::length(px);
    if (!std::isfinite(lenPx)) continue;
    if (lenPx < 0.5f) {  // seen end-on: a dot, so it still shows where the arrow is
      const glm::vec3 up(0.0f, headHalf * screen.toNdc.y, 0.0f);
      screen.quad(n1 - up, n1 + up, {headHalf, 0.0f});
      continue;
    }
    const glm::vec2 dir = px / lenPx, side(-dir.y, dir.x);
    if (!heads) {
      screen.quad(n0, n1, side * half);
      continue;
    }
    // The head's share of the arrow, in projected space (where a straight segment stays straight).
    const glm::vec3 neck = n0 + (n1 - n0) * (1.0f - kArrowHeadLength);
    screen.quad(n0, neck, side * half);
    const glm::vec3 h(side * headHalf * screen.toNdc, 0.0f);
    tris.insert(tris.end(), {neck - h, neck + h, n1});
  }
  return tris;
}

}  // namespace lightlab
