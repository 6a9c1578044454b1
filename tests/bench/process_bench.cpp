// Whole-process cost of turning a glTF file into a PNG: lightlab-render against the bare floor program
// (render_floor), run alternately in the same benchmark so machine noise hits both alike; and the
// validated load's two-thread split against one thread, and a cancelled load against a whole one, in
// process.
// Reported as ratios: lightlab / floor for wall time and for peak resident memory.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "scene_source.hpp"
#include "timing.hpp"

extern char** environ;

namespace {

struct Run {
  double ms = 0;
  double peakMb = 0;
};

Run runProcess(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const auto start = lightlab::Clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + args[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Run r;
  r.ms = lightlab::msSince(start);
  r.peakMb = double(usage.ru_maxrss) / 1024.0;
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(args[0] + " failed");
  return r;
}

std::string workDir() {
  static const std::string dir = [] {
    auto d = std::filesystem::temp_directory_path() / "lightlab_process_bench";
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

// A sphere with its normals, written once by lightlab-render itself.
std::string sphereModel(long triangles) {
  const std::string path = workDir() + "/sphere_" + std::to_string(triangles) + ".glb";
  if (!std::filesystem::exists(path))
    runProcess({LIGHTLAB_RENDER, "builtin:sphere:" + std::to_string(triangles), "-o", workDir() + "/seed.png",
                "--size", "64x64", "--export-gltf", path});
  return path;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// With LIGHTLAB_RENDER_BEFORE naming another build of lightlab-render (an earlier commit's), that one
// runs in the same alternation, so a change is measured against its own baseline in the same run.
void BM_ProcessVsFloor(benchmark::State& state) {
  const std::string model = sphereModel(state.range(0));
  const std::string png = workDir() + "/out.png";
  const char* before = std::getenv("LIGHTLAB_RENDER_BEFORE");
  std::vector<double> floorMs, ourMs, floorMb, ourMb, beforeMs;
  for (auto _ : state) {
    const Run f = runProcess({RENDER_FLOOR, model, png});
    // Same work as the floor: the file's normals, no multisampling, 1280x720, PNG level 1.
    const Run o = runProcess({LIGHTLAB_RENDER, model, "-o", png, "--msaa", "0", "--normals", "file"});
    if (before != nullptr && *before != '\0')
      beforeMs.push_back(runProcess({before, model, "-o", png, "--msaa", "0", "--normals", "file"}).ms);
    floorMs.push_back(f.ms);
    ourMs.push_back(o.ms);
    floorMb.push_back(f.peakMb);
    ourMb.push_back(o.peakMb);
    state.SetIterationTime((f.ms + o.ms) / 1000.0);
  }
  state.counters["floor_ms"] = median(floorMs);
  state.counters["lightlab_ms"] = median(ourMs);
  state.counters["time_ratio"] = median(ourMs) / median(floorMs);
  if (!beforeMs.empty()) state.counters["before_ratio"] = median(beforeMs) / median(floorMs);
  state.counters["floor_MB"] = median(floorMb);
  state.counters["lightlab_MB"] = median(ourMb);
  state.counters["memory_ratio"] = median(ourMb) / median(floorMb);
}
BENCHMARK(BM_ProcessVsFloor)
    ->Arg(100000)
    ->Arg(1000000)
    ->Apply(lightlab::bench::iterations<5>)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The validated load in this process, on the loading thread alone and split across two (LoadOptions::
// threads), back to back each iteration: the split's own speedup, apart from the rest of the process.
void BM_LoadThreads(benchmark::State& state) {
  const std::string model = sphereModel(state.range(0));
  const auto timed = [&](unsigned threads) {
    lightlab::LoadOptions options;
    options.threads = threads;
    const auto start = lightlab::Clock::now();
    benchmark::DoNotOptimize(lightlab::loadScene(model, options));
    return lightlab::msSince(start);
  };
  std::vector<double> one, two, ratio;
  for (auto _ : state) {
    one.push_back(timed(1));
    two.push_back(timed(2));
    ratio.push_back(two.back() / one.back());
    state.SetIterationTime((one.back() + two.back()) / 1000.0);
  }
  state.counters["one_ms"] = median(one);
  state.counters["two_ms"] = median(two);
  state.counters["two_over_one"] = median(ratio);
}
BENCHMARK(BM_LoadThreads)
    ->Arg(100000)
    ->Arg(1000000)
    ->Apply(lightlab::bench::iterations<9>)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// A cancel set at the start of validation, as the editor's Cancel button sets it, against the whole
// load of the same file, alternated: the time from the flag to LoadCancelled over the whole load's time.
// Validation and conversion are half the load, so a cancel seen only between stages would wait for one
// (about 0.5); one polled where progress is reported stops within a chunk (the old test's bound: 0.1).
void BM_LoadCancel(benchmark::State& state) {
  const std::string model = sphereModel(state.range(0));
  std::vector<double> wholeMs, stopMs, ratio;
  for (auto _ : state) {
    const auto start = lightlab::Clock::now();
    benchmark::DoNotOptimize(lightlab::loadScene(model));
    wholeMs.push_back(lightlab::msSince(start));
    std::atomic<bool> cancel{false};
    lightlab::Clock::time_point set;
    lightlab::LoadOptions options;
    options.cancel = &cancel;
    options.onProgress = [&](float, const char* stage) {
      if (!cancel && std::string(stage) == "validating") {
        set = lightlab::Clock::now();
        cancel = true;
      }
    };
    try {
      lightlab::loadScene(model, options);
      state.SkipWithError("the load was not cancelled");
      break;
    } catch (const lightlab::LoadCancelled&) {
      stopMs.push_back(lightlab::msSince(set));
    }
    ratio.push_back(stopMs.back() / wholeMs.back());
    state.SetIterationTime((wholeMs.back() + stopMs.back()) / 1000.0);
  }
  state.counters["whole_ms"] = median(wholeMs);
  state.counters["stop_ms"] = median(stopMs);
  state.counters["stop_over_whole"] = median(ratio);
}
BENCHMARK(BM_LoadCancel)
    ->Arg(1000000)
    ->Apply(lightlab::bench::iterations<5>)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The ambient view reads no normal: none is computed or uploaded, and the shader variant has no normal
// input. Against the full equation on the same file, alternated.
void BM_AmbientVsFullEquation(benchmark::State& state) {
  const std::string model = sphereModel(state.range(0));
  const std::string png = workDir() + "/out.png";
  std::vector<double> ambientMs, fullMs, ratios;
  for (auto _ : state) {
    const Run a = runProcess({LIGHTLAB_RENDER, model, "-o", png, "--view", "ambient"});
    const Run f = runProcess({LIGHTLAB_RENDER, model, "-o", png});
    ambientMs.push_back(a.ms);
    fullMs.push_back(f.ms);
    ratios.push_back(a.ms / f.ms);
    state.SetIterationTime((a.ms + f.ms) / 1000.0);
  }
  state.counters["ambient_ms"] = median(ambientMs);
  state.counters["full_ms"] = median(fullMs);
  state.counters["ambient_over_full"] = median(ratios);
}
BENCHMARK(BM_AmbientVsFullEquation)
    ->Arg(1000000)
    ->Apply(lightlab::bench::iterations<7>)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The default settings (4x MSAA): what the accuracy option costs in a one-shot render.
void BM_ProcessDefaults(benchmark::State& state) {
  const std::string model = sphereModel(state.range(0));
  const std::string png = workDir() + "/out.png";
  for (auto _ : state) state.SetIterationTime(runProcess({LIGHTLAB_RENDER, model, "-o", png}).ms / 1000.0);
}
BENCHMARK(BM_ProcessDefaults)
    ->Arg(100000)
    ->Apply(lightlab::bench::iterations<5>)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
