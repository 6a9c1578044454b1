#pragma once
// The viewport pane: the renderer (and the next one, prepared while a file loads), the viewport's image,
// the pixel probe with its pins, the gizmo over the picture, and screenshots. Its caches are keyed on the
// document's generation.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dialogs.hpp"
#include "editor_context.hpp"
#include "frame_stats.hpp"
#include "probe.hpp"
#include "probe_locator.hpp"
#include "probe_pins.hpp"
#include "render_target.hpp"
#include "renderer.hpp"
#include "viewport_view.hpp"

namespace lightlab {

struct EditorWindows;
class SplitPane;

class ViewportPane {
 public:
  explicit ViewportPane(EditorContext& context);

  Renderer& renderer() { return *m_renderer; }
  /// The renderers' counters since the editor started (replaced renderers included).
  RenderCounters renderCounters() const;
  const EditorFrameCounters& frameCounters() const { return m_counters; }
  const std::string& glRenderer() const { return m_glRenderer; }
  double normalsMs() const { return m_normalsMs; }
  int maxSamples() const { return m_maxSamples; }
  int maxShotSize() const { return m_maxShotSize; }

  /// The load's news: prepare the next renderer's shaders, or take the adopted scene's streams.
  void onLoad(LoadNews& news);
  /// Hands the renderer the document's scene if it is a new one (by its generation).
  void syncScene();
  /// The pivot and pin clicks need the surface under a window point; Shift+click pins it (true: taken).
  bool pinClick(const InputEvent& event, bool probeShown);
  SurfaceHit pickAt(glm::vec2 mouse, bool needTriangle);
  ShadedMeshSource shadedSource();
  void updateProbe(bool probeShown);
  /// Draws the picture (or the split view) and shows it; notes whether the scene was drawn.
  void draw(SplitPane& split);
  bool sceneDrawn() const { return m_sceneDrawn; }
  /// After the frame is shown: counts it, and times the first picture of a new scene.
  void afterPresent();

  // The ImGui parts: the gizmo and the probe's marks over the picture (the drag's label in azimuth near
  // the panel's `azimuthHintDeg` at the poles), the probe window.
  void overlay(bool probeShown, bool sideBySide, float azimuthHintDeg);
  void probeWindowFrame(bool* probeShown);

  ScreenshotOptions& shotOptions() { return m_shot; }
  void takeScreenshot(SplitPane& split);

 private:
  ProbeSample probeAt(const SurfaceHit& hit);
  void reportFallbackNormals(std::size_t count);
  /// The window's framebuffer, which a draw elsewhere binds again when it ends.
  RenderTarget windowTarget() const;
  void annotateShot(std::vector<std::uint8_t>& pixels, int width, int height, const Settings& settings);

  /// What the probe last cast for, so the light alone only re-evaluates the shading.
  struct ProbeCache {
    glm::vec2 mouse{-1.0f};
    CameraSettings camera;
    NormalSettings normals;
    std::uint64_t generation = 0;
  };

  EditorContext& m_ctx;
  std::unique_ptr<Renderer> m_renderer;
  /// The loading scene's renderer, its shaders built while the file loads; replaces m_renderer.
  std::unique_ptr<Renderer> m_nextRenderer;
  RenderCounters m_retiredCounters;  ///< what replaced renderers counted, so the stats keep adding
  std::uint64_t m_generation = 0;    ///< of the scene the renderer holds
  PreparedStreams m_streams;         ///< the adopted scene's first draw, built by the loader
  ViewportView m_view;
  int m_maxSamples = 0, m_maxShotSize = 4096;
  std::string m_glRenderer;
  std::string m_msaaReported;  ///< the MSAA failure last said, so it is said once
  EditorFrameCounters m_counters;
  bool m_sceneDrawn = false;  ///< this frame drew the scene (else it was UI-only)
  double m_normalsMs = 0.0;
  std::size_t m_fallbackNormals = 0;  ///< last reported
  bool m_timeFirstPicture = false;    ///< report the time to the first picture after the next draw
  double m_firstPictureMs = -1.0;     ///< of the last load, for the GUI tests

  SurfaceHit m_hit;
  ProbeSample m_probe;
  ProbePins m_pins;
  ProbeCache m_probeCache;
  ProbeLocator m_locator;  ///< the probed triangle from the image's point, not a cast over every triangle
  ScreenshotOptions m_shot;
};

}  // namespace lightlab
