// The editor's classroom tools: lesson presets, the split view (side by side, A/B wipe, |A - B|) with
// its legend, and the light sweep (play, pause, speed, export as numbered PNGs and a contact sheet).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "band_colors.hpp"
#include "editor_app.hpp"
#include "editor_window.hpp"
#include "gl.hpp"
#include "legends.hpp"
#include "presets.hpp"
#include "sweep.hpp"
#include "ui_map.hpp"

namespace lightlab {

namespace fs = std::filesystem;

// ---- presets ------------------------------------------------------------------------------------

void Editor::applyPreset(int index) {
  const std::vector<Preset>& presets = lessonPresets();
  if (index < 0 || index >= int(presets.size())) return;
  const Preset& p = presets[std::size_t(index)];
  try {
    const std::string source = presetModelSource(p, editorConfigDir() / "presets");
    // The lessons' models are built-ins or a small embedded file: loaded here, at once, so the lesson's
    // settings below apply to its own scene (a background load would arrive after them).
    if (!m_scene || m_scene->source != source) {
      cancelLoad();
      if (!loadModelNow(source)) return;
    }
    // Only the settings change (one undo step at the frame's end); the budget stays the user's.
    Settings s = p.settings;
    s.load = m_settings.load;
    m_settings = s;
    m_orbit.fovDeg = s.camera.fovDeg;
    frameScene();
    m_lightUi.anglesOf = glm::vec3(0.0f);
    m_split.mode = p.splitMode;
    m_split.difference = p.splitDifference;
    m_sweep.pause();
    m_preset = index;
    setMessage("Lesson: " + p.name, false);
  } catch (const std::exception& e) {
    setMessage(e.what(), true);
  }
}

// ---- the sidebar section -------------------------------------------------------------------------

void Editor::lessonsPanel() {
  const std::vector<Preset>& presets = lessonPresets();
  ImGui::SetNextItemWidth(-FLT_MIN);
  const char* current = m_preset >= 0 ? presets[std::size_t(m_preset)].name.c_str() : "choose a lesson...";
  const bool open = ImGui::BeginCombo("##lesson", current);
  UiMap::item("lesson");
  if (open) {
    for (int i = 0; i < int(presets.size()); ++i) {
      if (ImGui::Selectable(presets[std::size_t(i)].name.c_str(), i == m_preset)) applyPreset(i);
      UiMap::item(("lesson:" + presets[std::size_t(i)].id).c_str());
    }
    ImGui::EndCombo();
  }
  if (m_preset >= 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.85f, 1.0f, 1.0f));
    ImGui::TextWrapped("%s", presets[std::size_t(m_preset)].explanation.c_str());
    ImGui::PopStyleColor();
    UiMap::value("lessonExplanation", presets[std::size_t(m_preset)].explanation);
  }

  ImGui::TextUnformatted("Split view");
  const SplitMode modes[] = {SplitMode::Off, SplitMode::SideBySide, SplitMode::Wipe, SplitMode::Difference};
  const char* names[] = {"Off", "Side by side", "Wipe", "|A - B|"};
  for (int i = 0; i < kSplitModes; ++i) {
    if (i > 0) ImGui::SameLine();
    if (ImGui::RadioButton(names[i], m_split.mode == modes[i])) m_split.mode = modes[i];
    UiMap::item((std::string("split:") + names[i]).c_str());
  }
  UiMap::value("splitMode", splitModeLabel(m_split.mode));
  ImGui::BeginDisabled(!m_split.active());
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::BeginCombo("##splitDifference", splitDifferenceLabel(m_split.difference))) {
    for (int i = 0; i < kSplitDifferences; ++i) {
      const auto d = SplitDifference(i);
      if (ImGui::Selectable(splitDifferenceLabel(d), d == m_split.difference)) m_split.difference = d;
    }
    ImGui::EndCombo();
  }
  UiMap::item("splitDifference");
  if (m_split.mode == SplitMode::Wipe) {
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::SliderFloat("##wipe", &m_split.wipe, 0.0f, 1.0f, "wipe %.2f (drag the divider)");
  }
  ImGui::EndDisabled();
  char wipe[32];
  std::snprintf(wipe, sizeof wipe, "%.3f", double(m_split.wipe));
  UiMap::value("splitWipe", wipe);

  ImGui::TextUnformatted("Light sweep");
  if (ImGui::Button(m_sweep.playing() ? "Pause##sweep" : "Play##sweep", ImVec2(70.0f, 0.0f))) {
    if (m_sweep.playing()) {
      m_sweep.pause();
    } else {
      m_sweep.play(sweepAzimuthOf(m_settings.light.direction, m_lightUi.azimuthDeg));
      m_sweepLast = std::chrono::steady_clock::now();
    }
  }
  UiMap::item("sweepPlay");
  UiMap::value("sweepPlaying", m_sweep.playing() ? "1" : "0");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::SliderFloat("##sweepSpeed", &m_sweep.speedDegPerSec, 5.0f, 180.0f, "%.0f deg/s");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  float range[2] = {m_sweep.fromDeg, m_sweep.toDeg};
  if (ImGui::DragFloat2("##sweepRange", range, 1.0f, -180.0f, 180.0f, "%.0f deg")) {
    m_sweep.fromDeg = range[0];
    m_sweep.toDeg = range[1];
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the arc: azimuth the light comes from, FROM and TO");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::InputInt("##sweepFrames", &m_sweep.exportFrames);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("frames of the exported sweep");
  m_sweep.exportFrames = std::clamp(m_sweep.exportFrames, 1, kMaxSweepFrames);
  if (ImGui::Button("Export sweep (PNGs + contact sheet)")) exportSweep();
  UiMap::item("sweepExport");
}

