#pragma once
// The "Accuracy & cost" window: Measure (with its progress and Cancel), the error-against-time plot and
// a compact table of each option's choices in plain words. Draws with ImGui only; no GL calls.
#include <string>

#include "accuracy.hpp"
#include "pareto_plot.hpp"
#include "settings.hpp"

namespace lightlab {

/// An error cell: "0.06 / 0.57 deg" (mean / max), or "no reference" when nothing could be compared.
std::string formatAccuracyError(const ErrorStat& error, const std::string& unit);

/// The option's name as the table shows it ("normal weighting", "MSAA", ...).
const char* accuracyOptionLabel(AccuracyOption option);
/// What an option's error is measured against and what its time covers, in plain words.
std::string measuredAgainst(const AccuracyOptionReport& option);
std::string timeCovers(AccuracyOption option);

/// Whether `choice` of `option` is what `settings` use now (so the highlight follows live edits).
bool isCurrentChoice(AccuracyOption option, const std::string& choice, const Settings& settings);

/// Where the window stands: nothing measured yet, a measurement running, or a report.
struct AccuracyPanelState {
  bool measuring = false;
  float progress = 0.0f;    ///< 0..1 as the measurement reports it (0 when it reports nothing)
  double elapsedS = 0.0;    ///< since Measure
  bool cancelling = false;  ///< Cancel was pressed; the measurement is winding down
  bool hasReport = false;
  bool stale = false;  ///< the scene or settings changed since the report was measured
  std::string status;  ///< e.g. "cancelled" or a failure, shown beside Measure
  AccuracyReport report;
  bool axisChosen = false;  ///< the user picked the axis; else it follows the report
  PlotAxis axis = PlotAxis::Degrees;
};

/// What the user asked for in this frame.
struct AccuracyPanelAction {
  bool measure = false;
  bool cancel = false;
  bool apply = false;  ///< a point or row was clicked: use `settings` (one undoable edit)
  Settings settings;
};

/// The window's contents.
AccuracyPanelAction accuracyContents(AccuracyPanelState& state, const Settings& settings);

}  // namespace lightlab
