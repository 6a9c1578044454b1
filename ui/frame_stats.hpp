#pragma once
// The stats line at the foot of the panel: the last frame's time, the scene's size and the counters
// that show what the frames did (scene rasterisations, relight passes, recomputes, uploads, compiles).
#include <cstddef>
#include <cstdint>
#include <string>

#include "renderer.hpp"

namespace lightlab {

/// What the editor's frames did since it started, beside the renderer's own counters.
struct EditorFrameCounters {
  std::uint64_t frames = 0;        ///< editor frames presented
  std::uint64_t uiOnlyFrames = 0;  ///< frames that drew no scene: the last viewport image under ImGui
  std::uint64_t sceneDraws = 0;    ///< frames that called Renderer::draw for the viewport
};

/// Everything the stats line shows.
struct FrameStatsView {
  double frameMs = 0.0;
  double normalsMs = 0.0;
  std::size_t triangles = 0;
  EditorFrameCounters editor;
  RenderCounters render;
  std::string glRenderer;
};

/// "raster N | relight N | normals N | uploads N | compiles N | frames N (ui-only N)": the counters as
/// the stats line and the GUI tests read them.
std::string countersText(const EditorFrameCounters& editor, const RenderCounters& render);

/// Draws the stats line (three lines of disabled text) and records it for the UI map.
void statsLine(const FrameStatsView& stats);

}  // namespace lightlab