// ---- the light sweep ------------------------------------------------------------------------------

void Editor::advanceSweep() {
  if (!m_sweep.playing()) return;
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - m_sweepLast).count();
  m_sweepLast = now;
  m_settings.light.direction = sweepDirection(m_settings.light.direction, m_sweep.advance(dt));
  m_window.requestFrames(2);
}

void Editor::exportSweep() {
  if (!m_scene) return;
  try {
    Settings s = m_settings;
    s.camera = m_orbit.toSettings();
    s.output.width = std::clamp(viewportPixels().x, 1, m_maxShotSize);
    s.output.height = std::clamp(viewportPixels().y, 1, m_maxShotSize);
    s.output.background.a = 1.0f;
    const fs::path folder = m_shot.folder.empty() ? "." : m_shot.folder;
    std::error_code ec;
    fs::create_directories(folder, ec);
    const std::string out = (folder / (modelStem(m_scene->source) + "_sweep.png")).string();
    TiledRender tiles(s);
    const SweepResult r =
        renderSweep(*m_renderer, s, tiles, {m_sweep.fromDeg, m_sweep.toDeg, m_sweep.exportFrames}, out);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::cout << "lightlab: wrote " << r.files.size() - 1 << " frames and " << r.files.back() << "\n"
              << std::flush;
    setMessage("Saved the sweep: " + r.files.front() + " .. " + r.files[r.files.size() - 2] + " and " +
                   r.files.back(),
               false);
  } catch (const std::exception& e) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    setMessage(e.what(), true);
  }
}

// ---- the split view -------------------------------------------------------------------------------

bool Editor::splitTakesEvent(const InputEvent& e) {
  if (m_split.mode != SplitMode::Wipe) return false;
  const ViewportRect rect = viewportRect();
  const bool press = e.kind == InputEvent::Button && e.action == InputAction::Press;
  if (press && (ImGui::GetIO().WantCaptureMouse || !rect.contains({float(e.x), float(e.y)}))) return false;
  return m_split.drag.handle(e, rect.origin.x, rect.size.x, m_split.wipe);
}

