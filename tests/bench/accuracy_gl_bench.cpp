// What the accuracy measurement's costs say, timed against peers in the same run (these were timed
// assertions in the accuracy tests; the tests now check only that each cost is measured, finite and
// positive, with its spread around it):
// - BM_AccuracyMsaaCost: the 4x MSAA row's cost over the 1x row's (llvmpipe shades and stores every
//   sample: about 2.5x, docs/performance.md);
// - BM_AccuracyCostGrowsWithWork: the normals builds of 1000 times the triangles and the normal matrices
//   of 200 instances, each over the same row on the small scene (far above 10x and 20x: the costs time
//   the work they name, not a fixed overhead);
// - BM_AccuracyRepeatSpread: two measurements of the same rows, and how many rows' [min, max] spreads do
//   not overlap (0 when each row times its own work on a quiet machine).
#include <benchmark/benchmark.h>

#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "bench_util.hpp"
#include "builtin_models.hpp"
#include "headless_context.hpp"
#include "scene_source.hpp"
#include "timing.hpp"

namespace lightlab {
namespace {

void ensureContext() {
  static auto context = std::make_unique<HeadlessContext>();
}

const AccuracyChoice* find(const AccuracyReport& r, AccuracyOption option, const std::string& name) {
  const AccuracyOptionReport* o = r.find(option);
  if (o == nullptr) return nullptr;
  for (const AccuracyChoice& c : o->choices)
    if (c.name == name) return &c;
  return nullptr;
}

// The cost of `option`'s row `name`, or the benchmark skipped with an error naming it.
double cost(benchmark::State& state, const AccuracyReport& r, AccuracyOption option,
            const std::string& name) {
  const AccuracyChoice* c = find(r, option, name);
  if (c == nullptr) {
    state.SkipWithError((std::string("no row ") + toString(option) + " " + name).c_str());
    return 1.0;
  }
  return c->costMs;
}

// 160x120, two frames a round, three rounds a normals build: the accuracy tests' small measurement.
AccuracyOptions small() {
  AccuracyOptions o;
  o.width = 160;
  o.height = 120;
  o.frames = 2;
  o.runs = 3;
  return o;
}

// measureAccuracy, its wall time added to `ms`.
AccuracyReport timedMeasure(const Scene& scene, const Settings& s, const AccuracyOptions& o, double& ms) {
  const auto start = Clock::now();
  AccuracyReport r = measureAccuracy(scene, s, o);
  ms += msSince(start);
  return r;
}

void BM_AccuracyMsaaCost(benchmark::State& state) {
  ensureContext();
  AccuracyOptions o;
  o.width = 320;
  o.height = 240;
  o.frames = 7;
  o.runs = 1;
  o.msaaChoices = {0, 4};
  Settings s;
  s.camera.automatic = false;
  s.camera.eye = {2.5f, 2.0f, 3.5f};
  const Scene cube = makeBuiltin("cube");
  std::vector<double> ratios, none, four;
  for (auto _ : state) {
    double ms = 0.0;
    const AccuracyReport r = timedMeasure(cube, s, o, ms);
    none.push_back(cost(state, r, AccuracyOption::Msaa, "0"));
    four.push_back(cost(state, r, AccuracyOption::Msaa, "4"));
    ratios.push_back(four.back() / none.back());
    state.SetIterationTime(ms / 1000.0);
  }
  state.counters["none_ms"] = bench::median(none);
  state.counters["four_ms"] = bench::median(four);
  state.counters["four_over_none"] = bench::median(ratios);
}
BENCHMARK(BM_AccuracyMsaaCost)->Apply(bench::iterations<5>)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_AccuracyCostGrowsWithWork(benchmark::State& state) {
  ensureContext();
  const Scene few = makeBuiltin("sphere:200"), many = makeBuiltin("sphere:200000");
  Scene crowd = few;
  for (int i = 1; i < 200; ++i)
    crowd.instances.push_back(
        {0, glm::translate(glm::mat4(1.0f), glm::vec3(float(i % 20), float(i / 20), 0))});
  crowd.bounds = computeWorldBounds(crowd);
  struct Ratio {
    const char* counter;
    AccuracyOption option;
    const char* row;
    bool crowd;  // the crowd against the one sphere, else many triangles against few
    std::vector<double> values;
  };
  std::vector<Ratio> ratios = {
      {"uniform_x1000_triangles", AccuracyOption::Weighting, "uniform", false, {}},
      {"angle_x1000_triangles", AccuracyOption::Weighting, "angle", false, {}},
      {"inverse_transpose_x200_instances", AccuracyOption::NormalMatrix, "inverse-transpose", true, {}},
      {"world_x200_instances", AccuracyOption::NormalMatrix, "world", true, {}}};
  for (auto _ : state) {
    double ms = 0.0;
    const AccuracyReport f = timedMeasure(few, {}, small(), ms), m = timedMeasure(many, {}, small(), ms),
                         c = timedMeasure(crowd, {}, small(), ms);
    for (Ratio& r : ratios)
      r.values.push_back(cost(state, r.crowd ? c : m, r.option, r.row) / cost(state, f, r.option, r.row));
    state.SetIterationTime(ms / 1000.0);
  }
  for (const Ratio& r : ratios) state.counters[r.counter] = bench::median(r.values);
}
BENCHMARK(BM_AccuracyCostGrowsWithWork)
    ->Apply(bench::iterations<5>)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// Each iteration measures the same rows twice; a row is apart when its two spreads miss each other by
// more than 5% of the lower maximum.
void BM_AccuracyRepeatSpread(benchmark::State& state) {
  ensureContext();
  Settings s;
  s.output.msaa = 2;
  AccuracyOptions o = small();
  o.msaaChoices = {0, 2, 4, 8};
  o.frames = 9;  // enough rounds that a spread shows the machine's noise
  o.runs = 9;
  const Scene scene = loadScene("builtin:torus:20000:irregular");
  std::vector<double> apart;
  double rows = 0;
  for (auto _ : state) {
    double ms = 0.0;
    const AccuracyReport x = timedMeasure(scene, s, o, ms), y = timedMeasure(scene, s, o, ms);
    int n = 0, missed = 0;
    for (const AccuracyOptionReport& option : x.options)
      for (const AccuracyChoice& c : option.choices) {
        const AccuracyChoice* again = find(y, option.option, c.name);
        ++n;
        missed += again == nullptr || std::max(c.costMinMs, again->costMinMs) >
                                          std::min(c.costMaxMs, again->costMaxMs) * 1.05 + 1e-4;
      }
    rows = n;
    apart.push_back(missed);
    state.SetIterationTime(ms / 1000.0);
  }
  state.counters["rows"] = rows;
  state.counters["rows_apart"] = bench::median(apart);
}
BENCHMARK(BM_AccuracyRepeatSpread)
    ->Apply(bench::iterations<3>)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lightlab

BENCHMARK_MAIN();
