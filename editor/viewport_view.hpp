#pragma once
// The editor's viewport image: drawn into an offscreen target of its own only when what the picture
// depends on changed, and copied to the window every frame, so a frame caused by the UI alone costs a
// blit under ImGui, not a rasterisation of the scene.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>

#include "offscreen.hpp"
#include "renderer.hpp"
#include "settings.hpp"

namespace lightlab {

/// What the viewport's last image shows at one pixel.
struct ViewportSample {
  enum Kind {
    Background,  ///< nothing drawn there: no hit, and nothing to cast
    Surface,     ///< the renderer's cached targets gave the point and its normal
    Depth,       ///< no cached targets: the point from the image's depth buffer, no normal
    Unknown,     ///< multisampled, no targets: the image cannot tell; the caller ray-casts
  };
  Kind kind = Background;
  SurfaceSample surface;  ///< position set for Surface and Depth, normal for Surface only
};

/// The viewport's offscreen image and when it is redrawn.
class ViewportView {
 public:
  /// Redraws the scene into the view's target if `settings`, the size, the MSAA samples or the scene
  /// (its `generation`: the document's number for the scene the renderer holds) changed since the last
  /// draw, or after invalidate(). Returns true if it drew. Throws what the renderer throws (the target
  /// stays marked stale, so the next frame tries again). When it draws, also when the draw throws, it
  /// leaves the window bound at viewport (0, 0, size).
  bool update(Renderer& renderer, const Settings& settings, glm::ivec2 size, int samples,
              std::uint64_t generation);
  /// The image shows `settings` (the camera included) as it stands, and `renderer`'s cached targets are
  /// still the ones its draw left: no other draw through the renderer (a screenshot, a sweep, the split
  /// view) has replaced them since, which update() notices by itself too.
  bool current(const Renderer& renderer, const Settings& settings) const {
    return m_valid && settings == m_drawn && renderer.stats().counters.frames == m_rendererFrames;
  }
  /// The next update redraws (the picture was drawn straight and the relight targets are still to make).
  void invalidate() { m_valid = false; }
  /// Clears the window's framebuffer (`windowSize` pixels) and copies the last image to its bottom left.
  void present(glm::ivec2 windowSize) const;
  /// Pixel (x, y) of the image, rows top-down, in framebuffer pixels of the viewport. When there
  /// is an image to read, it leaves the window bound at the image's viewport.
  ViewportSample sample(const Renderer& renderer, glm::ivec2 pixel) const;
  /// The MSAA sample count in use (0 when off or refused), and why it was refused ("" if not).
  int samples() const { return m_msaa ? m_msaa->samples() : 0; }
  const std::string& msaaError() const { return m_msaaError; }

 private:
  void ensureTargets(glm::ivec2 size, int samples);

  std::unique_ptr<OffscreenTarget> m_image;  ///< single-sample colour + depth: what the window shows
  std::unique_ptr<OffscreenTarget> m_msaa;   ///< only while the settings ask for MSAA
  std::string m_msaaError;
  bool m_valid = false;
  Settings m_drawn;
  glm::ivec2 m_size{0};
  int m_samples = -1;
  std::uint64_t m_generation = 0;
  std::uint64_t m_rendererFrames = 0;  ///< the renderer's draw count after this view's own draw
};

}  // namespace lightlab
