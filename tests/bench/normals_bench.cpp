// Vertex normals against the seed's CalcNormals, measured in the same binary so the ratio is what counts
// (the machine is a shared 2-core VM). items_per_second counts triangles.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <condition_variable>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bench_util.hpp"
#include "builtin_models.hpp"
#include "hard_mesh.hpp"
#include "normals.hpp"
#include "timing.hpp"

namespace {

using lightlab::Mesh;
using lightlab::Weighting;

// 2 * segments * (rings - 1) triangles.
const Mesh& sphere(int triangles) {
  static std::map<int, Mesh> cache;
  auto it = cache.find(triangles);
  if (it != cache.end()) return it->second;
  Mesh m = triangles >= 1000000 ? lightlab::makeUvSphere(501, 1000) : lightlab::makeUvSphere(201, 250);
  return cache.emplace(triangles, std::move(m)).first->second;
}

// The seed's CalcNormals, kept in its structure: interleaved vertices, unit face normals added to each
// corner, then an unguarded normalize.
void seedCalcNormals(const unsigned int* pIndices, unsigned int IndexCount, lightlab::Vertex* pVertices,
                     unsigned int VertexCount) {
  for (unsigned int i = 0; i < IndexCount; i += 3) {
    unsigned int Index0 = pIndices[i];
    unsigned int Index1 = pIndices[i + 1];
    unsigned int Index2 = pIndices[i + 2];
    glm::vec3 v1 = pVertices[Index1].m_pos - pVertices[Index0].m_pos;
    glm::vec3 v2 = pVertices[Index2].m_pos - pVertices[Index0].m_pos;
    glm::vec3 Normal = glm::cross(v1, v2);
    const float Length = std::sqrt(Normal.x * Normal.x + Normal.y * Normal.y + Normal.z * Normal.z);
    Normal.x /= Length;
    Normal.y /= Length;
    Normal.z /= Length;
    pVertices[Index0].m_normal += Normal;
    pVertices[Index1].m_normal += Normal;
    pVertices[Index2].m_normal += Normal;
  }
  for (unsigned int i = 0; i < VertexCount; i++) {
    glm::vec3& n = pVertices[i].m_normal;
    const float Length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    n.x /= Length;
    n.y /= Length;
    n.z /= Length;
  }
}

std::vector<lightlab::Vertex> seedVertices(const Mesh& m) {
  std::vector<lightlab::Vertex> v(m.positions.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {m.positions[i], glm::vec2(0.0f), glm::vec3(0.0f)};
  return v;
}

double nanPercent(const std::vector<glm::vec3>& n) {
  std::size_t bad = 0;
  for (const glm::vec3& v : n) bad += !(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
  return 100.0 * double(bad) / double(n.size());
}

void runSeed(benchmark::State& state, const Mesh& m) {
  std::vector<lightlab::Vertex> verts = seedVertices(m);
  for (auto _ : state) {
    // The seed's Vertex constructor zeroes the normal; a recompute starts from there.
    for (lightlab::Vertex& v : verts) v.m_normal = glm::vec3(0.0f);
    seedCalcNormals(m.indices.data(), static_cast<unsigned>(m.indices.size()), verts.data(),
                    static_cast<unsigned>(verts.size()));
    benchmark::DoNotOptimize(verts.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.triangleCount()));
  std::vector<glm::vec3> n(verts.size());
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = verts[i].m_normal;
  state.counters["nan_vertex_pct"] = nanPercent(n);
}

void BM_SeedCalcNormals(benchmark::State& state, int triangles) {
  runSeed(state, sphere(triangles));
}

void BM_SeedCalcNormalsHard(benchmark::State& state, int triangles) {
  runSeed(state, lightlab::test::makeHardMesh(sphere(triangles)));
}

void BM_VertexNormals(benchmark::State& state, Weighting w, bool weld, int triangles, unsigned threads) {
  const Mesh& m = sphere(triangles);
  // Into storage kept across iterations, as the seed's loop writes into its vertex array: a recompute.
  std::vector<glm::vec3> n;
  for (auto _ : state) {
    if (weld)
      lightlab::weldedVertexNormals(m.positions, m.indices, w, n, threads);
    else
      lightlab::vertexNormals(m.positions, m.indices, w, n, threads);
    benchmark::DoNotOptimize(n.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.triangleCount()));
}

void BM_VertexNormalsHard(benchmark::State& state, Weighting w, int triangles) {
  const Mesh m = lightlab::test::makeHardMesh(sphere(triangles));
  std::vector<glm::vec3> n;
  for (auto _ : state) {
    lightlab::vertexNormals(m.positions, m.indices, w, n, 1);
    benchmark::DoNotOptimize(n.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.triangleCount()));
  state.counters["nan_vertex_pct"] = nanPercent(n);
}

void BM_BuildShadedMesh(benchmark::State& state, Weighting w, int triangles) {
  const Mesh& m = sphere(triangles);
  lightlab::NormalSettings s;
  s.mode = lightlab::NormalMode::Vertex;
  s.weighting = w;
  for (auto _ : state) {
    lightlab::ShadedMesh sm = lightlab::buildShadedMesh(m, s);
    benchmark::DoNotOptimize(sm.vertices.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.triangleCount()));
}

void BM_WeldMap(benchmark::State& state, int triangles) {
  const Mesh& m = sphere(triangles);
  for (auto _ : state) {
    std::vector<std::uint32_t> map = lightlab::weldMap(m.positions);
    benchmark::DoNotOptimize(map.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.triangleCount()));
}

void BM_FaceNormals(benchmark::State& state, int triangles) {
  const Mesh& m = sphere(triangles);
  for (auto _ : state) {
    std::vector<glm::vec3> n = lightlab::faceNormals(m.positions, m.indices);
    benchmark::DoNotOptimize(n.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.triangleCount()));
}

// Ratios measured in alternation: each iteration times the peer and ours back to back, so a change in
// the machine's speed (shared host, other load) hits both; the counters are ratios of the summed times.
// speed_vs_seed > 1: ours is faster than the seed's loop; speedup: one thread's time over two threads'.
using lightlab::Clock;
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double secondsOf(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return lightlab::secondsSince(t0);
}

void BM_RatioToSeed(benchmark::State& state, Weighting w, bool weld, int triangles) {
  const Mesh& m = sphere(triangles);
  std::vector<lightlab::Vertex> verts = seedVertices(m);
  std::vector<glm::vec3> n;
  double seed = 0.0, ours = 0.0;
  for (auto _ : state) {
    seed += secondsOf([&] {
      for (lightlab::Vertex& v : verts) v.m_normal = glm::vec3(0.0f);
      seedCalcNormals(m.indices.data(), static_cast<unsigned>(m.indices.size()), verts.data(),
                      static_cast<unsigned>(verts.size()));
      benchmark::DoNotOptimize(verts.data());
    });
    ours += secondsOf([&] {
      if (weld)
        lightlab::weldedVertexNormals(m.positions, m.indices, w, n, 1);
      else
        lightlab::vertexNormals(m.positions, m.indices, w, n, 1);
      benchmark::DoNotOptimize(n.data());
    });
    benchmark::ClobberMemory();
  }
  state.counters["speed_vs_seed"] = seed / ours;
  state.counters["ours_Mtri_per_s"] = double(state.iterations()) * double(m.triangleCount()) / ours / 1e6;
  state.counters["seed_Mtri_per_s"] = double(state.iterations()) * double(m.triangleCount()) / seed / 1e6;
}

// One helper thread parked on a condition variable, woken for each job: the same hand-off the normals'
// worker pool uses, so the ceiling below pays what the library pays to start its second thread.
class HelperThread {
 public:
  HelperThread() : m_thread([this] { loop(); }) {}
  ~HelperThread() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_quit = true;
    }
    m_wake.notify_one();
    m_thread.join();
  }
  /// Runs `theirs` on the helper and `mine` on the caller; returns when both are done.
  void run(const std::function<void()>& theirs, const std::function<void()>& mine) {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_job = &theirs;
    }
    m_wake.notify_one();
    // Wait for the helper even if `mine` throws: it still uses `theirs`.
    struct Join {
      HelperThread& h;
      ~Join() {
        std::unique_lock<std::mutex> lock(h.m_mutex);
        h.m_done.wait(lock, [this] { return h.m_job == nullptr; });
      }
    } join{*this};
    mine();
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(m_mutex);
    while (true) {
      m_wake.wait(lock, [this] { return m_quit || m_job != nullptr; });
      if (m_quit) return;
      lock.unlock();
      (*m_job)();
      lock.lock();
      m_job = nullptr;
      m_done.notify_one();
    }
  }
  std::mutex m_mutex;
  std::condition_variable m_wake, m_done;
  const std::function<void()>* m_job = nullptr;
  bool m_quit = false;
  std::thread m_thread;
};

