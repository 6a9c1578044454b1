#pragma once
// The renderer's GPU-side pieces (private to renderer*.cpp): per-mesh buffers, textures, the lighting
// shader variants and their uploads.
#include <cstdint>
#include <memory>
#include <string>

#include "gl_objects.hpp"
#include "light_uniforms.hpp"
#include "normal_use.hpp"
#include "normals.hpp"
#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

class ShaderProgram;
struct FrameWindow;

namespace detail {

// Vertex attribute locations, as in the seed's shaders (colour added after them).
enum Attribute : GLuint { kPosition = 0, kTexCoord = 1, kNormal = 2, kColor = 3 };

/// One bit per shader feature; a scene only pays for the features it uses.
struct Variant {
  bool vertexShading = false;
  bool texture = false;
  bool color = false;
  bool doubleSided = false;
  bool srgb = false;
  bool faceDerivative = false;  ///< flat normals from dFdx/dFdy of the position
  bool noNormals = false;       ///< reads no normal stream
  bool targets = false;         ///< writes the relight targets instead of a colour
  ViewMode view = ViewMode::Combined;
  static Variant of(const ShadingNeeds& needs, const Settings& settings, bool targets);
  unsigned key() const;
  std::string defines() const;
};

const Material& materialOf(const Scene& scene, const Mesh& mesh);
ShadingNeeds shadingNeeds(const Scene& scene, const Mesh& mesh);

/// One scene mesh on the GPU: either the shaded streams for `key` (withNormals) or the mesh's own
/// positions, texture coordinates and colours, for variants that read no normal.
struct GpuMesh {
  bool built = false;
  bool withNormals = false;
  NormalSettings key;
  ShadedMesh shaded;  ///< the CPU copy; emptied after upload unless RendererOptions::keepCpuStreams
  /// `shaded` was built off the GL thread for `preparedKey` and not yet uploaded (prepareStreams).
  bool prepared = false;
  NormalSettings preparedKey;
  /// Face streams built on the CPU only for arrows and probes while the GPU draws derivative faces.
  ShadedMesh cpuFaces;
  GLsizei indexCount = 0;
  std::size_t fallbackNormals = 0;  ///< the shaded mesh's, kept when its CPU copy is released
  ShadingNeeds needs;
  gl::VertexArray vao;
  gl::Buffer vertices, texcoords, colors, indices;
};

struct GpuTexture {
  bool uploaded = false;
  bool srgb = false;
  gl::Texture texture;
};

/// A lighting variant with its uniform locations, looked up once when it is built (not per draw).
struct LightingProgram {
  std::unique_ptr<ShaderProgram> program;
  GLint wvp = -1, normalMatrix = -1, baseColor = -1, mirror = -1;
  LightUniforms light;
};

/// Builds the variant `v` into `slot`.
void buildLightingProgram(LightingProgram& slot, const Variant& v);

/// Uploads g.shaded; returns the number of buffers uploaded.
int uploadShaded(GpuMesh& g);
/// Uploads the mesh's own streams without normals; returns the number of buffers uploaded.
int uploadPositions(GpuMesh& g, const Mesh& mesh);
/// Uploads an image with its mip chain (made on the CPU).
void uploadTexture(GpuTexture& t, const Image& image, bool srgb);

/// True if GL's viewport can place the whole picture over `window` (then no off-axis frustum is needed).
bool viewportReaches(const FrameWindow& window, int height);
/// The clip-space scale and offset that make the viewport show `window` of the full picture (identity
/// when no window is given or the viewport reaches it).
glm::mat4 windowToClip(const FrameWindow* window, int width, int height);

/// Front faces and culling for one instance's draw: a mirroring world matrix reverses the screen-space
/// winding of every triangle, and a double-sided material is not culled. Returns whether it mirrors.
bool setFaceState(const glm::mat4& world, bool doubleSided);

/// The pixels (x, y, width, height) of a `width` x `height` target that the box `worldBounds` can cover
/// through `clipFromWorld` and `viewport`, a pixel wider on each side; the whole target if the box
/// reaches behind the eye. The relight pass shades only these: the rest is background.
glm::ivec4 coveredRect(const Bounds& worldBounds, const glm::dmat4& clipFromWorld, const glm::ivec4& viewport,
                       int width, int height);

}  // namespace detail
}  // namespace lightlab
