#pragma once
// Legends the editor draws over the viewport: the difference heat map's scale in 1/255 steps (with the
// max and mean), and the cosine bands' N.L = 0.0 .. 1.0 in steps of 0.1 with the terminator. They draw
// with ImGui only; the tick choice is plain logic.
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "error_map.hpp"
#include "image_diff.hpp"

struct ImDrawList;

namespace lightlab {

/// The differences (in 1/255) the heat legend labels: every step 0..scaleMax when there are at most
/// kHeatEveryStep of them, else 0, 1, scaleMax and evenly spaced whole steps between (at most 8 labels).
inline constexpr int kHeatEveryStep = 16;
std::vector<int> heatLegendTicks(int scaleMax);

/// The heat legend with its top-left at (x, y): a swatch per step or a ramp, the labels, then
/// "max N/255, mean M/255, K% of pixels differ". Returns its size.
glm::vec2 heatLegend(ImDrawList* dl, glm::vec2 topLeft, const DiffStats& stats);

/// The bands' edges: 0.0, 0.1, ..., 1.0 (the band [edge k, edge k+1) drawn in bandColor(k)).
std::vector<float> bandEdges();

/// The cosine bands' legend: ten swatches of bandColor(band index 0..9) labelled with their N.L range,
/// the unlit side (N.L <= 0) in `unlitColor` and the terminator line (N.L = 0) in `terminatorColor`.
/// Returns its size.
glm::vec2 bandsLegend(ImDrawList* dl, glm::vec2 topLeft, const std::function<glm::vec3(int band)>& bandColor,
                      const glm::vec3& unlitColor, const glm::vec3& terminatorColor);

/// The error map's legend (ramp, ticks in degrees, title) with its bottom-right corner at `corner`.
void errorMapLegend(glm::vec2 corner, float scaleDeg, ErrorMapMeasure measure);

}  // namespace lightlab
