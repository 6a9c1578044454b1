#include "accuracy_pane.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <thread>

#include "accuracy_request.hpp"
#include "accuracy_worker.hpp"
#include "editor_window.hpp"
#include "error_map_view.hpp"
#include "legends.hpp"
#include "timing.hpp"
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

AccuracyPane::AccuracyPane(EditorContext& context) : m_ctx(context) {}
AccuracyPane::~AccuracyPane() = default;

void AccuracyPane::window(bool* shown, bool following) {
  if (!*shown) return;
  const Document& doc = m_ctx.doc;
  m_state.stale = m_state.hasReport && (!doc.scene() || doc.generation() != m_reportGeneration ||
                                        !(measuredBasis(doc.current()) == measuredBasis(m_reportSettings)));
  const EditorLayout& l = m_ctx.layout;
  ImGui::SetNextWindowPos(ImVec2(12.0f, l.menuHeight + 12.0f), ImGuiCond_FirstUseEver);
  // Large enough for the plot and the table, small enough to leave some of a 1024x700 viewport.
  ImGui::SetNextWindowSize(ImVec2(std::min(680.0f, std::max(420.0f, l.viewportW - 120.0f)),
                                  std::min(620.0f, std::max(300.0f, l.viewportH - 60.0f))),
                           ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Accuracy & cost", shown)) {
    const AccuracyPanelAction action = accuracyContents(m_state, m_ctx.doc.settings());
    if (action.measure) measure(shown);
    if (action.cancel && m_worker) m_worker->cancel();
    if (action.apply) {
      m_ctx.doc.settings() = action.settings;
      m_ctx.doc.commitEdit(following);  // one undo step per click
    }
  }
  ImGui::End();
}

// The scene is shared with the worker, so a later load cannot pull it away.
void AccuracyPane::measure(bool* windowShown) {
  const Document& doc = m_ctx.doc;
  if (!doc.scene() || m_state.measuring) return;
  if (!m_worker) m_worker = std::make_unique<AccuracyWorker>([this] { m_ctx.window.wake(); });
  std::string error;
  const Settings settings = doc.current();
  // The viewport's size as the output's: the worker measures it as `lightlab-render --accuracy` does.
  if (!m_worker->start(doc.sharedScene(), accuracySettings(doc, m_ctx.viewportPixels()), {}, error)) {
    m_ctx.say("Accuracy & cost: " + error, true);
    return;
  }
  m_state.measuring = true;
  m_state.cancelling = false;
  m_state.progress = 0.0f;
  m_state.status.clear();
  m_start = std::chrono::steady_clock::now();
  m_measuringSettings = settings;
  m_measuringGeneration = doc.generation();
  *windowShown = true;
  m_ctx.window.requestFrames(2);
}

void AccuracyPane::poll(std::chrono::steady_clock::time_point frameStart, bool interacting) {
  if (!m_state.measuring || !m_worker) return;
  const auto now = std::chrono::steady_clock::now();
  m_state.elapsedS = secondsSince(m_start);
  m_state.progress = m_worker->progress();
  m_state.cancelling = m_worker->cancelling();
  if (std::optional<AccuracyWorker::Result> r = m_worker->take()) {
    m_state.measuring = false;
    if (r->cancelled) {
      m_state.status = "cancelled";
    } else if (!r->error.empty()) {
      m_state.status = "failed";
      m_ctx.say("Accuracy & cost: " + r->error, true);
    } else {
      m_state.report = std::move(r->report);
      m_state.hasReport = true;
      m_reportSettings = m_measuringSettings;
      m_reportGeneration = m_measuringGeneration;
    }
  }
  // The progress bar moves while it measures, at 10 frames a second to leave the cores to the worker,
  // unless the user is dragging or editing: then every frame is drawn.
  m_ctx.window.requestFrames(2);
  const auto next = frameStart + std::chrono::milliseconds(100);
  if (m_state.measuring && !interacting && next > now) std::this_thread::sleep_until(next);
}

// The error map view: drawn over the viewport (under the gizmo), with its legend in degrees.
void AccuracyPane::errorMapOverlay(bool* shown, Renderer& renderer) {
  const Document& doc = m_ctx.doc;
  if (!*shown || !doc.scene()) {
    m_errorMap.reset();
    return;
  }
  try {
    if (!m_errorMap) m_errorMap = std::make_unique<ErrorMapView>();
    m_errorMap->update(*doc.scene(), doc.generation(), renderer, doc.current(), m_ctx.camera(),
                       m_ctx.viewportPixels());
  } catch (const std::exception& e) {
    *shown = false;
    m_errorMap.reset();
    m_ctx.say(std::string("Error map: ") + e.what(), true);
    return;
  }
  const ViewportRect r = m_ctx.layout.rect();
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
