// The public normals entry points: they pick the kernel and the threads and run the passes; the
// maths, the kernels, the threading helpers, welding, creasing and the arrows live in normals/.
#include "normals.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

#include "normals/accumulate.hpp"
#include "normals/local_frame.hpp"
#include "normals/parallel.hpp"
#include "normals/shaded_mesh.hpp"
#include "normals/triangle_weights.hpp"

namespace lightlab {
namespace {

using normals_detail::AccumulateFn;
using normals_detail::Accumulator;
using normals_detail::Scratch;
using normals_detail::Spill;
using normals_detail::SpinBarrier;
using normals_detail::WorkerPool;

thread_local Scratch t_accumulatorScratch;

// The spill lists of the call that holds the worker pool, kept so their storage is reused from call
// to call. Only the pool's holder touches them.
std::vector<std::vector<Spill>>& pooledSpills(unsigned n) {
  static std::vector<std::vector<Spill>> spills;
  if (spills.size() < n) spills.resize(n);
  return spills;
}

// What the threads of one smoothing pass share.
struct SmoothPass {
  const glm::vec3* positions;
  const std::vector<std::uint32_t>& indices;
  const std::uint32_t* remap;
  std::size_t triangles;
  std::size_t vertexCount;
  unsigned threads;
  glm::vec4* acc;
  std::vector<std::uint32_t> bounds;
  AccumulateFn accumulate;
  std::vector<std::vector<Spill>>& spills;
  SpinBarrier& barrier;
  std::vector<glm::vec3>& out;
  std::vector<std::vector<std::uint32_t>> fellBack;  // per thread
  std::vector<unsigned char> unfaithful;             // per thread
};

// Thread t's share of a pass: its triangles summed, the others' spills into its vertex range taken in,
// then its range finalized.
void smoothPart(const SmoothPass& p, unsigned t) {
  // Zeroing (and page-faulting) a new result overlaps the other threads' face passes; they touch
  // it only after the barrier.
  if (t == 0) p.out.resize(p.vertexCount);
  const unsigned threads = p.threads;
  glm::vec4* const acc = p.acc;
  const std::uint32_t lo = p.bounds[t], hi = p.bounds[t + 1];
  std::memset(static_cast<void*>(acc + lo), 0, sizeof(glm::vec4) * (hi - lo));
  Accumulator a{acc, lo, hi, threads > 1 ? &p.spills[t] : nullptr,
                static_cast<std::uint32_t>(p.vertexCount) - 1};
  if (threads > 1) {
    p.spills[t].clear();
    p.spills[t].reserve(4096);
  }
  p.accumulate(p.positions, p.indices.data(), p.remap, p.triangles * t / threads,
               p.triangles * (t + 1) / threads, a);
  SmoothPass& mine = const_cast<SmoothPass&>(p);  // each thread writes only its own slots
  mine.unfaithful[t] = a.unfaithful;
  mine.fellBack[t].clear();
  if (threads > 1) {
    p.barrier.arriveAndWait();
    // In thread order, so the result does not depend on scheduling.
    for (unsigned s = 0; s < threads; ++s) {
      if (s == t) continue;
      for (const Spill& sp : p.spills[s]) {
        if (sp.v >= lo && sp.v < hi) acc[sp.v] += sp.c;
      }
    }
    // A welded vertex may read a representative in another thread's range.
    if (p.remap) p.barrier.arriveAndWait();
  }
  if (p.remap)
    normals_detail::finalizeRange<true>(acc, p.remap, p.out.data(), lo, hi, mine.fellBack[t]);
  else
    normals_detail::finalizeRange<false>(acc, p.remap, p.out.data(), lo, hi, mine.fellBack[t]);
}

// Runs smoothPart for every thread of `p`: on the pool when the caller holds it (and releases it),
// else on threads started for this call.
void runPass(SmoothPass& p, WorkerPool* pool) {
  if (p.threads == 1) {
    smoothPart(p, 0);
    return;
  }
  if (pool) {
    pool->run(
        p.threads, [](void* ctx, unsigned t) { smoothPart(*static_cast<const SmoothPass*>(ctx), t); }, &p);
    pool->release();
    return;
  }
  std::vector<std::thread> started;
  started.reserve(p.threads - 1);
  for (unsigned t = 1; t < p.threads; ++t) started.emplace_back(smoothPart, std::cref(p), t);
  smoothPart(p, 0);
  for (std::thread& th : started) th.join();
}

// Vertex normals, optionally accumulated over welded groups (remap[v] = the group's representative,
// remap[r] == r); every vertex gets its representative's normal. Appends to fellBack (when given) the
// vertices that got kFallbackNormal for want of a usable sum.
void smoothNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                   const std::uint32_t* remap, Weighting weighting, unsigned requestedThreads,
                   std::vector<glm::vec3>& out, std::vector<std::uint32_t>* fellBack = nullptr) {
  const std::size_t vertexCount = positions.size();
  const std::size_t triangles = indices.size() / 3;
  if (vertexCount == 0) {
    out.clear();
    return;
  }
  const auto V = static_cast<std::uint32_t>(vertexCount);
  // Not value-initialised: each thread zeroes the range it owns, so the first touch is its own.
  glm::vec4* const acc = static_cast<glm::vec4*>(t_accumulatorScratch.get(sizeof(glm::vec4) * vertexCount));

  unsigned threads = normals_detail::chooseThreads(triangles, requestedThreads);
  std::vector<std::uint32_t> bounds;
  if (threads > 1 && !normals_detail::splitVertexRanges(indices.data(), remap, triangles, V, threads, bounds))
    threads = 1;
  if (threads == 1) bounds = {0, V};

  const AccumulateFn accumulate = normals_detail::pickAccumulate(weighting, remap != nullptr, threads > 1);
  WorkerPool* pool = nullptr;
  if (threads > 1 && WorkerPool::instance().acquire()) pool = &WorkerPool::instance();
  std::vector<std::vector<Spill>> localSpills;
  if (threads > 1 && !pool) localSpills.resize(threads);
  std::vector<std::vector<Spill>>& spills = pool ? pooledSpills(threads) : localSpills;
  SpinBarrier barrier(threads);
  // One pass over some positions (the mesh's, or the same mesh in a local frame): everything else is shared.
  auto makePass = [&](const glm::vec3* pos, std::vector<std::uint32_t> passBounds,
                      std::vector<std::vector<Spill>>& passSpills) {
    return SmoothPass{pos,
                      indices,
                      remap,
                      triangles,
                      vertexCount,
                      threads,
                      acc,
                      std::move(passBounds),
                      accumulate,
                      passSpills,
                      barrier,
                      out,
                      std::vector<std::vector<std::uint32_t>>(threads),
                      std::vector<unsigned char>(threads, 0)};
  };
  SmoothPass pass = makePass(positions.data(), std::move(bounds), spills);
  runPass(pass, pool);
  // Area and Max weights scale with the mesh: beyond about 1e19 or below 1e-19 some no longer fit a
  // float. The same mesh in a local frame about unit size gives the normals it has at unit scale.
  std::vector<glm::vec3> local;
  if (std::find(pass.unfaithful.begin(), pass.unfaithful.end(), 1) != pass.unfaithful.end())
    local = normals_detail::localFramePositions(positions, 2);
  if (!local.empty()) {
    if (threads > 1 && WorkerPool::instance().acquire())
      pool = &WorkerPool::instance();
    else
      pool = nullptr;
    if (threads > 1 && !pool) localSpills.resize(threads);
    SmoothPass again = makePass(local.data(), pass.bounds, pool ? pooledSpills(threads) : localSpills);
    runPass(again, pool);
    pass.fellBack = std::move(again.fellBack);
  }
  if (fellBack)
    for (const std::vector<std::uint32_t>& f : pass.fellBack)
      fellBack->insert(fellBack->end(), f.begin(), f.end());
}

}  // namespace

