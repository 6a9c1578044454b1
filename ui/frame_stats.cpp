#include "frame_stats.hpp"

#include <imgui.h>

#include <cinttypes>
#include <cstdio>

#include "ui_map.hpp"

namespace lightlab {

std::string countersText(const EditorFrameCounters& editor, const RenderCounters& render) {
  char text[256];
  std::snprintf(text, sizeof text,
                "raster %" PRIu64 " | relight %" PRIu64 " | normals %" PRIu64 " | uploads %" PRIu64
                " | compiles %" PRIu64 " | frames %" PRIu64 " (ui-only %" PRIu64 ")",
                render.rasterizations, render.relightPasses, render.normalRecomputes, render.uploads,
                render.shaderCompiles, editor.frames, editor.uiOnlyFrames);
  return text;
}

void statsLine(const FrameStatsView& stats) {
  ImGui::TextDisabled("frame %.1f ms | %zu tris | normals %.2f ms", stats.frameMs, stats.triangles,
                      stats.normalsMs);
  const std::string counters = countersText(stats.editor, stats.render);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s", counters.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TextDisabled("%s", stats.glRenderer.c_str());
  // The GUI tests read the counters and the frame time from here, as a user reads the line.
  if (UiMap::enabled()) {
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.3f", stats.frameMs);
    UiMap::value("frameMs", ms);
    UiMap::value("counters", counters);
    UiMap::value("sceneDraws", std::to_string(stats.editor.sceneDraws));
  }
}

}  // namespace lightlab
