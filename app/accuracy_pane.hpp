#pragma once
// The accuracy pane: the Accuracy & cost window, the measurement on its worker thread (a GL context of
// its own), whether the report still describes the scene and settings, and the error map over the
// viewport. The report is keyed on the document's generation.
#include <chrono>
#include <cstdint>
#include <memory>

#include "accuracy_panel.hpp"
#include "editor_context.hpp"

namespace lightlab {

class AccuracyWorker;
class ErrorMapView;
class Renderer;

class AccuracyPane {
 public:
  explicit AccuracyPane(EditorContext& context);
  ~AccuracyPane();

  bool measuring() const { return m_state.measuring; }
  bool hasReport() const { return m_state.hasReport; }
  /// Starts measuring the document's scene under its settings, at the viewport's size.
  void measure(bool* windowShown);
  /// The window (while `*shown`); a clicked choice becomes one undoable edit (`following` is recorded).
  void window(bool* shown, bool following);
  /// Once a frame after it is shown: the progress, and the result once the worker is done. `interacting`
  /// (a drag, an edit) keeps every frame drawn; else frames come at 10 a second while it measures.
  void poll(std::chrono::steady_clock::time_point frameStart, bool interacting);
  /// The error map over the viewport, with its legend (while `*shown`; an error turns it off).
  void errorMapOverlay(bool* shown, Renderer& renderer);

 private:
  EditorContext& m_ctx;
  AccuracyPanelState m_state;
  std::unique_ptr<AccuracyWorker> m_worker;
  std::chrono::steady_clock::time_point m_start;
  Settings m_reportSettings, m_measuringSettings;  ///< what the report / the running measurement used
  std::uint64_t m_reportGeneration = 0, m_measuringGeneration = 0;
  std::unique_ptr<ErrorMapView> m_errorMap;  ///< while the error map view is on
};

}  // namespace lightlab
