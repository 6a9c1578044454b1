// The editor's Accuracy window: measuring on the worker, its progress and Cancel, marking a report
// stale, and applying a clicked choice as one undoable edit.
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <thread>

#include "accuracy_worker.hpp"
#include "editor_app.hpp"
#include "editor_window.hpp"
#include "error_map_view.hpp"
#include "legends.hpp"
#include "ui_map.hpp"

namespace lightlab {

namespace {

// What a report depends on: the settings without the choices it measures, so applying one of them
// from the plot keeps the report current.
Settings measuredBasis(Settings s) {
  const Settings defaults;
  s.normals.mode = defaults.normals.mode;
  s.normals.weighting = defaults.normals.weighting;
  s.normals.weld = defaults.normals.weld;
  s.shading = defaults.shading;
  s.output.msaa = defaults.output.msaa;
  s.normalMatrix = defaults.normalMatrix;
  return s;
}

}  // namespace

void Editor::accuracyWindow() {
  if (!m_windows.accuracy) return;
  m_accuracy.stale = m_accuracy.hasReport &&
                     (m_scene.get() != m_accuracyScene || !m_scene || m_scene->source != m_accuracySource ||
                      !(measuredBasis(m_settings) == measuredBasis(m_accuracySettings)));
  ImGui::SetNextWindowPos(ImVec2(12.0f, m_menuHeight + 12.0f), ImGuiCond_FirstUseEver);
  // Large enough for the plot and the table, small enough to leave some of a 1024x700 viewport.
  ImGui::SetNextWindowSize(ImVec2(std::min(680.0f, std::max(420.0f, m_viewportW - 120.0f)),
                                  std::min(620.0f, std::max(300.0f, m_viewportH - 60.0f))),
                           ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Accuracy & cost", &m_windows.accuracy)) {
    const AccuracyPanelAction action = accuracyContents(m_accuracy, m_settings);
    if (action.measure) runAccuracy();
    if (action.cancel && m_accuracyWorker) m_accuracyWorker->cancel();
    if (action.apply) {
      m_settings = action.settings;
      commitEdit();  // one undo step per click
    }
  }
  ImGui::End();
}

// Starts a measurement on the worker thread; the scene is copied so a later load cannot pull it away.
void Editor::runAccuracy() {
  if (!m_scene || m_accuracy.measuring) return;
  if (!m_accuracyWorker) m_accuracyWorker = std::make_unique<AccuracyWorker>();
  AccuracyOptions options;
  const glm::ivec2 size = accuracyRenderSize(viewportPixels().x, viewportPixels().y);
  options.width = size.x;
  options.height = size.y;
  std::string error;
  if (!m_accuracyWorker->start(std::make_shared<const Scene>(*m_scene), m_settings, options, error)) {
    setMessage("Accuracy & cost: " + error, true);
    return;
  }
  m_accuracy.measuring = true;
  m_accuracy.cancelling = false;
  m_accuracy.progress = 0.0f;
  m_accuracy.status.clear();
  m_accuracyStart = std::chrono::steady_clock::now();
  m_measuringSettings = m_settings;
  m_measuringScene = m_scene.get();
  m_windows.accuracy = true;
  m_window.requestFrames(2);
}

// Once a frame while measuring: the progress, and the result once the worker is done.
void Editor::pollAccuracy() {
  if (!m_accuracy.measuring || !m_accuracyWorker) return;
  const auto now = std::chrono::steady_clock::now();
  m_accuracy.elapsedS = std::chrono::duration<double>(now - m_accuracyStart).count();
  m_accuracy.progress = m_accuracyWorker->progress();
  m_accuracy.cancelling = m_accuracyWorker->cancelling();
  if (std::optional<AccuracyWorker::Result> r = m_accuracyWorker->take()) {
    m_accuracy.measuring = false;
    if (r->cancelled) {
      m_accuracy.status = "cancelled";
    } else if (!r->error.empty()) {
      m_accuracy.status = "failed";
      setMessage("Accuracy & cost: " + r->error, true);
    } else {
      m_accuracy.report = std::move(r->report);
      m_accuracy.hasReport = true;
      m_accuracySettings = m_measuringSettings;
      m_accuracyScene = m_measuringScene;
      m_accuracySource = m_accuracy.report.scene;
    }
  }
  // The progress bar moves while it measures, at 10 frames a second to leave the cores to the worker,
  // unless the user is dragging or editing: then every frame is drawn.
  m_window.requestFrames(2);
  const bool interacting = m_input.dragging() || ImGui::IsAnyItemActive();
  const auto next = m_frameStart + std::chrono::milliseconds(100);
  if (m_accuracy.measuring && !interacting && next > now) std::this_thread::sleep_until(next);
}

// The error map view: drawn over the viewport (under the gizmo), with its legend in degrees.
void Editor::errorMapOverlay() {
  if (!m_windows.errorMap || !m_scene) {
    m_errorMap.reset();
    return;
  }
  try {
    if (!m_errorMap) m_errorMap = std::make_unique<ErrorMapView>();
    m_errorMap->update(*m_scene, *m_renderer, m_settings, camera(), viewportPixels());
  } catch (const std::exception& e) {
    m_windows.errorMap = false;
    m_errorMap.reset();
    setMessage(std::string("Error map: ") + e.what(), true);
    return;
  }
  const ViewportRect r = viewportRect();
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  // GL keeps rows bottom-up: v runs from 1 at the top to 0 at the bottom.
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(m_errorMap->texture())),
               ImVec2(r.origin.x, r.origin.y), ImVec2(r.origin.x + r.size.x, r.origin.y + r.size.y),
               ImVec2(0, 1), ImVec2(1, 0));
  errorMapLegend(r.origin + r.size - glm::vec2(12.0f, 12.0f), m_errorMap->scaleDeg(), m_errorMap->measure());
  char p99[48];
  std::snprintf(p99, sizeof p99, "%.3g", double(m_errorMap->p99Deg()));
  UiMap::value("error map p99", p99);
}

}  // namespace lightlab
