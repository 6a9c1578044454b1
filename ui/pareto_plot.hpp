#pragma once
// The Accuracy window's error-against-time plot: which choices it shows and where, each option's
// Pareto front, hit testing, the words of its labels and what clicking a point applies. The logic is
// plain data (tested without a window); paretoPlot() draws it with ImGui's draw list.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "settings.hpp"

namespace lightlab {

/// What the plot's vertical axis shows.
enum class PlotAxis {
  Pixels,  ///< what the eye sees: the picture's difference, in steps of 1/255
  Degrees  ///< the normal's angle from its reference, in degrees
};

/// One choice of one option, placed on the plot.
struct PlotPoint {
  std::size_t option = 0;  ///< index into AccuracyReport::options
  std::size_t choice = 0;  ///< index into that option's choices
  double error = 0.0;      ///< mean, in the axis's unit
  double costMs = 0.0, costMinMs = 0.0, costMaxMs = 0.0;
  bool current = false;
  bool onFront = false;  ///< no other choice of its option is both faster and closer
};

/// The axis that says most: pixels when some choice has a measured pixel error, else degrees.
PlotAxis defaultPlotAxis(const AccuracyReport& report);
/// Whether the picture axis shows the choice's pixel error against the exact picture rather than its
/// own error: where that is measured, except for MSAA. Over the silhouette the exact picture differs
/// from a tessellated mesh's by its facets (the polygon's outline is not the surface's), which no
/// sample count changes; what MSAA buys is its error against 16 samples a pixel, as
/// `lightlab-render --accuracy` reports it under "error".
bool showsExactPixelError(const AccuracyOptionReport& option, const AccuracyChoice& choice);
/// The choice's error on `axis` (its pixel error where showsExactPixelError, else its own error if that
/// is in the axis's unit); false when the choice has nothing to show there.
bool errorOnAxis(const AccuracyOptionReport& option, const AccuracyChoice& choice, PlotAxis axis,
                 double& out);
/// Every choice with an error on `axis` and a cost, with the Pareto front of each option marked.
/// `settings` decides which choice is current (the highlight follows live edits).
std::vector<PlotPoint> plotPoints(const AccuracyReport& report, PlotAxis axis, const Settings& settings);
/// Indices of the points no other point dominates (at most the error and at most the cost, better in
/// one), sorted by cost; of equal points the first is kept.
std::vector<std::size_t> paretoFront(const std::vector<glm::dvec2>& costAndError);

/// Where the plot maps cost (log scale) and error (linear, from 0) on screen.
struct PlotMapping {
  glm::vec2 min{0.0f}, max{1.0f};  ///< the plotting area, y down as on screen
  double logCostMin = -1.0, logCostMax = 2.0;
  double errorMax = 1.0;
  glm::vec2 toScreen(double costMs, double error) const;
};
/// A mapping that holds every point with a margin, over the area min..max.
PlotMapping fitMapping(const std::vector<PlotPoint>& points, glm::vec2 min, glm::vec2 max);
/// The point under `mouse` (the nearest within `radius` pixels), or -1.
int hitTest(const std::vector<PlotPoint>& points, const PlotMapping& mapping, glm::vec2 mouse, float radius);

/// A choice in plain words: "smooth normals weighted by angle", "edge smoothing 4x".
std::string choiceLabel(AccuracyOption option, const std::string& choice);
/// A time in ms with sensible digits: "52 ms", "6.4 ms", "0.23 ms", "< 0.001 ms".
std::string formatMs(double ms);
/// The hover text: the choice, its error in words (average, 99% within, worst) and its time with spread.
std::string pointTooltip(const AccuracyOptionReport& option, const AccuracyChoice& choice, PlotAxis axis);

/// The settings after clicking `choice` of `option`: only the fields that option controls change
/// (taken from the choice's own settings when the measurement filled them, else from its name);
/// weighting and weld also switch to smooth (vertex) normals, which is what they were measured in.
Settings applyChoice(const Settings& current, AccuracyOption option, const AccuracyChoice& choice);

/// Draws the plot into the current window, `height` tall and as wide as the window. Returns the
/// clicked point's index into `points`, or -1.
int paretoPlot(const AccuracyReport& report, const std::vector<PlotPoint>& points, PlotAxis axis,
               float height);

}  // namespace lightlab
