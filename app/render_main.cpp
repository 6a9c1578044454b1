// lightlab-render: renders a model under a directional light to a PNG, headless (OSMesa).
#include <CLI/CLI.hpp>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "accuracy.hpp"
#include "accuracy_report.hpp"
#include "atomic_file.hpp"
#include "background_load.hpp"
#include "default_light.hpp"
#include "error.hpp"
#include "gltf_export.hpp"
#include "headless_context.hpp"
#include "offscreen.hpp"
#include "png_io.hpp"
#include "quote.hpp"
#include "renderer.hpp"
#include "scene_source.hpp"
#include "settings.hpp"
#include "settings_options.hpp"
#include "settings_schema.hpp"
#include "sweep.hpp"
#include "tiled_output.hpp"
#include "timing.hpp"

namespace {

using namespace lightlab;

// The file name's extension, lower case (".gltf").
std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// What makes the arguments unusable whatever the files hold, found before any work: an empty path,
// an export name glTF cannot have, an output that is not a regular file or has no folder. "" if none.
std::string usageProblem(const std::string& model, const std::string& output, bool outputGiven,
                         const std::string& exportPath, bool exportGiven, const std::string& settingsFile,
                         bool settingsGiven) {
  if (model.empty()) return "model: the path is empty (a .gltf/.glb file or builtin:NAME)";
  if (settingsGiven && settingsFile.empty()) return "--settings: the path is empty";
  if (outputGiven && output.empty()) return "-o/--output: the path is empty";
  if (exportGiven && exportPath.empty()) return "--export-gltf: the path is empty";
  if (exportGiven) {
    const std::string ext = lowerExtension(exportPath);
    if (ext != ".gltf" && ext != ".glb")
      return printable(exportPath) + ": --export-gltf: the file name must end in .gltf or .glb";
  }
  try {
    checkOutputPath(output);
    if (exportGiven) checkOutputPath(exportPath);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string statsJson(const std::map<std::string, double>& ms, std::size_t triangles,
                      std::size_t fallbackNormals, const RenderCounters& c, const std::string& renderer) {
  std::ostringstream out;
  out << "{";
  for (const auto& [name, value] : ms) out << "\"" << name << "_ms\": " << value << ", ";
  out << "\"triangles\": " << triangles << ", \"fallback_normals\": " << fallbackNormals
      << ", \"counters\": {\"rasterizations\": " << c.rasterizations
      << ", \"relight_passes\": " << c.relightPasses << ", \"normal_recomputes\": " << c.normalRecomputes
      << ", \"uploads\": " << c.uploads << ", \"shader_compiles\": " << c.shaderCompiles
      << ", \"frames\": " << c.frames << "}"
      << ", \"renderer\": \"" << renderer << "\"}\n";
  return out.str();
}

// What main hands the render: the model, where its outputs go and what to print.
struct Job {
  std::string model, output, exportPath;
  LoadOptions loadOptions;
  bool stats = false, accuracy = false;
  std::size_t tilePixels = kDefaultTilePixels;
  bool sweep = false;  ///< --sweep: frames named after output, and a contact sheet
  SweepSpec sweepSpec;
  // Set when neither --light-dir nor --settings gave a light: re-applies the light flags that were given
  // over the light the scene starts with (default_light.hpp).
  std::function<void(Settings&)> lightFlags;
};

// The last guard: whatever reaches here, the error stays one line.
int fail(const std::string& message, int code) {
  std::cerr << "lightlab-render: error: " << oneLine(message) << "\n";
  return code;
}

// --accuracy: the measurement at the output's size (fitted to the accuracy renders' limit) as JSON,
// the same call as the editor's Accuracy window.
void printAccuracy(const Scene& scene, const Settings& settings) {
  std::cout << accuracyToJson(measureAccuracyFor(scene, settings)) << std::flush;
}

// Loads, renders (in tiles) and writes the job's outputs; the exit code.
int renderJob(const Job& job, Settings settings, Clock::time_point processStart) {
  std::map<std::string, double> ms;
  try {
    // The model loads on the other core while this one creates the context, the target and the shaders.
    LoadOptions loadOptions = job.loadOptions;
    loadOptions.budget = settings.load;
    BackgroundLoad loading(job.model, loadOptions, settings, nullptr);
    auto start = Clock::now();
    HeadlessContext context;
    TiledRender tiles(settings, job.tilePixels);  // makes the first tile's target
    const TileGrid& grid = tiles.grid();
    ms["context"] = msSince(start);
    RendererOptions options;
    options.keepCpuStreams = settings.arrows.show;  // arrows are built from the CPU streams in this frame
    // One frame per tile: drawn in full it skips the targets' writes and the relight pass's reads. A
    // sweep changes only the light from frame to frame: its frames after the first relight.
    options.relight = job.sweep;
    Renderer renderer(options);
    std::vector<ShadingNeeds> needs;  // none for a built-in or a file that fails before it is parsed
    loading.waitForShadingNeeds(needs);
    start = Clock::now();
    renderer.prepare(settings, needs, tiles.tileTarget());
    ms["shaders"] = msSince(start);
    start = Clock::now();
    if (loading.wait() != BackgroundLoad::State::Done) return fail(loading.error(), 1);
    const std::unique_ptr<Scene> loaded = loading.takeScene();
    const Scene& scene = *loaded;
    const double streamsMs = loading.streamsSeconds() * 1000.0;
    ms["load"] = loading.seconds() * 1000.0 - streamsMs;
    ms["load_wait"] = msSince(start);
    for (const std::string& w : scene.warnings)
      std::cerr << "lightlab-render: warning: " << printable(job.model) << ": " << oneLine(w) << "\n";
    if (job.lightFlags) {
      const std::string note = applyInitialLight(scene, settings.light);
      job.lightFlags(settings);
      if (!note.empty()) std::cerr << "lightlab-render: " << oneLine(note) << "\n";
    }
    renderer.setScene(&scene, loading.takeStreams());
    // Large pictures go in tiles, each strip of rows into the PNG as soon as it is drawn.
    SweepResult sweep;
    if (job.sweep) sweep = renderSweep(renderer, settings, tiles, job.sweepSpec, job.output);
    const TiledStats ts = job.sweep ? sweep.last : renderPngInTiles(renderer, settings, tiles, job.output);
    if (job.sweep) ms["sweep"] = sweep.totalMs;
    ms["normals"] = streamsMs + ts.normalsMs;  // on the loading thread, then any in the draw
    ms["upload"] = ts.uploadMs;
    ms["render"] = ts.renderMs;
    ms["readback"] = ts.readbackMs;
    ms["png"] = ts.sinkMs;

    if (!job.exportPath.empty()) {
      start = Clock::now();
      exportGltf(job.exportPath, scene, settings);
      ms["export"] = msSince(start);
    }
    ms["total"] = msSince(processStart);
    if (job.stats)
      std::cout << statsJson(ms, ts.triangles, ts.fallbackNormals, renderer.stats().counters,
                             Renderer::glRendererName());
    else if (job.sweep)
      (job.accuracy ? std::cerr : std::cout)
          << "lightlab-render: wrote " << sweep.files.size() - 1 << " frames "
          << printable(sweep.files.front()) << " .. " << printable(sweep.files[sweep.files.size() - 2])
          << " and " << printable(sweep.files.back()) << " (" << grid.width << "x" << grid.height << ", "
          << ts.triangles << " triangles)\n";
    else
      // With --accuracy, stdout holds only JSON so a script can parse it.
      (job.accuracy ? std::cerr : std::cout)
          << "lightlab-render: wrote " << printable(job.output) << " (" << grid.width << "x" << grid.height
          << ", " << ts.triangles << " triangles)\n";
    if (job.accuracy) printAccuracy(scene, settings);
  } catch (const std::exception& e) {  // Error, or e.g. no thread could be started for the load
    return fail(e.what(), 1);
  }
  return 0;
}

// --accuracy-report DIR: the report on its own (no model, no PNG), progress on stderr.
int accuracyReportJob(const std::string& dir) {
  try {
    HeadlessContext context;
    AccuracyReportOptions options;
    options.onProgress = [](const std::string& line) {
      std::cerr << "lightlab-render: " << line << std::endl;
    };
    for (const std::string& path : writeAccuracyReport(dir, options))
      std::cerr << "lightlab-render: wrote " << printable(path) << "\n";
  } catch (const std::exception& e) {
    return fail(e.what(), 1);
  }
  return 0;
}

}  // namespace

// Over 80 lines: it reads as the program's steps in order (options, usage, settings, render), and split
// further it would hand a dozen options and CLI11 handles from function to function.
int main(int argc, char** argv) {
  const auto processStart = Clock::now();
#if defined(__GLIBC__)
  // A one-shot render frees the file's bytes and the loader's buffers, then allocates the vertex streams:
  // keeping freed blocks in the heap instead of unmapping them saves ~10% of a 1M-triangle run in page
  // faults (measured with perf), at no cost in peak memory (the blocks are reused, not added). One arena:
  // the loader thread's frees must be reusable by the main thread's streams (with an arena per thread
  // the 1M-triangle normals pass took 16-22 ms instead of 8, faulting in fresh pages).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_ARENA_MAX, 1);
#endif
  CLI::App app{
      "lightlab-render: renders a glTF model (or builtin:NAME) under the seed's directional light to a PNG."};
  app.set_version_flag("--version", std::string("lightlab-render ") + LIGHTLAB_VERSION);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("lightlab-render: error: ") + oneLine(e.what()) + " (see --help)\n";
  });

