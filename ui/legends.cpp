#include "legends.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lightlab {

namespace {

ImU32 toColor(glm::u8vec3 c) {
  return IM_COL32(c.r, c.g, c.b, 255);
}

ImU32 toColor(const glm::vec3& c) {
  const glm::vec3 v = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
  return IM_COL32(int(v.r), int(v.g), int(v.b), 255);
}

constexpr ImU32 kPanel = IM_COL32(20, 20, 24, 215);
constexpr ImU32 kText = IM_COL32(235, 235, 235, 255);

}  // namespace

std::vector<int> heatLegendTicks(int scaleMax) {
  scaleMax = std::max(scaleMax, 1);
  std::vector<int> ticks;
  if (scaleMax <= kHeatEveryStep) {
    for (int d = 0; d <= scaleMax; ++d) ticks.push_back(d);
    return ticks;
  }
  ticks = {0, 1};
  // Five evenly spaced steps between 1 and the top, rounded to whole 1/255 steps.
  for (int k = 1; k <= 5; ++k) {
    const int d = 1 + int(std::lround(double(scaleMax - 1) * k / 6.0));
    if (d > ticks.back() && d < scaleMax) ticks.push_back(d);
  }
  ticks.push_back(scaleMax);
  return ticks;
}

glm::vec2 heatLegend(ImDrawList* dl, glm::vec2 topLeft, const DiffStats& stats) {
  const int top = heatScaleMax(stats);
  const std::vector<int> ticks = heatLegendTicks(top);
  const float lineH = ImGui::GetTextLineHeight();
  const float rampW = 256.0f, rampH = 14.0f, pad = 6.0f;
  char summary[128];
  std::snprintf(summary, sizeof summary, "|A - B| in 1/255: max %d, mean %.2f, %.1f%% of pixels differ",
                stats.max, stats.mean,
                stats.pixels ? 100.0 * double(stats.differing) / double(stats.pixels) : 0.0);
  const float width = std::max(rampW, ImGui::CalcTextSize(summary).x) + 2.0f * pad;
  const float height = pad + lineH + 4.0f + rampH + 2.0f + lineH + pad;
  const ImVec2 o(topLeft.x, topLeft.y);
  dl->AddRectFilled(o, ImVec2(o.x + width, o.y + height), kPanel, 4.0f);
  dl->AddText(ImVec2(o.x + pad, o.y + pad), kText, summary);
  const float y0 = o.y + pad + lineH + 4.0f;
  // Steps 0..top each get an equal slot, so every 1/255 step is its own swatch when there are few.
  const float slot = rampW / float(top + 1);
  for (int d = 0; d <= top; ++d) {
    const float x0 = o.x + pad + slot * float(d);
    dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x0 + std::max(slot, 1.0f), y0 + rampH),
                      toColor(heatColor(d, top)));
  }
  dl->AddRect(ImVec2(o.x + pad, y0), ImVec2(o.x + pad + rampW, y0 + rampH), IM_COL32(160, 160, 160, 255));
  float lastRight = -1e9f;
  for (int d : ticks) {
    char label[16];
    std::snprintf(label, sizeof label, "%d", d);
    const float w = ImGui::CalcTextSize(label).x;
    const float cx = o.x + pad + slot * (float(d) + 0.5f);
    const float x = std::clamp(cx - w * 0.5f, o.x + pad, o.x + pad + rampW - w);
    if (x <= lastRight + 3.0f) continue;  // no overlapping labels
    dl->AddLine(ImVec2(cx, y0 + rampH), ImVec2(cx, y0 + rampH + 2.0f), kText);
    dl->AddText(ImVec2(x, y0 + rampH + 2.0f), kText, label);
    lastRight = x + w;
  }
  return {width, height};
}

std::vector<float> bandEdges() {
  std::vector<float> edges;
  for (int k = 0; k <= 10; ++k) edges.push_back(float(k) / 10.0f);
  return edges;
}

