#include "shaded_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "local_frame.hpp"
#include "triangle_weights.hpp"
#include "unit_vector.hpp"

namespace lightlab::normals_detail {
namespace {

// Below this squared length (2^-100) a float normal's own square loses precision: normalised in double.
constexpr float kSafeLen2 = 7.8886091e-31f;

// Normals per corner with a crease angle: each corner sums the contributions of the faces around its
// (welded) vertex whose normal is within the crease angle of its own face's.
template <Weighting W>
void creasedCornerNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                          const std::vector<std::uint32_t>& rep, float cosCrease,
                          std::vector<glm::vec3>& cornerNormal, std::vector<unsigned char>& fellBack) {
  const std::size_t triangles = indices.size() / 3;
  const std::size_t corners = 3 * triangles;
  std::vector<glm::vec3> unit(triangles, glm::vec3(0.0f));
  std::vector<glm::vec3> contrib(corners, glm::vec3(0.0f));
  std::vector<float> contribMag(corners, 0.0f);
  std::vector<unsigned char> valid(triangles, 0);
  bool unfaithful = false;
  for (std::size_t f = 0; f < triangles; ++f) {
    const std::uint32_t i0 = indices[3 * f], i1 = indices[3 * f + 1], i2 = indices[3 * f + 2];
    const TriangleGeometry t = triangleGeometry<true>(positions.data(), i0, i1, i2);
    if (!t.valid && !t.wide) continue;
    valid[f] = 1;
    unit[f] = unitFaceNormal(positions.data(), i0, i1, i2, t);
    glm::vec4 base;
    float scale[3];
    if (!anyWeights<W>(positions.data(), i0, i1, i2, t, base, scale, unfaithful)) continue;
    for (int k = 0; k < 3; ++k) {
      contrib[3 * f + k] = glm::vec3(base) * scale[k];
      contribMag[3 * f + k] = base.w * scale[k];
    }
  }
  // Corners around each representative vertex, in corner order (CSR).
  std::vector<std::uint32_t> start(positions.size() + 1, 0);
  for (std::size_t c = 0; c < corners; ++c) ++start[rep[indices[c]] + 1];
  for (std::size_t v = 0; v < positions.size(); ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::uint32_t> around(corners);
  for (std::size_t c = 0; c < corners; ++c) around[fill[rep[indices[c]]]++] = static_cast<std::uint32_t>(c);

  cornerNormal.resize(corners);
  for (std::size_t r = 0; r < positions.size(); ++r) {
    // Faces with (within 1e-6 rad) the same normal select the same neighbours, so a run of them (a
    // flat fan, a cylinder cap) is summed once: linear instead of quadratic in the fan size. The
    // reused set differs from the exact one at most by a face lying within 1e-6 rad of the crease
    // angle, and equal normals then deduplicate into one vertex.
    bool haveLast = false;
    glm::vec3 lastUnit(0.0f), lastNormal(0.0f);
    for (std::uint32_t k = start[r]; k < start[r + 1]; ++k) {
      const std::uint32_t c = around[k];
      const std::size_t f = c / 3;
      const glm::vec3 d = unit[f] - lastUnit;
      if (haveLast && valid[f] && dot3(d, d) <= 1e-12f && dot3(unit[f], lastUnit) >= cosCrease) {
        cornerNormal[c] = lastNormal;
        continue;
      }
      glm::vec3 s(0.0f);
      float m = 0.0f;
      for (std::uint32_t k2 = start[r]; k2 < start[r + 1]; ++k2) {
        const std::uint32_t c2 = around[k2];
        const std::size_t g = c2 / 3;
        // A degenerate face has no direction of its own: its corners take the full smooth normal.
        if (valid[f] && g != f && dot3(unit[f], unit[g]) < cosCrease) continue;
        s += contrib[c2];
        m += contribMag[c2];
      }
      bool fb;
      cornerNormal[c] = finalizeNormal(s, m, fb);
      if (fb) fellBack[indices[c]] = 1;
      haveLast = valid[f];
      lastUnit = unit[f];
      lastNormal = cornerNormal[c];
    }
  }
}

glm::vec2 texcoordOf(const Mesh& mesh, std::uint32_t v) {
  return mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[v];
}

// One output vertex per distinct (input vertex, normal) pair, in order of first use; corners that
// share a vertex and summed the same faces have bit-identical normals.
void splitByCornerNormal(const Mesh& mesh, const std::vector<glm::vec3>& cornerNormal, ShadedMesh& out) {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> head(mesh.positions.size(), kNone);
  std::vector<std::uint32_t> next;
  std::vector<std::uint32_t> source;
  const std::size_t corners = mesh.indices.size();
  out.indices.resize(corners);
  out.vertices.reserve(mesh.positions.size());
  for (std::size_t c = 0; c < corners; ++c) {
    const std::uint32_t v = mesh.indices[c];
    const glm::vec3& n = cornerNormal[c];
    std::uint32_t found = kNone;
    for (std::uint32_t o = head[v]; o != kNone; o = next[o]) {
      if (std::memcmp(&out.vertices[o].m_normal, &n, sizeof n) == 0) {
        found = o;
        break;
      }
    }
    if (found == kNone) {
      found = static_cast<std::uint32_t>(out.vertices.size());
      out.vertices.push_back({mesh.positions[v], texcoordOf(mesh, v), n});
      source.push_back(v);
      next.push_back(head[v]);
      head[v] = found;
    }
    out.indices[c] = found;
  }
  if (!mesh.colors.empty()) {
    out.colors.resize(source.size());
    for (std::size_t o = 0; o < source.size(); ++o) out.colors[o] = mesh.colors[source[o]];
  }
}

}  // namespace

void fileStreams(const Mesh& mesh, Weighting weighting, ShadedMesh& out) {
  // Renormalized straight into the streams; a zero or non-finite normal is marked zero and repaired
  // from the computed vertex normal, which is computed only if there is one.
  out.vertices.reserve(mesh.positions.size());
  bool repair = false;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 n = mesh.normals[v];
    const float len2 = dot3(n, n);
    glm::vec3 unit;
    if (len2 >= kSafeLen2 && len2 <= std::numeric_limits<float>::max()) {
      unit = n * (1.0f / std::sqrt(len2));
    } else if (!scaleSafeNormalize(n, unit)) {
      // Tiny (1e-22) and huge normals are directions too; only zero and non-finite ones are repaired.
      unit = glm::vec3(0.0f);
      repair = true;
    }
    out.vertices.push_back({mesh.positions[v], texcoordOf(mesh, static_cast<std::uint32_t>(v)), unit});
  }
  if (repair) {
    std::vector<glm::vec3> computed;
    std::vector<std::uint32_t> fellBack;
    countedVertexNormals(mesh.positions, mesh.indices, weighting, false, computed, fellBack);
    for (std::size_t v = 0; v < out.vertices.size(); ++v)
      if (out.vertices[v].m_normal == glm::vec3(0.0f)) out.vertices[v].m_normal = computed[v];
    glm::vec3 unused;
    for (std::uint32_t v : fellBack)
      if (!scaleSafeNormalize(mesh.normals[v], unused)) ++out.fallbackNormals;
  }
  out.colors = mesh.colors;
  out.indices = mesh.indices;
}

