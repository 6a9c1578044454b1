#pragma once
// The split view pane: what it compares (SplitState), its renderer for side B and the targets of both
// sides (only while it shows), the wipe's drag, its sidebar section and its labels over the viewport.
#include <cstdint>
#include <memory>
#include <vector>

#include "editor_context.hpp"
#include "split_renderer.hpp"
#include "split_view.hpp"

namespace lightlab {

class SplitPane {
 public:
  explicit SplitPane(EditorContext& context) : m_ctx(context) {}

  bool active() const { return m_state.active(); }
  SplitState& state() { return m_state; }
  /// The wipe's divider takes the drags that start on it.
  bool takesEvent(const InputEvent& event);
  /// Draws the split view into the window with `a` as side A; true if a side was rendered afresh.
  bool draw(Renderer& a, const Settings& settings, glm::ivec2 size, int maxSamples);
  /// The split view as shown, at the settings' output size, for a screenshot.
  std::vector<std::uint8_t> screenshot(Renderer& a, const Settings& settings, int maxSamples);
  /// Drops the sides' renderer and targets (the split view is off).
  void release() { m_renderer.reset(); }

  /// The sidebar's "Split view" controls.
  void section();
  /// The sides' labels, the wipe's divider and the difference legend over the viewport.
  void overlay();

 private:
  SplitRenderer& sides();

  EditorContext& m_ctx;
  SplitState m_state;
  std::unique_ptr<SplitRenderer> m_renderer;  ///< only while the split view shows
};

}  // namespace lightlab
