#pragma once
// The reproducible accuracy report (lightlab-render --accuracy-report DIR): report.md, report.csv and SVG
// plots of error against tessellation, error against time, Gouraud against per-fragment shading, the
// normal-matrix shortcut and MSAA, with the machine, date and commit they were measured on.
#include <functional>
#include <string>
#include <vector>

namespace lightlab {

/// What the report measures, and where it says how far it got.
struct AccuracyReportOptions {
  /// Triangle counts of the tessellation sweep.
  std::vector<long> sizes{1000, 4000, 16000, 64000, 256000, 1000000};
  /// Triangle counts of the Gouraud against per-fragment sweep.
  std::vector<long> shadingSizes{200, 800, 3200, 12800, 51200, 204800, 819200};
  int width = 480, height = 360;  ///< picture size of the rendered measurements
  /// One line per step ("[3/40] tessellation: torus irregular"), as it goes.
  std::function<void(const std::string& line)> onProgress;
};

/// Measures everything and writes DIR/report.md, report.csv and *.svg (DIR is created). Needs a current
/// GL 3.3+ context. Returns the files written; throws Error when a file cannot be written.
std::vector<std::string> writeAccuracyReport(const std::string& dir,
                                             const AccuracyReportOptions& options = {});

}  // namespace lightlab
