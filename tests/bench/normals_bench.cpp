// Vertex normals against the seed's CalcNormals, measured in the same binary so the ratio is what counts
// (the machine is a shared 2-core VM). items_per_second counts triangles.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "builtin_models.hpp"
#include "hard_mesh.hpp"
#include "normals.hpp"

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
using Clock = std::chrono::steady_clock;
double secondsOf(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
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

void BM_ThreadSpeedup(benchmark::State& state, Weighting w, int triangles) {
  const Mesh& m = sphere(triangles);
  std::vector<glm::vec3> n;
  double one = 0.0, two = 0.0;
  for (auto _ : state) {
    one += secondsOf([&] { lightlab::vertexNormals(m.positions, m.indices, w, n, 1); });
    two += secondsOf([&] { lightlab::vertexNormals(m.positions, m.indices, w, n, 2); });
    benchmark::DoNotOptimize(n.data());
  }
  state.counters["speedup"] = one / two;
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
            ->MinTime(1.0);
      }
    }
  }
  for (const auto& [name, w] : kWeightings) {
    RegisterBenchmark((std::string("BM_ThreadSpeedup/") + name + "/1000000").c_str(), BM_ThreadSpeedup, w,
                      1000000)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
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
