#pragma once
// Face and vertex normals (uniform, area, angle and Max weights; welding; crease angle) and the
// GPU-ready vertex streams built from them.
#include <cstdint>
#include <functional>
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

/// One normal arrow in world space, from its foot on the surface to its tip.
struct NormalArrow {
  glm::vec3 base;
  glm::vec3 tip;
};

/// The arrows' default length, in mean edge lengths between the drawn arrows' feet.
inline constexpr double kArrowEdgeLengths = 1.5;
/// The automatic length's ceiling, as a share of the bounding radius: a coarse mesh's edges (a cube's
/// are longer than the cube) would otherwise give arrows longer than the model.
inline constexpr double kArrowMaxRadiusShare = 0.25;
/// The share of an arrow's length its head takes, and how many shaft widths wide the head is.
inline constexpr float kArrowHeadLength = 0.3f;
inline constexpr float kArrowHeadWidths = 3.0f;

/// The mean length of the triangles' edges of `mesh` placed by `world` (each triangle's three edges,
/// so an edge shared by two triangles counts twice); 0 for a mesh without triangles.
double meanEdgeLength(const Mesh& mesh, const glm::mat4& world);

/// The world-space area of the triangles of `mesh` placed by `world`.
double surfaceArea(const Mesh& mesh, const glm::mat4& world);

/// The density limit as a stride: every k-th vertex (or face) so that at most maxArrows of `candidates`
/// remain; 1 when maxArrows is 0 (no limit) or not reached.
std::size_t arrowStride(std::size_t candidates, int maxArrows);

/// The density limit spread over the surface: keeps one arrow per cell of a world-space grid whose
/// cells (first sqrt(area / maxArrows) wide, widened until few enough cells hold a foot) are about the
/// spacing maxArrows feet would have on `area`, then every k-th if more than maxArrows remain. A plain
/// stride along the vertex order would pick rows and spirals of a regular mesh. No limit when 0.
std::vector<NormalArrow> spreadArrows(const std::vector<NormalArrow>& arrows, int maxArrows, double area);

/// The automatic arrow length: kArrowEdgeLengths mean edge lengths between the drawn arrows' feet,
/// which stand about sqrt(thinning) edges apart when one in `thinning` candidates gets an arrow.
double autoArrowLength(double meanEdge, double thinning);

/// The arrows showing the normals of `shaded` placed by `world`: every stride-th vertex, or every stride-th
/// triangle from its centroid when shaded.mode is Face. Each is `length` long in world units along the normal
/// taken through `normalMatrix`.
std::vector<NormalArrow> normalArrows(const ShadedMesh& shaded, const glm::mat4& world,
                                      const glm::mat3& normalMatrix, float length, std::size_t stride = 1);

/// The scene's arrows under `settings`: every instance's (its streams from `shaded`, its normals through
/// normalMatrix(world, mode)), spread to settings.maxArrows over the scene's surface, then made
/// settings.length x the bounding radius long, or when that is 0 autoArrowLength up to
/// kArrowMaxRadiusShare of the radius.
std::vector<NormalArrow> sceneArrows(const Scene& scene, const ArrowSettings& settings, NormalMatrixMode mode,
                                     const std::function<const ShadedMesh&(int mesh)>& shaded);

/// The arrows as GL_LINES end points, base then tip.
std::vector<glm::vec3> arrowLinePoints(const std::vector<NormalArrow>& arrows);

/// World-space line segments (pairs of points) of normalArrows with stride 1: the 1-pixel lines.
std::vector<glm::vec3> normalArrowLines(const ShadedMesh& shaded, const glm::mat4& world,
                                        const glm::mat3& normalMatrix, float length);

/// The arrows as screen-facing triangles, positions in normalized device coordinates for a viewport of
/// viewportPx pixels under viewProj: a shaft widthPx wide and, when `heads`, a head kArrowHeadWidths
/// wider over the last kArrowHeadLength of the arrow. An arrow seen end-on is a square head-wide dot;
/// an arrow with an end behind the eye is left out.
std::vector<glm::vec3> arrowTriangles(const std::vector<NormalArrow>& arrows, const glm::mat4& viewProj,
                                      const glm::vec2& viewportPx, float widthPx, bool heads);

}  // namespace lightlab
