#pragma once
// What accuracy costs: for a scene and its settings, each accuracy option's error against a stated
// reference and its cost in milliseconds, measured on demand (never per frame).
#include <atomic>
#include <functional>
#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "enum_names.hpp"
#include "render_target.hpp"
#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

/// The accuracy options that are measured.
enum class AccuracyOption { Weighting, Weld, Shading, Msaa, NormalMatrix };

/// How far a choice is from its reference: mean and max in the option's unit, or no measurement
/// when nothing can serve as the reference (a mesh without its own normals).
struct ErrorStat {
  bool measured = false;
  double mean = 0.0;
  double max = 0.0;
  std::size_t samples = 0;  ///< vertices or pixels compared
  double p99 = 0.0;         ///< 99th percentile
};

/// One choice of an option, with its error and its cost.
struct AccuracyChoice {
  std::string name;        ///< as on the command line: "angle", "on", "vertex", "4", "world"
  bool current = false;    ///< the settings use this choice
  bool reference = false;  ///< this choice is (or equals) the reference, so its error is 0 by definition
  ErrorStat error;
  double costMs = 0.0;  ///< median; what it covers is AccuracyOptionReport::cost
  std::string note;     ///< e.g. "runs as 4x" when the driver rounds a sample count
  /// Per-pixel difference of this choice's picture from the exact reference picture, in 1/255 steps
  /// (edge pixels only for MSAA); not measured when the scene has no exact reference.
  ErrorStat pixelError;
  double costMinMs = 0.0, costMaxMs = 0.0;  ///< the spread of the timed rounds
  Settings settings;  ///< the settings this choice stands for (what clicking it applies)
};

/// Every choice of one option, with what its error is measured against and what its cost times.
struct AccuracyOptionReport {
  AccuracyOption option = AccuracyOption::Weighting;
  std::string errorUnit;  ///< "deg" or "/255"
  std::string reference;  ///< what the error is measured against, in words
  std::string cost;       ///< what the cost times, in words
  bool inUse = true;      ///< false when the current settings make the option irrelevant
  std::vector<AccuracyChoice> choices;
  /// What `error` is: an error against an exact reference, a difference from the file's own normals
  /// (which are not exact), or the methods' disagreement when nothing can serve as a reference.
  enum class Measure { Error, DifferenceFromFile, Disagreement } measure = Measure::Error;
  /// Weighting only: per vertex the largest angle between any two weightings' normals (degrees), over
  /// the vertices; below 0.1 degrees the choice of weighting does not matter.
  ErrorStat disagreement{};
};

/// Everything one measurement found.
struct AccuracyReport {
  std::string scene;
  int width = 0, height = 0;  ///< the size the renders were measured at
  std::string glRenderer;
  double measureMs = 0.0;  ///< how long the whole measurement took
  std::vector<AccuracyOptionReport> options;
  /// The report of `option`, or nullptr if it was not measured.
  const AccuracyOptionReport* find(AccuracyOption option) const;
};

/// How much to measure.
struct AccuracyOptions {
  int width = 1280;  ///< render size for the shading and MSAA measurements
  int height = 720;
  int frames = 5;  ///< timed rounds of frames (one frame per choice a round), after a warm-up round
  int runs = 5;    ///< timed rounds of normals builds (fewer on meshes that take long)
  /// Time the timed rounds of one group (normals, frames) may take before they stop early (3 rounds
  /// at least, unless one round alone takes longer).
  double budgetMs = 1500.0;
  std::vector<int> msaaChoices{0, 2, 4, 8};
  /// Called as the measurement advances (fraction 0..1), from the thread that measures.
  std::function<void(float fraction)> onProgress;
  /// Polled between measurements; once it reads true measureAccuracy throws MeasureCancelled.
  const std::atomic<bool>* cancel = nullptr;
  /// The caller's target, bound again (with its viewport) when the measurement returns or throws. The
  /// default, the window at size 0, suits a context that draws nothing else (the editor's worker).
  RenderTarget previous;
};

/// What measureAccuracy throws when AccuracyOptions::cancel was set.
struct MeasureCancelled : std::runtime_error {
  MeasureCancelled() : std::runtime_error("measurement cancelled") {}
};

/// `width` x `height` scaled down (aspect kept) to fit within 1280x720: the size the editor measures at.
glm::ivec2 accuracyRenderSize(int width, int height);

/// Measures every option for `scene` under `settings`. Needs a current GL 3.3+ context; it draws only
/// into framebuffers of its own, binds options.previous when it ends and restores the state the
/// renderer changes. Takes a moment (tens of frames on llvmpipe): call it on demand.
AccuracyReport measureAccuracy(const Scene& scene, const Settings& settings,
                               const AccuracyOptions& options = {});

/// The measurement the editor's Accuracy window and `lightlab-render --accuracy` both take, so that
/// for the same scene and settings they give the same figures: measureAccuracy with the renders at
/// settings.output's size fitted by accuracyRenderSize (`options`' width and height are replaced).
/// The editor passes its settings with the viewport's size as the output's.
AccuracyReport measureAccuracyFor(const Scene& scene, const Settings& settings, AccuracyOptions options = {});

/// The report as pretty-printed JSON (what `lightlab-render --accuracy` prints).
std::string accuracyToJson(const AccuracyReport& report);

/// The options' and the measures' tables (enum_names.hpp): names as in the JSON report, labels as the
/// editor shows them ("normal weighting", "difference from the file's normals").
EnumTable<AccuracyOption> enumNames(AccuracyOption);
EnumTable<AccuracyOptionReport::Measure> enumNames(AccuracyOptionReport::Measure);

/// "weighting", "weld", "shading", "msaa", "normal-matrix".
const char* toString(AccuracyOption option);
/// "error", "difference-from-file", "disagreement".
const char* toString(AccuracyOptionReport::Measure measure);
/// What a measure is called where a user reads it: "error", "difference from the file's normals",
/// "disagreement between the weightings".
const char* measureLabel(AccuracyOptionReport::Measure measure);

/// Per vertex, the angle in degrees between the vertex normal `normals` gives (crease ignored) and the
/// mesh's own NORMAL; empty when the mesh has none. An error where hasExactNormals (builtin_models.hpp),
/// else a difference. The weightings' disagreement is in normal_disagreement.hpp.
std::vector<float> normalDifferenceDeg(const Mesh& mesh, const NormalSettings& normals);

}  // namespace lightlab
