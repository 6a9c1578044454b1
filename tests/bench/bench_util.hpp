#pragma once
// What the benchmarks share: how long each runs, and the median of per-iteration figures. Run by hand, a
// benchmark runs as long as a stable figure needs; with LIGHTLAB_BENCH_SMOKE=1 in the environment (the
// test command's smoke run, tests/bench/bench_smoke.py) each runs a few iterations: enough to show that
// it still runs and what its ratios come to, not to measure them.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace lightlab::bench {

inline bool smoke() {
  static const bool on = [] {
    const char* v = std::getenv("LIGHTLAB_BENCH_SMOKE");
    return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
  }();
  return on;
}

/// Iterations of every benchmark in the smoke run: a median of three per-iteration ratios.
inline constexpr int kSmokeIterations = 3;

/// At least kMs milliseconds by hand, kSmokeIterations in the smoke run: `->Apply(bench::minTime<1000>)`.
template <int kMs>
void minTime(benchmark::internal::Benchmark* b) {
  if (smoke())
    b->Iterations(kSmokeIterations);
  else
    b->MinTime(kMs / 1000.0);
}

/// Reported in milliseconds, and minTime<kMs>: `->Apply(bench::millisecondsFor<2000>)`.
template <int kMs>
void millisecondsFor(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond);
  minTime<kMs>(b);
}

/// kN iterations by hand, at most kSmokeIterations in the smoke run: `->Apply(bench::iterations<5>)`.
template <int kN>
void iterations(benchmark::internal::Benchmark* b) {
  b->Iterations(smoke() ? std::min(kN, kSmokeIterations) : kN);
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace lightlab::bench
