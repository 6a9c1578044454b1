#include "accuracy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "accuracy_detail.hpp"
#include "normal_matrix.hpp"
#include "normals.hpp"
#include "reference_surfaces.hpp"
#include "renderer.hpp"

namespace lightlab {
namespace accuracy_detail {

std::vector<Timing> timeAlternating(std::size_t count, const std::function<void(std::size_t)>& work,
                                    int maxRounds, double budgetMs, Progress& progress) {
  for (std::size_t i = 0; i < count; ++i) {  // warm-up: caches, uploads, shader compiles
    progress.poll();
    work(i);
  }
  progress.step();
  std::vector<std::vector<double>> runs(count);
  const auto start = Clock::now();
  for (int r = 0; r < std::max(1, maxRounds); ++r) {
    for (std::size_t i = 0; i < count; ++i) {
      progress.poll();
      const auto t0 = Clock::now();
      work(i);
      runs[i].push_back(msSince(t0));
    }
    const double spent = msSince(start);
    if (spent > budgetMs && (r >= 2 || spent / (r + 1) > budgetMs)) break;
  }
  progress.step();
  std::vector<Timing> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    out[i].median = median(runs[i]);
    out[i].min = *std::min_element(runs[i].begin(), runs[i].end());
    out[i].max = *std::max_element(runs[i].begin(), runs[i].end());
    out[i].rounds = int(runs[i].size());
  }
  return out;
}

ErrorStat statOf(std::vector<double>& values) {
  ErrorStat e;
  e.samples = values.size();
  e.measured = !values.empty();
  if (!e.measured) return e;
  double sum = 0.0;
  for (double v : values) sum += v;
  e.mean = sum / double(values.size());
  const std::size_t k = std::min(values.size() - 1, (values.size() * 99 + 99) / 100 - 1);
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  e.p99 = values[k];
  e.max = *std::max_element(values.begin(), values.end());
  return e;
}

}  // namespace accuracy_detail