  Job job;
  job.model = "builtin:pyramid";
  std::string& model = job.model;
  std::string& output = job.output;
  std::string& exportPath = job.exportPath;
  std::string settingsFile;
  std::string size;

  // Command-line values land here after --settings is applied, so they override the file.
  Settings cli;
  const Settings defaults;
  app.add_option("model", model,
                 "a .gltf/.glb file or builtin:NAME[:TRIANGLES] (pyramid, cube, sphere, torus, plane)")
      ->capture_default_str();
  app.add_option("-o,--output", output, "the PNG to write (default: the model's name with .png)");
  app.add_option("--settings", settingsFile, "start from a settings .json, or a PNG written by LightLab");
  auto* sizeOpt = app.add_option("--size", size,
                                 "image size, 1-" + std::to_string(kMaxOutputSide) + " per side (default " +
                                     std::to_string(defaults.output.width) + "x" +
                                     std::to_string(defaults.output.height) + ")")
                      ->type_name("WxH");
  const auto settingOptions = addSettingOptions(app, cli);
  app.add_option("--export-gltf", exportPath,
                 "also write the scene with its normals and light as .gltf/.glb");
  app.add_flag("--allow-external-uris", job.loadOptions.allowExternalUris,
               "allow buffer/image URIs that are absolute or leave the model's folder");
  app.add_flag("--stats", job.stats,
               "print load, normals, upload, render, readback and PNG times as JSON on stdout");
  // For tests: small tiles make a small picture take the tiled path.
  app.add_option("--tile-pixels", job.tilePixels, "pixels per rendered tile")
      ->group("")
      ->check(CLI::Range(1, 1 << 30));
  app.add_flag("--accuracy", job.accuracy,
               "after the PNG, measure each accuracy option's error and cost and print them as JSON on "
               "stdout (the 'wrote' line goes to stderr)");

