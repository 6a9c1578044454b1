#pragma once
// Face and vertex normals (uniform, area, angle and Max weights; welding; crease angle) and the
// GPU-ready vertex streams built from them.
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "normal_settings.hpp"
#include "scene.hpp"

namespace lightlab {

/// The normal given to a vertex with no usable contribution (isolated, only degenerate faces, or
/// contributions that cancel): +Z, so results are always unit length and finite.
inline constexpr glm::vec3 kFallbackNormal{0.0f, 0.0f, 1.0f};

/// The seed's vertex layout: position (12 bytes), texture coordinates (8), normal at offset 20.
struct Vertex {
  glm::vec3 m_pos;
  glm::vec2 m_tex;
  glm::vec3 m_normal;
};
static_assert(sizeof(Vertex) == 32, "Vertex must stay tightly packed");

/// Vertex streams for one mesh under one NormalSettings, ready for upload.
struct ShadedMesh {
  std::vector<Vertex> vertices;
  std::vector<glm::vec4> colors;  ///< per vertex, empty when the mesh has no COLOR_0
  std::vector<std::uint32_t> indices;
  NormalMode mode = NormalMode::Vertex;  ///< the mode actually used (File resolved)
  /// Vertices used by a triangle whose normal fell back to kFallbackNormal (only degenerate faces
  /// around it, or contributions that cancel; in face mode, the corners of degenerate triangles).
  std::size_t fallbackNormals = 0;
};

/// Unit face normal of each triangle (right-handed, counter-clockwise front); a degenerate triangle
/// gets kFallbackNormal (counted into *degenerate when given). Scale- and translation-invariant to float
/// precision for any finite float positions: the degeneracy test is relative and never over- or underflows.
std::vector<glm::vec3> faceNormals(const std::vector<glm::vec3>& positions,
                                   const std::vector<std::uint32_t>& indices,
                                   std::size_t* degenerate = nullptr);

/// Unit vertex normals by the chosen weighting. Degenerate triangles contribute nothing; the result
/// never holds NaN, Inf or a zero vector. threads: 0 = choose (both cores above ~200k triangles).
std::vector<glm::vec3> vertexNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<std::uint32_t>& indices, Weighting weighting,
                                     unsigned threads = 0);
/// The same into `out`, whose storage is reused when it already holds the vertex count (a recompute).
void vertexNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                   Weighting weighting, std::vector<glm::vec3>& out, unsigned threads = 0);

/// vertexNormals summed over groups of vertices at exactly the same position (weldMap); every member
/// of a group gets the group's normal. What buildShadedMesh uses for NormalSettings::weld.
std::vector<glm::vec3> weldedVertexNormals(const std::vector<glm::vec3>& positions,
                                           const std::vector<std::uint32_t>& indices, Weighting weighting,
                                           unsigned threads = 0);
/// The same into `out` (see vertexNormals).
void weldedVertexNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                         Weighting weighting, std::vector<glm::vec3>& out, unsigned threads = 0);

/// For each vertex, the index of the first vertex at exactly the same position (itself if none).
std::vector<std::uint32_t> weldMap(const std::vector<glm::vec3>& positions);

/// Builds the vertex streams for `mesh` under `settings`: File keeps the file's normals (renormalized,
/// repaired where zero or non-finite), Face splits vertices so each triangle is flat, Vertex smooths
/// (welded and creased as asked). Vertex order is kept for File and Vertex without crease.
ShadedMesh buildShadedMesh(const Mesh& mesh, const NormalSettings& settings);

/// World-space line segments (pairs of points) showing the normals of `shaded` placed by `world`: one
/// per vertex, or one per triangle from its centroid when shaded.mode is Face. Each arrow is `length`
/// long in world units, its direction the normal taken through `normalMatrix`.
std::vector<glm::vec3> normalArrowLines(const ShadedMesh& shaded, const glm::mat4& world,
                                        const glm::mat3& normalMatrix, float length);

}  // namespace lightlab
