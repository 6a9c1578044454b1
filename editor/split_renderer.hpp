#pragma once
// The split view drawn: A with the editor's renderer and B with a second one (each keeps its own cached
// targets, so a light drag redraws cheaply), into offscreen targets shown side by side, under the A/B
// wipe, or as the |A - B| heat map computed from their read-backs when either changed.
#include <cstdint>
#include <memory>
#include <vector>

#include "gl_objects.hpp"
#include "image_diff.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"
#include "split_view.hpp"

namespace lightlab {

class SplitRenderer {
 public:
  SplitRenderer();
  ~SplitRenderer();
  /// The scene both sides draw (kept by pointer, as Renderer::setScene) and the document's number for
  /// it, which the cached sides are keyed on. Called every frame the split view shows.
  void setScene(const Scene* scene, std::uint64_t generation);

  /// Draws the split view into `into` (the window's framebuffer, at its size), A through `a`, and
  /// leaves `into` bound, also when a side's draw throws. `maxSamples` is the context's GL_MAX_SAMPLES.
  void draw(Renderer& a, const SplitState& state, const Settings& current, const RenderTarget& into,
            int maxSamples);
  /// The split view as draw() shows it, at width x height, top-down RGBA8 (for screenshots): both sides
  /// rendered afresh at that size, composed on the CPU, with the wipe's divider drawn in. Leaves the
  /// window bound, at viewport (0, 0, width, height).
  std::vector<std::uint8_t> compose(Renderer& a, const SplitState& state, const Settings& current, int width,
                                    int height, int maxSamples);

  const SplitPair& pair() const { return m_pair; }
  /// The last difference image's statistics (valid in SplitMode::Difference once drawn).
  const DiffStats& diff() const { return m_diff; }
  int heatMax() const { return heatScaleMax(m_diff); }
  /// How often each side was rendered and the heat map recomputed (the tests' and the stats' view of
  /// "only when something changed").
  struct Counts {
    int aRenders = 0, bRenders = 0, heatMaps = 0;
  };
  const Counts& counts() const { return m_counts; }

 private:
  struct Side {
    std::unique_ptr<OffscreenTarget> target, resolved;  ///< resolved only when multisampled
    Settings drawn;
    int width = 0, height = 0;
    std::uint64_t generation = 0;
    bool valid = false;
    GLuint readFbo = 0;  ///< the single-sample framebuffer holding the picture
  };
  bool renderSide(Renderer& r, Side& side, const Settings& s, int width, int height, int maxSamples);
  void updateHeat(int width, int height);
  void blitSide(const Side& side, GLuint into, int srcX, int dstX, int shownWidth, int height) const;

  std::unique_ptr<Renderer> m_b;
  std::uint64_t m_generation = 0;
  Side m_a, m_bSide;
  SplitPair m_pair;
  DiffStats m_diff;
  bool m_heatValid = false;
  gl::Texture m_heatTexture;
  gl::Framebuffer m_heatFbo;
  int m_heatW = 0, m_heatH = 0;
  Counts m_counts;
};

}  // namespace lightlab