void normals_detail::countedVertexNormals(const std::vector<glm::vec3>& positions,
                                          const std::vector<std::uint32_t>& indices, Weighting weighting,
                                          bool weld, std::vector<glm::vec3>& out,
                                          std::vector<std::uint32_t>& fellBack) {
  std::vector<std::uint32_t> rep;
  if (weld) rep = weldMap(positions);
  std::vector<std::uint32_t> all;
  smoothNormals(positions, indices, weld ? rep.data() : nullptr, weighting, 0, out, &all);
  fellBack.clear();
  if (all.empty()) return;
  // Rare (a mesh with fallbacks): only then find which vertices a triangle uses; an unused vertex
  // is never drawn, so its fallback is nobody's concern.
  std::vector<unsigned char> used(positions.size(), 0);
  for (std::uint32_t i : indices) used[i] = 1;
  std::sort(all.begin(), all.end());
  for (std::uint32_t v : all)
    if (used[v]) fellBack.push_back(v);
}

std::vector<glm::vec3> faceNormals(const std::vector<glm::vec3>& positions,
                                   const std::vector<std::uint32_t>& indices, std::size_t* degenerate) {
  const std::size_t triangles = indices.size() / 3;
  std::vector<glm::vec3> out(triangles);
  for (std::size_t f = 0; f < triangles; ++f) {
    const std::uint32_t i0 = indices[3 * f], i1 = indices[3 * f + 1], i2 = indices[3 * f + 2];
    const normals_detail::TriangleGeometry t =
        normals_detail::triangleGeometry<true>(positions.data(), i0, i1, i2);
    out[f] = normals_detail::unitFaceNormal(positions.data(), i0, i1, i2, t);
    if (degenerate && !t.valid && !t.wide) ++*degenerate;
  }
  return out;
}

void vertexNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                   Weighting weighting, std::vector<glm::vec3>& out, unsigned threads) {
  smoothNormals(positions, indices, nullptr, weighting, threads, out);
}

std::vector<glm::vec3> vertexNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<std::uint32_t>& indices, Weighting weighting,
                                     unsigned threads) {
  std::vector<glm::vec3> out;
  vertexNormals(positions, indices, weighting, out, threads);
  return out;
}

void weldedVertexNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices,
                         Weighting weighting, std::vector<glm::vec3>& out, unsigned threads) {
  const std::vector<std::uint32_t> rep = weldMap(positions);
  smoothNormals(positions, indices, rep.data(), weighting, threads, out);
}

std::vector<glm::vec3> weldedVertexNormals(const std::vector<glm::vec3>& positions,
                                           const std::vector<std::uint32_t>& indices, Weighting weighting,
                                           unsigned threads) {
  std::vector<glm::vec3> out;
  weldedVertexNormals(positions, indices, weighting, out, threads);
  return out;
}

ShadedMesh buildShadedMesh(const Mesh& mesh, const NormalSettings& settings) {
  ShadedMesh out;
  NormalMode mode = settings.mode;
  if (mode == NormalMode::File && !mesh.hasNormals()) mode = NormalMode::Vertex;
  out.mode = mode;
  if (mode == NormalMode::File) {
    normals_detail::fileStreams(mesh, settings.weighting, out);
  } else if (mode == NormalMode::Face) {
    normals_detail::faceStreams(mesh, out);
  } else if (settings.creaseDeg < 180.0f) {
    normals_detail::creasedStreams(mesh, settings, out);
  } else {
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> fellBack;
    normals_detail::countedVertexNormals(mesh.positions, mesh.indices, settings.weighting, settings.weld,
                                         normals, fellBack);
    normals_detail::indexedStreams(mesh, normals, out);
    out.fallbackNormals = fellBack.size();
  }
  return out;
}

}  // namespace lightlab
