#pragma once
// The lessons pane: the lesson presets with their explanation, the light sweep (play, pause, speed,
// export as numbered PNGs and a contact sheet) and the cosine bands' legend.
#include <chrono>

#include "editor_context.hpp"
#include "light_sweep.hpp"

namespace lightlab {

class SplitPane;
class ViewportPane;
struct LightPanelState;

class LessonsPane {
 public:
  LessonsPane(EditorContext& context, SplitPane& split, ViewportPane& viewport)
      : m_ctx(context), m_split(split), m_viewport(viewport) {}

  /// The sidebar's section: the lesson chooser, the split view's controls, the sweep's.
  void section(const LightPanelState& light);
  /// Turns the light while the sweep plays.
  void advance();
  bool playing() const { return m_sweep.playing(); }
  /// The legend of the bands view over the viewport.
  void overlay();

 private:
  void apply(int index);
  void exportSweep();

  EditorContext& m_ctx;
  SplitPane& m_split;
  ViewportPane& m_viewport;
  SweepPlayer m_sweep;
  std::chrono::steady_clock::time_point m_sweepLast;
  int m_preset = -1;  ///< the lesson last loaded, whose explanation the section shows
};

}  // namespace lightlab
