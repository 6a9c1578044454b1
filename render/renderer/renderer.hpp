#pragma once
// The renderer: draws a Scene under Settings with the seed's ambient + diffuse lighting into the
// render target it is given. It uploads only what changed and picks the shader variant the scene needs;
// with per-fragment shading it keeps the last rasterisation's per-pixel targets and relights from them
// while only the light or the view changes.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "camera.hpp"
#include "gl_objects.hpp"
#include "normal_matrix.hpp"
#include "normals.hpp"
#include "prepared_streams.hpp"
#include "render_target.hpp"
#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

/// What the renderer has done since it was made (cumulative), to show that a frame did only the work
/// its change called for: a light change relights, it does not rasterise, recompute or upload.
struct RenderCounters {
  std::uint64_t rasterizations = 0;    ///< passes over the scene's geometry
  std::uint64_t relightPasses = 0;     ///< full-screen shading passes from the cached per-pixel targets
  std::uint64_t normalRecomputes = 0;  ///< meshes whose shading normals were rebuilt on the CPU
  std::uint64_t uploads = 0;           ///< vertex/index buffer and texture uploads
  std::uint64_t shaderCompiles = 0;    ///< programs compiled and linked
  std::uint64_t frames = 0;            ///< draw() calls
};

/// What the last draw's pixel shows, read back from the cached targets (one pixel).
struct SurfaceSample {
  bool hit = false;  ///< false on the background, or when the last draw kept no per-pixel targets
  glm::vec3 position{0.0f};
  /// The world-space shading normal, unit length; zero when the last draw read no normals (the
  /// ambient view, diffuse 0, a black light).
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

/// What the last frame cost, for --stats and the editor's stats line.
struct RenderStats {
  double normalsMs = 0.0;  ///< time spent recomputing normals in this frame (0 if none)
  double uploadMs = 0.0;   ///< buffer and texture uploads this frame
  double drawMs = 0.0;     ///< CPU time issuing the draw calls (GPU work is asynchronous)
  std::size_t triangles = 0;
  /// Vertices of the drawn meshes (each mesh once) whose normal fell back to kFallbackNormal: only
  /// degenerate triangles around them, as geometry far from the origin in float gets.
  std::size_t fallbackNormals = 0;
  bool normalsRecomputed = false;
  int programsBuilt = 0;    ///< lighting shader variants compiled and linked this frame
  RenderCounters counters;  ///< cumulative, not per frame
};

struct RendererOptions {
  /// Keep each mesh's vertex streams on the CPU after upload (for arrows, probes, re-reads). A one-shot
  /// render turns this off: at 1M triangles the copy is 28 MB of a ~200 MB peak.
  bool keepCpuStreams = true;
  /// Keep the per-pixel targets and relight from them; off, every draw rasterises the finished
  /// picture (what a relit frame must equal, and the benchmarks' full redraw).
  bool relight = true;
};

/// A window of a larger picture, for rendering it in tiles: pixels [x, x + width) x [y, y + height)
/// (rows top-down) of a fullWidth x fullHeight picture, seen through that picture's camera.
struct FrameWindow {
  int fullWidth = 0, fullHeight = 0;
  int x = 0, y = 0;
  /// Draw through the off-axis frustum even where GL's viewport could reach (for tests of that path).
  bool forceFrustum = false;
};

/// Draws one scene; needs a current GL 3.3+ core context for its whole life.
class Renderer {
 public:
  explicit Renderer(RendererOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Replaces the scene (kept by pointer, must outlive the renderer or the next setScene).
  void setScene(const Scene* scene);
  /// The same, with streams prepareStreams built for it: a draw whose normal settings they were built
  /// for uploads them instead of building its own (counted as the normal recompute it replaces).
  void setScene(const Scene* scene, PreparedStreams prepared);
  const Scene* scene() const { return m_scene; }

  /// Builds the shaders that meshes with `needs` call for under `settings`, ready for a first draw into
  /// `target` (at its size), by drawing into it once: that draw's picture is to be cleared by the next.
  /// Meant to run while the scene still loads on another thread (see LoadOptions::onParsed). Drops the
  /// current scene. After drawNextDirect() it warms the straight draw (and leaves the relit one to the
  /// draw after). Leaves `target` bound, as draw does.
  void prepare(const Settings& settings, const std::vector<ShadingNeeds>& needs, const RenderTarget& target);

  /// Binds `target` and draws into it at viewport (0, 0, target.width, target.height), clearing it
  /// first; leaves `target` bound (for drawing and reading) when it returns. With a window, that
  /// viewport shows the window of the larger picture (an off-axis sub-frustum of its camera), so tiles
  /// put side by side make the picture drawn whole. With per-fragment shading into a single-sample
  /// framebuffer it rasterises into its own targets only when the camera, geometry, normal settings,
  /// normal matrix, size, sRGB or background changed, and otherwise draws one full-screen relight pass;
  /// per-vertex shading and MSAA draw in full. Callers that must find their own target bound after it,
  /// also when it throws, draw under a gl::ScopedTarget.
  void draw(const Settings& settings, const RenderTarget& target, const FrameWindow* window = nullptr);

  /// The next draw draws the picture straight, as a one-shot render does, and skips the relight
  /// targets; targetsPending() then asks for one more draw, with nothing changed, to make them. A new
  /// model's first picture comes sooner so (at 1M triangles the targets' first rasterisation, which
  /// writes three images, costs about twice a straight one), and the second draw's picture is the same.
  void drawNextDirect() { m_directNext = true; }
  /// The last draw was straight where relighting would have made targets: draw once more to make them.
  bool targetsPending() const { return m_targetsPending; }

  const RenderStats& stats() const { return m_stats; }
  /// Pixel (x, y) of the last draw, in its framebuffer's pixels with rows bottom-up as GL counts them:
  /// one pixel of the cached depth and normal, unprojected with the last camera. No hit on the
  /// background, or after a draw that kept no targets (per-vertex shading, MSAA). When it reads the
  /// targets it binds the last draw's target for reading again after.
  SurfaceSample sampleSurface(int x, int y) const;
  /// The camera of the last draw (for picking and gizmos).
  const CameraMatrices& camera() const { return m_camera; }
  /// The shaded mesh currently used for scene mesh `mesh` (built on demand).
  const ShadedMesh& shadedMesh(int mesh, const NormalSettings& settings);
  /// Builds and uploads scene mesh `mesh`'s streams if `settings` changed them since the last upload.
  void ensureUploaded(int mesh, const NormalSettings& settings);

  /// GL_RENDERER of the current context.
  static std::string glRendererName();

 private:
  void drawArrows(const Settings& settings, const glm::mat4& viewProj);
  void drawWireframe(const Settings& settings);
  /// One pass over the scene's geometry, into the relight targets or as the finished picture.
  void rasterize(const Settings& settings, const glm::vec3& direction, bool targets);
  /// Rasterises into the targets if their inputs changed, then draws the relight pass into `target`.
  void relight(const Settings& settings, const RenderTarget& target, const glm::vec3& direction);
  /// ensureUploaded, or with !withNormals any streams at all (the mesh's own, without normals).
  void ensureStreams(int mesh, const NormalSettings& settings, bool withNormals);

  struct Impl;
  std::unique_ptr<Impl> m_impl;
  RendererOptions m_options;
  bool m_directNext = false, m_targetsPending = false;
  const Scene* m_scene = nullptr;
  RenderStats m_stats;
  CameraMatrices m_camera;
  RenderTarget m_target;  ///< the last draw's
};

}  // namespace lightlab
