#include "lessons_pane.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "band_colors.hpp"
#include "editor_window.hpp"
#include "gl.hpp"
#include "legends.hpp"
#include "panels.hpp"
#include "presets.hpp"
#include "render_target.hpp"
#include "split_pane.hpp"
#include "sweep.hpp"
#include "ui_map.hpp"
#include "viewport_pane.hpp"

namespace lightlab {

namespace fs = std::filesystem;

void LessonsPane::apply(int index) {
  const std::vector<Preset>& presets = lessonPresets();
  if (index < 0 || index >= int(presets.size())) return;
  const Preset& p = presets[std::size_t(index)];
  Document& doc = m_ctx.doc;
  try {
    const std::string source = presetModelSource(p, editorConfigDir() / "presets");
    // The lessons' models are built-ins or a small embedded file: loaded here, at once, so the lesson's
    // settings below apply to its own scene (a background load would arrive after them).
    if (!doc.scene() || doc.scene()->source != source) {
      doc.cancelLoad();
      if (!doc.openNow(source)) return;
      m_viewport.syncScene();
    }
    // Only the settings change (one undo step at the frame's end); the budget stays the user's.
    Settings s = p.settings;
    s.load = doc.settings().load;
    doc.replaceSettings(s);
    doc.frameScene();
    m_split.state().mode = p.splitMode;
    m_split.state().difference = p.splitDifference;
    m_sweep.pause();
    m_preset = index;
    m_ctx.say("Lesson: " + p.name, false);
  } catch (const std::exception& e) {
    m_ctx.say(e.what(), true);
  }
}

void LessonsPane::section(const LightPanelState& light) {
  const std::vector<Preset>& presets = lessonPresets();
  ImGui::SetNextItemWidth(-FLT_MIN);
  const char* current = m_preset >= 0 ? presets[std::size_t(m_preset)].name.c_str() : "choose a lesson...";
  const bool open = ImGui::BeginCombo("##lesson", current);
  UiMap::item("lesson");
  if (open) {
    for (int i = 0; i < int(presets.size()); ++i) {
      if (ImGui::Selectable(presets[std::size_t(i)].name.c_str(), i == m_preset)) apply(i);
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

  m_split.section();

  ImGui::TextUnformatted("Light sweep");
  if (ImGui::Button(m_sweep.playing() ? "Pause##sweep" : "Play##sweep", ImVec2(70.0f, 0.0f))) {
    if (m_sweep.playing()) {
      m_sweep.pause();
    } else {
      m_sweep.play(sweepAzimuthOf(m_ctx.doc.settings().light.direction, light.azimuthDeg));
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

void LessonsPane::advance() {
  if (!m_sweep.playing()) return;
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - m_sweepLast).count();
  m_sweepLast = now;
  glm::vec3& direction = m_ctx.doc.settings().light.direction;
  direction = sweepDirection(direction, m_sweep.advance(dt));
  m_ctx.window.requestFrames(2);
}

void LessonsPane::exportSweep() {
  const Scene* scene = m_ctx.doc.scene();
  if (!scene) return;
  try {
    Settings s = m_ctx.doc.toDraw();
    s.output.width = std::clamp(m_ctx.viewportPixels().x, 1, m_viewport.maxShotSize());
    s.output.height = std::clamp(m_ctx.viewportPixels().y, 1, m_viewport.maxShotSize());
    const std::string& shotFolder = m_viewport.shotOptions().folder;
    const fs::path folder = shotFolder.empty() ? "." : shotFolder;
    std::error_code ec;
    fs::create_directories(folder, ec);
    const std::string out = (folder / (modelStem(scene->source) + "_sweep.png")).string();
    TiledRender tiles(s);
    const glm::ivec2 window = m_ctx.window.framebufferSize();
    const gl::ScopedTarget bound(tiles.tileTarget(), RenderTarget::window(window.x, window.y));
    const SweepResult r = renderSweep(m_viewport.renderer(), s, tiles,
                                      {m_sweep.fromDeg, m_sweep.toDeg, m_sweep.exportFrames}, out);
    std::cout << "lightlab: wrote " << r.files.size() - 1 << " frames and " << r.files.back() << "\n"
              << std::flush;
    m_ctx.say("Saved the sweep: " + r.files.front() + " .. " + r.files[r.files.size() - 2] + " and " +
                  r.files.back(),
              false);
  } catch (const std::exception& e) {
    m_ctx.say(e.what(), true);
  }
}

void LessonsPane::overlay() {
  const ViewportRect rect = m_ctx.layout.rect();
  if (UiMap::enabled()) {
    char text[96];
    std::snprintf(text, sizeof text, "%.0f %.0f %.0f %.0f", double(rect.origin.x), double(rect.origin.y),
                  double(rect.size.x), double(rect.size.y));
    UiMap::value("viewportRect", text);
  }
  if (m_ctx.doc.settings().view == ViewMode::Bands) {
    // Top right, under the split view's labels.
    bandsLegend(ImGui::GetBackgroundDrawList(), {rect.origin.x + rect.size.x - 210.0f, rect.origin.y + 34.0f},
                bandColor, kUnlitBandColor, kTerminatorColor);
    UiMap::value("bandsLegend", "shown");
  }
}

}  // namespace lightlab
