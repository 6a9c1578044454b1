#pragma once
// Private to lightlab_render (render/normals*): the vertex streams of a ShadedMesh for each normal
// mode, creasing included. buildShadedMesh picks one; each fills out's vertices, colors and indices.
#include <glm/glm.hpp>
#include <vector>

#include "internal.hpp"
#include "normals.hpp"

namespace lightlab::normals_detail {

/// vertexNormals or weldedVertexNormals into out; fellBack gets the vertices used by a triangle whose
/// normal fell back to kFallbackNormal, in increasing order.
void countedVertexNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                          Weighting weighting, bool weld, std::vector<glm::vec3>& out,
                          std::vector<std::uint32_t>& fellBack);

/// File mode: the file's normals renormalized, any zero or non-finite one replaced by the computed
/// vertex normal (by `weighting`). Vertex order kept.
void fileStreams(const Mesh& mesh, Weighting weighting, ShadedMesh& out);

/// Face mode: one vertex per corner, each triangle flat with its face normal.
void faceStreams(const Mesh& mesh, ShadedMesh& out);

/// The mesh's vertices in their order with the given per-vertex normals.
void indexedStreams(const Mesh& mesh, const std::vector<glm::vec3>& normals, ShadedMesh& out);

/// Vertex mode with a crease angle below 180 degrees (welded first if settings.weld): corners of one
/// vertex whose faces are on different sides of a crease get vertices of their own.
void creasedStreams(const Mesh& mesh, const NormalSettings& settings, ShadedMesh& out);

}  // namespace lightlab::normals_detail
