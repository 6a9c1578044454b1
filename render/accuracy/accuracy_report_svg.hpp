#pragma once
// Hand-written SVG line and scatter plots for the accuracy report: log or linear axes, a legend,
// dashed or marker-only series. No dependency, a few kB a plot.
#include <string>
#include <vector>

namespace lightlab::report_svg {

/// One line (or scatter) of points (x, y).
struct Series {
  std::string name;
  std::string color = "#1f77b4";
  bool dashed = false;
  bool line = true;  ///< false: markers only
  bool markers = true;
  std::vector<std::pair<double, double>> points;
};

/// One panel: its title, axes and series.
struct Plot {
  std::string title, xLabel, yLabel;
  bool logX = false, logY = false;
  std::vector<Series> series;
  /// Horizontal reference lines (y, label), e.g. 1/255.
  std::vector<std::pair<double, std::string>> hLines;
};

/// The panel drawn at (x, y) with size w x h, as an SVG group.
std::string panel(const Plot& plot, int x, int y, int w, int h);

/// A whole SVG document of `w` x `h` holding `body` (panels).
std::string document(const std::string& body, int w, int h);

/// Colours for series 0, 1, 2, ... (a colour-blind-safe palette).
const char* colorFor(std::size_t i);

}  // namespace lightlab::report_svg