bool Editor::drawSplitViewport(const Settings& s, glm::ivec2 size) {
  if (!m_split.active() || !m_scene) return false;
  if (!m_splitRenderer) m_splitRenderer = std::make_unique<SplitRenderer>();
  m_splitRenderer->setScene(m_scene.get());
  const int heatMaps = m_splitRenderer->counts().heatMaps;
  m_splitRenderer->draw(*m_renderer, m_split, s, RenderTarget::window(size.x, size.y), m_maxSamples);
  // The legend was laid out before this draw: one more (UI-only) frame shows the new statistics.
  if (m_splitRenderer->counts().heatMaps != heatMaps) m_window.requestFrames(1);
  return true;
}

std::vector<std::uint8_t> Editor::splitScreenshot(const Settings& s) {
  if (!m_splitRenderer) m_splitRenderer = std::make_unique<SplitRenderer>();
  m_splitRenderer->setScene(m_scene.get());
  return m_splitRenderer->compose(*m_renderer, m_split, s, s.output.width, s.output.height, m_maxSamples);
}

// Labels, the wipe's divider and the heat legend over the viewport.
void Editor::lessonOverlay() {
  if (UiMap::enabled()) {
    const ViewportRect r = viewportRect();
    char rect[96];
    std::snprintf(rect, sizeof rect, "%.0f %.0f %.0f %.0f", double(r.origin.x), double(r.origin.y),
                  double(r.size.x), double(r.size.y));
    UiMap::value("viewportRect", rect);
  }
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ViewportRect rect = viewportRect();
  if (m_settings.view == ViewMode::Bands) {
    // Top right, under the split view's labels.
    bandsLegend(dl, {rect.origin.x + rect.size.x - 210.0f, rect.origin.y + 34.0f}, bandColor, kUnlitBandColor,
                kTerminatorColor);
    UiMap::value("bandsLegend", "shown");
  }
  if (!m_split.active() || !m_splitRenderer) return;
  const SplitPair& pair = m_splitRenderer->pair();
  const SplitLayout l = splitLayout(m_split.mode, m_split.wipe, int(rect.size.x));
  const float top = rect.origin.y + 8.0f, x0 = rect.origin.x;
  const ImU32 text = IM_COL32(255, 255, 255, 255), shade = IM_COL32(0, 0, 0, 170);
  auto label = [&](float x, const std::string& s) {
    const ImVec2 size = ImGui::CalcTextSize(s.c_str());
    dl->AddRectFilled(ImVec2(x - 4.0f, top - 2.0f), ImVec2(x + size.x + 4.0f, top + size.y + 2.0f), shade,
                      3.0f);
    dl->AddText(ImVec2(x, top), text, s.c_str());
  };
  if (m_split.mode == SplitMode::Difference) {
    label(x0 + 10.0f, "|A - B|  " + pair.labelA.substr(3) + " vs " + pair.labelB.substr(3));
    heatLegend(dl, {x0 + 10.0f, top + ImGui::GetTextLineHeight() + 10.0f}, m_splitRenderer->diff());
    char stats[96];
    std::snprintf(stats, sizeof stats, "%d %.3f", m_splitRenderer->diff().max, m_splitRenderer->diff().mean);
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
  if (m_split.mode == SplitMode::Wipe) {
    const float cy = rect.origin.y + rect.size.y * 0.5f;
    const bool hot = m_split.drag.dragging() || std::abs(m_input.mouse().x - divider) <= WipeDrag::kWipeGrab;
    dl->AddCircleFilled(ImVec2(divider, cy), hot ? 9.0f : 7.0f, IM_COL32(255, 255, 255, 240), 20);
    dl->AddTriangleFilled(ImVec2(divider - 5.0f, cy), ImVec2(divider - 1.0f, cy - 4.0f),
                          ImVec2(divider - 1.0f, cy + 4.0f), IM_COL32(40, 40, 40, 255));
    dl->AddTriangleFilled(ImVec2(divider + 5.0f, cy), ImVec2(divider + 1.0f, cy + 4.0f),
                          ImVec2(divider + 1.0f, cy - 4.0f), IM_COL32(40, 40, 40, 255));
  }
}

}  // namespace lightlab