  std::string reportDir;
  app.add_option(
         "--accuracy-report", reportDir,
         "measure accuracy against cost on the reference surfaces and write report.md, report.csv and "
         "SVG plots into DIR (no model or PNG; about a minute)")
      ->type_name("DIR");
  std::string sweepText;
  auto* sweepOpt =
      app.add_option("--sweep", sweepText,
                     "render N frames with the light's azimuth (where it comes from, degrees) going "
                     "from FROM to TO at its elevation: OUT_000.png .. and OUT_sheet.png")
          ->type_name("FROM:TO:N");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  if (!reportDir.empty()) return accuracyReportJob(reportDir);
  const auto* outputOpt = app.get_option("--output");
  const auto* exportOpt = app.get_option("--export-gltf");
  const auto* settingsOpt = app.get_option("--settings");
  if (!outputOpt->count()) output = modelStem(model) + ".png";
  const std::string problem = usageProblem(model, output, outputOpt->count() > 0, exportPath,
                                           exportOpt->count() > 0, settingsFile, settingsOpt->count() > 0);
  if (!problem.empty()) return fail(problem, 2);
  if (sweepOpt->count() > 0) {
    std::string why;
    if (!parseSweep(sweepText, job.sweepSpec, why)) return fail("--sweep: " + why, 2);
    job.sweep = true;
  }

  Settings settings;
  try {
    if (!settingsFile.empty()) settings = loadSettingsFile(settingsFile, defaults);
  } catch (const Error& e) {
    return fail(e.what(), 1);
  }
  // Options given on the command line win over the settings file.
  auto given = [](const CLI::Option* o) { return o->count() > 0; };
  if (given(sizeOpt) && !parseSize(size, kMaxOutputSide, settings.output.width, settings.output.height)) {
    return fail("--size: expected WxH, each side 1-" + std::to_string(kMaxOutputSide) + ", e.g. 1920x1080",
                2);
  }
  for (const auto& [field, option] : settingOptions) {
    if (!given(option)) continue;
    copyField(*field, cli, settings);
    if (field->alsoOnFlag) field->alsoOnFlag(settings);
  }
  const bool lightGiven = std::any_of(settingOptions.begin(), settingOptions.end(), [&](const auto& f) {
    return std::string(f.first->path) == "light.direction" && given(f.second);
  });
  if (settingsFile.empty() && !lightGiven) {
    job.lightFlags = [&settingOptions, &cli](Settings& s) {
      for (const auto& [field, option] : settingOptions)
        if (option->count() > 0 && std::string(field->path).rfind("light.", 0) == 0)
          copyField(*field, cli, s);
    };
  }
  try {
    validateSettings(settings, "command line");
  } catch (const Error& e) {
    return fail(e.what(), 2);
  }

  return renderJob(job, settings, processStart);
}
