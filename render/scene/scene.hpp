#pragma once
// The CPU-side scene: meshes in object space, their instances, materials and images.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "settings.hpp"

namespace lightlab {

/// An 8-bit RGBA image, rows top to bottom.
struct Image {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  bool srgb = false;  ///< colour data in sRGB (glTF base colour textures are)
};

/// The subset of a glTF material that the seed's lighting uses.
struct Material {
  glm::vec4 baseColorFactor{1.0f};
  int baseColorTexture = -1;  ///< index into Scene::images, -1 for none
  bool doubleSided = false;   ///< glTF: no back-face culling, back faces lit with the flipped normal
  bool operator==(const Material& o) const {
    return baseColorFactor == o.baseColorFactor && baseColorTexture == o.baseColorTexture &&
           doubleSided == o.doubleSided;
  }
};

/// The features of the lighting shader one drawn mesh calls for; a renderer compiles in only these.
struct ShadingNeeds {
  bool texture = false;      ///< a base colour texture, sampled through TEXCOORD_0
  bool color = false;        ///< COLOR_0
  bool doubleSided = false;  ///< the material is double-sided
  bool operator==(const ShadingNeeds& o) const {
    return texture == o.texture && color == o.color && doubleSided == o.doubleSided;
  }
};

/// One triangle list with its attributes in object space (a glTF primitive after conversion).
/// Invariant: indices.size() is a multiple of 3 and every index is below positions.size(); every
/// non-empty attribute array has positions.size() entries.
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    ///< the file's NORMAL (analytic for built-ins); empty if none
  std::vector<glm::vec2> texcoords;  ///< TEXCOORD_0; empty if none
  std::vector<glm::vec4> colors;     ///< COLOR_0 as RGBA; empty if none
  std::vector<std::uint32_t> indices;
  int material = -1;  ///< index into Scene::materials, -1 for the default white material
  std::size_t triangleCount() const { return indices.size() / 3; }
  /// Whether the mesh has normals of its own (the file's NORMAL, a built-in's analytic ones): one per
  /// position. Without them File mode smooths instead, and there is nothing to compare smoothing with.
  bool hasNormals() const { return !normals.empty() && normals.size() == positions.size(); }
};

/// A mesh placed in the world by its node's matrix.
struct MeshInstance {
  int mesh = 0;
  glm::mat4 world{1.0f};
};

/// An axis-aligned box, with the radius of the sphere around its centre that holds the points; empty
/// until a point is added.
struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};
  /// The farthest point's distance from center(), when known (computeWorldBounds sets it); until then
  /// the box's half diagonal stands in, which is up to sqrt(3) times larger (a sphere's box).
  float sphereRadius = -1.0f;
  bool empty() const { return min.x > max.x; }
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
    sphereRadius = -1.0f;
  }
  // Halved before adding (the same rounding) so a box out to +-FLT_MAX has a finite centre.
  glm::vec3 center() const { return empty() ? glm::vec3(0.0f) : 0.5f * min + 0.5f * max; }
  float radius() const {
    if (empty()) return 1.0f;
    if (sphereRadius >= 0.0f) return sphereRadius;
    const glm::dvec3 d = glm::dvec3(max) - glm::dvec3(min);  // a float length squares past 1e19
    return float(0.5 * std::sqrt(glm::dot(d, d)));
  }
};

/// A directional light the file carries (KHR_lights_punctual), in LightLab's terms.
struct FileLight {
  std::string name;        ///< the light's name, or "light N" when it has none
  DirectionalLight light;  ///< direction from its node's world -Z; intensity mapped back from lux
  bool exact = false;      ///< LightLab's own values came from the light's extras
};

/// What a model file (or a built-in) becomes: everything the renderer needs, nothing of glTF's.
struct Scene {
  std::string source;  ///< the path or builtin:NAME it came from
  std::vector<Mesh> meshes;
  std::vector<MeshInstance> instances;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<std::string> warnings;   ///< things skipped or repaired while loading
  Bounds bounds;                       ///< world-space bounds of all instances
  std::optional<FileLight> fileLight;  ///< the default scene's first directional light, if any
  std::size_t triangleCount() const;
};

/// Meshes whose positions are all below 2^-100 (a model under about 1e-30 across, in its own units) are
/// rescaled exactly: the positions by a power of two 2^k into [2^-64, 2^-63), the linear part of each
/// instance's world matrix by 2^-k, so every world position is what it was, bit for bit. Below 2^-100
/// the coordinates the shape's float precision resolves (2^-24 of its extent) are subnormal, which the
/// GPU flushes to zero: such a model drew nothing. Adds a warning for a mesh whose positions were
/// themselves subnormal (below 2^-126, about 1.2e-38): the file had already lost precision there.
void rescaleTinyMeshes(Scene& scene);

/// What the scene holds against a load budget: its meshes' vertices and triangles, and the triangles
/// its instances draw.
MeshCost sceneCost(const Scene& scene);

/// World-space bounds of every instance's vertices, with the tight sphere radius around the box's centre
/// (so a framed model fills the view).
Bounds computeWorldBounds(const Scene& scene);

}  // namespace lightlab
