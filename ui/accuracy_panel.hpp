#pragma once
// The "Accuracy & cost" window: the Measure button and the table of each accuracy option's measured
// error and cost, with the current choice highlighted. Draws with ImGui only; no GL calls.
#include <string>

#include "accuracy.hpp"
#include "settings.hpp"

namespace lightlab {

/// An error cell: "0.06 / 0.57 deg" (mean / max), or "no reference" when nothing could be compared.
std::string formatAccuracyError(const ErrorStat& error, const std::string& unit);

/// A cost in whichever of ms, us or ns reads best (the normal matrix costs nanoseconds a frame).
std::string formatCost(double ms);

/// The option's name as the table shows it ("normal weighting", "MSAA", ...).
const char* accuracyOptionLabel(AccuracyOption option);

/// Whether `choice` of `option` is what `settings` use now (so the highlight follows live edits).
bool isCurrentChoice(AccuracyOption option, const std::string& choice, const Settings& settings);

/// Where the window stands: nothing measured yet, a measurement about to run, or a report.
struct AccuracyPanelState {
  bool measuring = false;
  bool hasReport = false;
  bool stale = false;  ///< the scene or settings changed since the report was measured
  AccuracyReport report;
};

/// The window's contents. Returns true when Measure was clicked.
bool accuracyContents(const AccuracyPanelState& state, const Settings& settings);

}  // namespace lightlab