glm::vec2 bandsLegend(ImDrawList* dl, glm::vec2 topLeft, const std::function<glm::vec3(int band)>& bandColor,
                      const glm::vec3& unlitColor, const glm::vec3& terminatorColor) {
  const std::vector<float> edges = bandEdges();
  const float lineH = ImGui::GetTextLineHeight();
  const float pad = 6.0f, swatch = 14.0f;
  const char* title = "N.L in bands of 0.1";
  const float labelW = ImGui::CalcTextSize("0.9 - 1.0").x;
  const float width = std::max(ImGui::CalcTextSize(title).x, swatch + 6.0f + labelW + 40.0f) + 2.0f * pad;
  const int bands = int(edges.size()) - 1;
  const float rowH = std::max(swatch, lineH) + 2.0f;
  const float height = pad + lineH + 4.0f + rowH * float(bands + 2) + pad;
  const ImVec2 o(topLeft.x, topLeft.y);
  dl->AddRectFilled(o, ImVec2(o.x + width, o.y + height), kPanel, 4.0f);
  dl->AddText(ImVec2(o.x + pad, o.y + pad), kText, title);
  float y = o.y + pad + lineH + 4.0f;
  // The brightest band on top, as the lit side reads.
  for (int k = bands - 1; k >= 0; --k, y += rowH) {
    dl->AddRectFilled(ImVec2(o.x + pad, y), ImVec2(o.x + pad + swatch, y + swatch), toColor(bandColor(k)));
    char label[32];
    std::snprintf(label, sizeof label, "%.1f - %.1f", double(edges[std::size_t(k)]),
                  double(edges[std::size_t(k) + 1]));
    dl->AddText(ImVec2(o.x + pad + swatch + 6.0f, y + (swatch - lineH) * 0.5f), kText, label);
  }
  dl->AddRectFilled(ImVec2(o.x + pad, y), ImVec2(o.x + pad + swatch, y + swatch), toColor(unlitColor));
  dl->AddRect(ImVec2(o.x + pad, y), ImVec2(o.x + pad + swatch, y + swatch), IM_COL32(120, 120, 120, 255));
  dl->AddText(ImVec2(o.x + pad + swatch + 6.0f, y + (swatch - lineH) * 0.5f), kText, "unlit, N.L <= 0");
  y += rowH;
  const float ly = y + swatch * 0.5f;
  dl->AddLine(ImVec2(o.x + pad, ly), ImVec2(o.x + pad + swatch, ly), toColor(terminatorColor), 2.0f);
  dl->AddText(ImVec2(o.x + pad + swatch + 6.0f, y + (swatch - lineH) * 0.5f), kText, "terminator, N.L = 0");
  return {width, height};
}

void errorMapLegend(glm::vec2 corner, float scaleDeg, ErrorMapMeasure measure) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float w = 290.0f, barH = 14.0f, pad = 8.0f;
  // Without a reference the number to know is where the choice stops mattering.
  const char* note =
      measure == ErrorMapMeasure::Disagreement ? "below 0.1 deg the weighting does not matter" : nullptr;
  const float noteH = note ? ImGui::GetTextLineHeight() : 0.0f;
  const ImVec2 lo(corner.x - w - 2.0f * pad, corner.y - barH - 44.0f - noteH);
  dl->AddRectFilled(lo, ImVec2(corner.x, corner.y), IM_COL32(0, 0, 0, 190), 4.0f);
  const char* title = errorMapTitle(measure);
  dl->AddText(ImVec2(lo.x + pad, lo.y + 4.0f), IM_COL32(235, 235, 235, 255), title);
  if (note) dl->AddText(ImVec2(lo.x + pad, lo.y + 4.0f + noteH), IM_COL32(190, 190, 190, 255), note);
  const float x0 = lo.x + pad, y0 = lo.y + 22.0f + noteH;
  const int n = 64;
  for (int i = 0; i < n; ++i) {
    const glm::u8vec3 c = errorRamp((float(i) + 0.5f) / float(n));
    dl->AddRectFilled(ImVec2(x0 + w * float(i) / n, y0), ImVec2(x0 + w * float(i + 1) / n, y0 + barH),
                      IM_COL32(c.r, c.g, c.b, 255));
  }
  for (int k = 0; k <= 4; k += 2) {
    const float v = scaleDeg * float(k) / 4.0f, x = x0 + w * float(k) / 4.0f;
    char buf[32];
    std::snprintf(buf, sizeof buf, k == 4 ? "%g deg+" : "%g", double(v));
    const float tw = ImGui::CalcTextSize(buf).x;
    dl->AddLine(ImVec2(x, y0 + barH), ImVec2(x, y0 + barH + 3.0f), IM_COL32(235, 235, 235, 255));
    dl->AddText(ImVec2(std::min(x - tw * 0.5f, corner.x - pad - tw), y0 + barH + 3.0f),
                IM_COL32(235, 235, 235, 255), buf);
  }
}

}  // namespace lightlab