// Unit face normals of triangles [f0, f1): the gathers and cross products of the normals pass with no
// shared writes, so two threads on halves gain all the machine gives (the ceiling).
void faceNormalsRange(const Mesh& m, std::size_t f0, std::size_t f1, glm::vec3* out) {
  for (std::size_t f = f0; f < f1; ++f) {
    const glm::vec3& a = m.positions[m.indices[3 * f]];
    const glm::vec3& b = m.positions[m.indices[3 * f + 1]];
    const glm::vec3& c = m.positions[m.indices[3 * f + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    out[f] = n / std::max(glm::length(n), 1e-30f);
  }
}

// Two threads against one, timed in alternation within each iteration. The host is shared, so the
// other core is not always ours: each iteration also times the ceiling (faceNormalsRange on one thread
// and on two), and `of_ceiling` says how much of what the machine gave at that moment the library got,
// and the hand-off alone (an empty job on the helper).
// Medians of the per-iteration ratios, so one descheduled iteration does not move the figure.
void BM_ThreadSpeedup(benchmark::State& state, Weighting w, int triangles) {
  const Mesh& m = sphere(triangles);
  const std::size_t faces = m.triangleCount();
  std::vector<glm::vec3> n, faceOut(faces);
  HelperThread helper;
  std::vector<double> ours, ceiling, handoff, single;
  double one = 0.0, two = 0.0;
  for (auto _ : state) {
    const double t1 = secondsOf([&] { lightlab::vertexNormals(m.positions, m.indices, w, n, 1); });
    const double t2 = secondsOf([&] { lightlab::vertexNormals(m.positions, m.indices, w, n, 2); });
    const double c1 = secondsOf([&] { faceNormalsRange(m, 0, faces, faceOut.data()); });
    const double c2 = secondsOf([&] {
      helper.run([&] { faceNormalsRange(m, faces / 2, faces, faceOut.data()); },
                 [&] { faceNormalsRange(m, 0, faces / 2, faceOut.data()); });
    });
    const double wake = secondsOf([&] { helper.run([] {}, [] {}); });
    benchmark::DoNotOptimize(n.data());
    benchmark::DoNotOptimize(faceOut.data());
    handoff.push_back(wake);
    single.push_back(t1);
    one += t1;
    two += t2;
    ours.push_back(t1 / t2);
    ceiling.push_back(c1 / c2);
  }
  state.counters["speedup"] = median(ours);
  state.counters["speedup_of_sums"] = one / two;
  state.counters["ceiling"] = median(ceiling);
  state.counters["of_ceiling"] = median(ours) / median(ceiling);
  // Waking a parked thread and hearing back costs this much on this host; against a one-thread time of
  // `one_ms`, it caps the speedup at one_ms / (one_ms / 2 + handoff) however the work is split.
  state.counters["one_ms"] = median(single) * 1e3;
  state.counters["handoff_us"] = median(handoff) * 1e6;
}

const std::pair<const char*, Weighting> kWeightings[] = {{"uniform", Weighting::Uniform},
                                                         {"area", Weighting::Area},
                                                         {"angle", Weighting::Angle},
                                                         {"max", Weighting::Max}};

void registerAll() {
  using benchmark::RegisterBenchmark;
  for (int n : {100000, 1000000}) {
    const std::string sn = std::to_string(n);
    RegisterBenchmark(("BM_SeedCalcNormals/" + sn).c_str(), BM_SeedCalcNormals, n)
        ->Unit(benchmark::kMillisecond);
    for (const auto& [name, w] : kWeightings) {
      for (bool weld : {false, true}) {
        const std::string full =
            std::string("BM_VertexNormals/") + name + (weld ? "/weld/" : "/noweld/") + sn;
        // Single-threaded, as the seed's loop.
        RegisterBenchmark(full.c_str(), BM_VertexNormals, w, weld, n, 1u)->Unit(benchmark::kMillisecond);
      }
    }
  }
  for (const auto& [name, w] : kWeightings) {
    for (unsigned t : {1u, 2u}) {
      RegisterBenchmark(
          (std::string("BM_VertexNormalsThreads/") + name + "/1M/threads:" + std::to_string(t)).c_str(),
          BM_VertexNormals, w, false, 1000000, t)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  for (int n : {100000, 1000000}) {
    for (const auto& [name, w] : kWeightings) {
      for (bool weld : {false, true}) {
        const std::string full =
            std::string("BM_RatioToSeed/") + name + (weld ? "/weld/" : "/noweld/") + std::to_string(n);
        RegisterBenchmark(full.c_str(), BM_RatioToSeed, w, weld, n)
            ->Unit(benchmark::kMillisecond)
            ->Apply(lightlab::bench::minTime<1000>);
      }
    }
  }
  // Just above the size where two threads start (kAutoThreadThreshold), and at 1M.
  for (int n : {300000, 1000000}) {
    for (const auto& [name, w] : kWeightings) {
      RegisterBenchmark((std::string("BM_ThreadSpeedup/") + name + "/" + std::to_string(n)).c_str(),
                        BM_ThreadSpeedup, w, n)
          ->Unit(benchmark::kMillisecond)
          ->Apply(lightlab::bench::minTime<1000>);
    }
  }
  RegisterBenchmark("BM_SeedCalcNormalsHard/100000", BM_SeedCalcNormalsHard, 100000)
      ->Unit(benchmark::kMillisecond);
  for (const auto& [name, w] : kWeightings) {
    RegisterBenchmark((std::string("BM_VertexNormalsHard/") + name + "/100000").c_str(), BM_VertexNormalsHard,
                      w, 100000)
        ->Unit(benchmark::kMillisecond);
  }
  RegisterBenchmark("BM_WeldMap/1000000", BM_WeldMap, 1000000)->Unit(benchmark::kMillisecond);
  RegisterBenchmark("BM_FaceNormals/1000000", BM_FaceNormals, 1000000)->Unit(benchmark::kMillisecond);
  RegisterBenchmark("BM_BuildShadedMesh/area/noweld/1000000", BM_BuildShadedMesh, Weighting::Area, 1000000)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