void faceStreams(const Mesh& mesh, ShadedMesh& out) {
  std::size_t degenerate = 0;
  const std::vector<glm::vec3> fn = faceNormals(mesh.positions, mesh.indices, &degenerate);
  out.fallbackNormals = 3 * degenerate;
  const std::size_t corners = mesh.indices.size();
  out.vertices.resize(corners);
  out.indices.resize(corners);
  if (!mesh.colors.empty()) out.colors.resize(corners);
  for (std::size_t c = 0; c < corners; ++c) {
    const std::uint32_t v = mesh.indices[c];
    out.vertices[c] = {mesh.positions[v], texcoordOf(mesh, v), fn[c / 3]};
    if (!mesh.colors.empty()) out.colors[c] = mesh.colors[v];
    out.indices[c] = static_cast<std::uint32_t>(c);
  }
}

void indexedStreams(const Mesh& mesh, const std::vector<glm::vec3>& normals, ShadedMesh& out) {
  // Reserved and appended rather than resized: a resize would zero 32 bytes per vertex first.
  out.vertices.reserve(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    out.vertices.push_back({mesh.positions[v], texcoordOf(mesh, static_cast<std::uint32_t>(v)), normals[v]});
  }
  out.colors = mesh.colors;
  out.indices = mesh.indices;
}

void creasedStreams(const Mesh& mesh, const NormalSettings& settings, ShadedMesh& out) {
  std::vector<std::uint32_t> rep;
  if (settings.weld) rep = weldMap(mesh.positions);
  if (rep.empty()) {
    rep.resize(mesh.positions.size());
    for (std::size_t v = 0; v < rep.size(); ++v) rep[v] = static_cast<std::uint32_t>(v);
  }
  const float cosCrease = std::cos(std::max(0.0f, settings.creaseDeg) * (kPi / 180.0f));
  // Area and Max weights grow and shrink with the mesh; in a local frame about unit size (a similarity,
  // which changes no normal) they fit a float for any finite mesh. Only taken for meshes beyond 2^+-16
  // in size, so ordinary meshes keep their exact positions.
  std::vector<glm::vec3> local;
  if (settings.weighting == Weighting::Area || settings.weighting == Weighting::Max)
    local = localFramePositions(mesh.positions, 16);
  const std::vector<glm::vec3>& pos = local.empty() ? mesh.positions : local;
  std::vector<glm::vec3> cornerNormal;
  std::vector<unsigned char> fellBack(mesh.positions.size(), 0);
  switch (settings.weighting) {
    case Weighting::Uniform:
      creasedCornerNormals<Weighting::Uniform>(pos, mesh.indices, rep, cosCrease, cornerNormal, fellBack);
      break;
    case Weighting::Area:
      creasedCornerNormals<Weighting::Area>(pos, mesh.indices, rep, cosCrease, cornerNormal, fellBack);
      break;
    case Weighting::Angle:
      creasedCornerNormals<Weighting::Angle>(pos, mesh.indices, rep, cosCrease, cornerNormal, fellBack);
      break;
    case Weighting::Max:
      creasedCornerNormals<Weighting::Max>(pos, mesh.indices, rep, cosCrease, cornerNormal, fellBack);
      break;
  }
  splitByCornerNormal(mesh, cornerNormal, out);
  out.fallbackNormals = static_cast<std::size_t>(std::count(fellBack.begin(), fellBack.end(), 1));
}

}  // namespace lightlab::normals_detail
