#include "split_pane.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor_window.hpp"
#include "gl.hpp"
#include "legends.hpp"
#include "render_target.hpp"
#include "ui_map.hpp"

namespace lightlab {

SplitRenderer& SplitPane::sides() {
  if (!m_renderer) m_renderer = std::make_unique<SplitRenderer>();
  m_renderer->setScene(m_ctx.doc.scene(), m_ctx.doc.generation());
  return *m_renderer;
}

bool SplitPane::takesEvent(const InputEvent& e) {
  if (m_state.mode != SplitMode::Wipe) return false;
  const ViewportRect rect = m_ctx.layout.rect();
  const bool press = e.kind == InputEvent::Button && e.action == InputAction::Press;
  if (press && (ImGui::GetIO().WantCaptureMouse || !rect.contains({float(e.x), float(e.y)}))) return false;
  return m_state.drag.handle(e, rect.origin.x, rect.size.x, m_state.wipe);
}

bool SplitPane::draw(Renderer& a, const Settings& s, glm::ivec2 size, int maxSamples) {
  const glm::ivec2 window = m_ctx.window.framebufferSize();
  RenderTarget::window(window.x, window.y).bind();
  glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  SplitRenderer& r = sides();
  const SplitRenderer::Counts before = r.counts();
  r.draw(a, m_state, s, RenderTarget::window(size.x, size.y), maxSamples);
  // The legend was laid out before this draw: one more (UI-only) frame shows the new statistics.
  if (r.counts().heatMaps != before.heatMaps) m_ctx.window.requestFrames(1);
  return r.counts().aRenders + r.counts().bRenders != before.aRenders + before.bRenders;
}

std::vector<std::uint8_t> SplitPane::screenshot(Renderer& a, const Settings& s, int maxSamples) {
  return sides().compose(a, m_state, s, s.output.width, s.output.height, maxSamples);
}

void SplitPane::section() {
  ImGui::TextUnformatted("Split view");
  const SplitMode modes[] = {SplitMode::Off, SplitMode::SideBySide, SplitMode::Wipe, SplitMode::Difference};
  const char* names[] = {"Off", "Side by side", "Wipe", "|A - B|"};
  for (int i = 0; i < kSplitModes; ++i) {
    if (i > 0) ImGui::SameLine();
    if (ImGui::RadioButton(names[i], m_state.mode == modes[i])) m_state.mode = modes[i];
    UiMap::item((std::string("split:") + names[i]).c_str());
  }
  UiMap::value("splitMode", splitModeLabel(m_state.mode));
  ImGui::BeginDisabled(!m_state.active());
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::BeginCombo("##splitDifference", splitDifferenceLabel(m_state.difference))) {
    for (int i = 0; i < kSplitDifferences; ++i) {
      const auto d = SplitDifference(i);
      if (ImGui::Selectable(splitDifferenceLabel(d), d == m_state.difference)) m_state.difference = d;
    }
    ImGui::EndCombo();
  }
  UiMap::item("splitDifference");
  if (m_state.mode == SplitMode::Wipe) {
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::SliderFloat("##wipe", &m_state.wipe, 0.0f, 1.0f, "wipe %.2f (drag the divider)");
  }
  ImGui::EndDisabled();
  char wipe[32];
  std::snprintf(wipe, sizeof wipe, "%.3f", double(m_state.wipe));
  UiMap::value("splitWipe", wipe);
}

void SplitPane::overlay() {
  if (!m_state.active() || !m_renderer) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ViewportRect rect = m_ctx.layout.rect();
  const SplitPair& pair = m_renderer->pair();
  const SplitLayout l = splitLayout(m_state.mode, m_state.wipe, int(rect.size.x));
  const float top = rect.origin.y + 8.0f, x0 = rect.origin.x;
  const ImU32 text = IM_COL32(255, 255, 255, 255), shade = IM_COL32(0, 0, 0, 170);
  auto label = [&](float x, const std::string& s) {
    const ImVec2 size = ImGui::CalcTextSize(s.c_str());
    dl->AddRectFilled(ImVec2(x - 4.0f, top - 2.0f), ImVec2(x + size.x + 4.0f, top + size.y + 2.0f), shade,
                      3.0f);
    dl->AddText(ImVec2(x, top), text, s.c_str());
  };
  if (m_state.mode == SplitMode::Difference) {
    label(x0 + 10.0f, "|A - B|  " + pair.labelA.substr(3) + " vs " + pair.labelB.substr(3));
    heatLegend(dl, {x0 + 10.0f, top + ImGui::GetTextLineHeight() + 10.0f}, m_renderer->diff());
    char stats[96];
    std::snprintf(stats, sizeof stats, "%d %.3f", m_renderer->diff().max, m_renderer->diff().mean);
    UiMap::value("splitDiff", stats);
    return;
  }
  // The divider in window units (l counts window units here: the layout of the viewport's width).
  const float divider = x0 + float(l.dividerX);
  label(x0 + 10.0f, pair.labelA);
  const float bw = ImGui::CalcTextSize(pair.labelB.c_str()).x;
  label(std::max(divider + 10.0f, x0 + rect.size.x - bw - 14.0f), pair.labelB);
  dl->AddLine(ImVec2(divider, rect.origin.y), ImVec2(divider, rect.origin.y + rect.size.y),
              IM_COL32(255, 255, 255, 230), 2.0f);
  if (m_state.mode == SplitMode::Wipe) {
    const float cy = rect.origin.y + rect.size.y * 0.5f;
    const bool hot =
        m_state.drag.dragging() || std::abs(m_ctx.input.mouse().x - divider) <= WipeDrag::kWipeGrab;
    dl->AddCircleFilled(ImVec2(divider, cy), hot ? 9.0f : 7.0f, IM_COL32(255, 255, 255, 240), 20);
    dl->AddTriangleFilled(ImVec2(divider - 5.0f, cy), ImVec2(divider - 1.0f, cy - 4.0f),
                          ImVec2(divider - 1.0f, cy + 4.0f), IM_COL32(40, 40, 40, 255));
    dl->AddTriangleFilled(ImVec2(divider + 5.0f, cy), ImVec2(divider + 1.0f, cy + 4.0f),
                          ImVec2(divider + 1.0f, cy - 4.0f), IM_COL32(40, 40, 40, 255));
  }
}

}  // namespace lightlab