namespace {

using namespace accuracy_detail;

// ---- normal matrix --------------------------------------------------------------------------------

void measureNormalMatrix(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                         Progress& progress, AccuracyReport& report) {
  AccuracyOptionReport r{AccuracyOption::NormalMatrix,
                         "deg",
                         "the inverse transpose: largest angle between the two transformed normals over "
                         "every instance's vertex normals (current normal settings)",
                         "computing the instances' normal matrices for one frame (timed over 2e4 calls, "
                         "rounds alternating between the choices)",
                         true,
                         {}};
  std::vector<ShadedMesh> shaded(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    shaded[m] = buildShadedMesh(scene.meshes[m], settings.normals);

  const NormalMatrixMode modes[] = {NormalMatrixMode::InverseTranspose, NormalMatrixMode::World};
  // One call takes nanoseconds: time many and scale to the frame's instance count.
  constexpr int kCalls = 20000;
  const std::size_t count = std::max<std::size_t>(1, scene.instances.size());
  std::vector<glm::mat4> worlds;
  for (const MeshInstance& inst : scene.instances) worlds.push_back(inst.world);
  if (worlds.empty()) worlds.emplace_back(1.0f);
  volatile float sink = 0.0f;  // keeps the calls from being optimized away
  std::vector<Timing> times = timeAlternating(
      2,
      [&](std::size_t i) {
        float acc = 0.0f;
        for (int k = 0; k < kCalls; ++k)
          acc += normalMatrix(worlds[std::size_t(k) % worlds.size()], modes[i])[0][0];
        sink = acc;
      },
      7, 1000.0, progress);
  (void)sink;

  for (std::size_t i = 0; i < 2; ++i) {
    const NormalMatrixMode mode = modes[i];
    AccuracyChoice c;
    c.name = toString(mode);
    c.current = mode == settings.normalMatrix;
    c.reference = mode == NormalMatrixMode::InverseTranspose;
    c.settings = settings;
    c.settings.normalMatrix = mode;
    std::vector<double> angles;
    for (const MeshInstance& inst : scene.instances) {
      const glm::dmat3 exact(normalMatrix(inst.world, NormalMatrixMode::InverseTranspose));
      const glm::dmat3 chosen(normalMatrix(inst.world, mode));
      for (const Vertex& v : shaded[std::size_t(inst.mesh)].vertices) {
        const glm::dvec3 a = exact * glm::dvec3(v.m_normal), b = chosen * glm::dvec3(v.m_normal);
        if (glm::dot(a, a) == 0.0 || glm::dot(b, b) == 0.0) continue;
        angles.push_back(angleDeg(a, b));
      }
    }
    c.error = statOf(angles);
    const double scale = double(count) / kCalls;
    c.costMs = times[i].median * scale;
    c.costMinMs = times[i].min * scale;
    c.costMaxMs = times[i].max * scale;
    r.choices.push_back(c);
  }
  (void)options;
  report.options.push_back(r);
}

}  // namespace

const AccuracyOptionReport* AccuracyReport::find(AccuracyOption option) const {
  for (const AccuracyOptionReport& o : options)
    if (o.option == option) return &o;
  return nullptr;
}

glm::ivec2 accuracyRenderSize(int width, int height) {
  width = std::max(1, width);
  height = std::max(1, height);
  const double scale = std::min({1.0, 1280.0 / width, 720.0 / height});
  return {std::max(1, int(std::lround(width * scale))), std::max(1, int(std::lround(height * scale)))};
}

AccuracyReport measureAccuracy(const Scene& scene, const Settings& settings, const AccuracyOptions& options) {
  const auto start = Clock::now();
  AccuracyReport report;
  report.scene = scene.source;
  report.width = options.width;
  report.height = options.height;
  report.glRenderer = Renderer::glRendererName();
  // The measurement binds targets of its own: the caller's is bound again when it ends, by return or
  // by exception (a cancel).
  const gl::ScopedTarget bound(options.previous, options.previous);

  // Steps: two per timed group (warm-up, rounds) for normals, frames and normal matrices.
  Progress progress(options, 6);
  progress.poll();
  measureNormals(scene, settings, options, progress, report);
  measureRenders(scene, settings, options, progress, report);
  measureNormalMatrix(scene, settings, options, progress, report);
  // Present the options in the order the UI lists them.
  const AccuracyOption order[] = {AccuracyOption::Weighting, AccuracyOption::Weld, AccuracyOption::Shading,
                                  AccuracyOption::Msaa, AccuracyOption::NormalMatrix};
  std::stable_sort(report.options.begin(), report.options.end(),
                   [&](const AccuracyOptionReport& a, const AccuracyOptionReport& b) {
                     return std::find(std::begin(order), std::end(order), a.option) <
                            std::find(std::begin(order), std::end(order), b.option);
                   });
  report.measureMs = msSince(start);
  return report;
}

AccuracyReport measureAccuracyFor(const Scene& scene, const Settings& settings, AccuracyOptions options) {
  const glm::ivec2 size = accuracyRenderSize(settings.output.width, settings.output.height);
  options.width = size.x;
  options.height = size.y;
  return measureAccuracy(scene, settings, options);
}

namespace {

using Json = nlohmann::ordered_json;

Json statJson(const ErrorStat& e) {
  return {{"mean", e.mean}, {"p99", e.p99}, {"max", e.max}, {"samples", e.samples}};
}

}  // namespace

std::string accuracyToJson(const AccuracyReport& report) {
  Json j;
  j["scene"] = report.scene;
  j["size"] = {report.width, report.height};
  j["renderer"] = report.glRenderer;
  j["measure_ms"] = report.measureMs;
  Json options = Json::array();
  for (const AccuracyOptionReport& o : report.options) {
    Json oj;
    oj["option"] = toString(o.option);
    oj["in_use"] = o.inUse;
    oj["error_unit"] = o.errorUnit;
    oj["reference"] = o.reference;
    oj["cost"] = o.cost;
    oj["measure"] = toString(o.measure);
    oj["measure_label"] = measureLabel(o.measure);
    if (o.disagreement.measured) oj["disagreement"] = statJson(o.disagreement);
    Json choices = Json::array();
    for (const AccuracyChoice& c : o.choices) {
      Json cj;
      cj["choice"] = c.name;
      cj["current"] = c.current;
      cj["reference"] = c.reference;
      cj["error"] = c.error.measured ? statJson(c.error) : Json();  // null: nothing to measure against
      if (c.pixelError.measured) cj["pixel_error"] = statJson(c.pixelError);
      cj["cost_ms"] = c.costMs;
      cj["cost_min_ms"] = c.costMinMs;
      cj["cost_max_ms"] = c.costMaxMs;
      if (!c.note.empty()) cj["note"] = c.note;
      choices.push_back(cj);
    }
    oj["choices"] = choices;
    options.push_back(oj);
  }
  j["options"] = options;
  return j.dump(2) + "\n";
}

}  // namespace lightlab
