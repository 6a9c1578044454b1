#include "parallel.hpp"

#include <algorithm>

namespace lightlab::normals_detail {
namespace {

// Below this many triangles per thread, starting a thread costs more than it saves.
constexpr std::size_t kMinTrianglesPerThread = 100000;
constexpr std::size_t kAutoThreadThreshold = 200000;

}  // namespace

unsigned chooseThreads(std::size_t triangles, unsigned requested) {
  unsigned t = requested;
  if (t == 0) {
    if (triangles < kAutoThreadThreshold) return 1;
    t = std::max(1u, std::thread::hardware_concurrency());
    t = std::min<std::size_t>(t, std::max<std::size_t>(1, triangles / kMinTrianglesPerThread));
  }
  // Never more threads than chunks of a reasonable size, and never absurd counts.
  t = static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(1, triangles / 4096)));
  return std::min(t, 64u);
}

bool splitVertexRanges(const std::uint32_t* idx, const std::uint32_t* remap, std::size_t triangles,
                       std::uint32_t vertexCount, unsigned threads, std::vector<std::uint32_t>& bounds) {
  auto vert = [&](std::size_t corner) { return remap ? remap[idx[corner]] : idx[corner]; };
  bounds.assign(threads + 1, 0);
  bounds[threads] = vertexCount;
  for (unsigned t = 1; t < threads; ++t) {
    const std::size_t end = triangles * t / threads;
    const std::size_t begin = end > 32 ? end - 32 : 0;
    std::uint32_t hi = 0;
    for (std::size_t c = 3 * begin; c < 3 * end; ++c) hi = std::max(hi, vert(c));
    bounds[t] = std::min(vertexCount, std::max(bounds[t - 1], hi + 1));
  }
  std::size_t outside = 0, sampled = 0;
  for (unsigned t = 0; t < threads; ++t) {
    const std::size_t f0 = triangles * t / threads, f1 = triangles * (t + 1) / threads;
    const std::size_t step = std::max<std::size_t>(1, (f1 - f0) / 256);
    for (std::size_t f = f0; f < f1; f += step) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = vert(3 * f + k);
        outside += v < bounds[t] || v >= bounds[t + 1];
        ++sampled;
      }
    }
  }
  return outside * 20 <= sampled;  // at most 5% of corners spill
}

WorkerPool& WorkerPool::instance() {
  static WorkerPool pool;
  return pool;
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  for (std::thread& t : m_workers) t.join();
}

void WorkerPool::run(unsigned n, Fn fn, void* ctx) {
  while (m_workers.size() + 1 < n) {
    const unsigned id = static_cast<unsigned>(m_workers.size()) + 1;
    m_workers.emplace_back([this, id] { loop(id); });
  }
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_fn = fn;
    m_ctx = ctx;
    m_n = n;
    m_pending.store(static_cast<unsigned>(m_workers.size()), std::memory_order_relaxed);
    ++m_generation;
  }
  m_wake.notify_all();
  fn(ctx, 0);
  // The workers finish within microseconds of the caller (the work is split evenly), so waiting
  // on a futex would add its wake-up latency to every call.
  while (m_pending.load(std::memory_order_acquire) != 0) std::this_thread::yield();
}

void WorkerPool::loop(unsigned id) {
  std::uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(m_mutex);
  for (;;) {
    m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
    if (m_stop) return;
    seen = m_generation;
    const Fn fn = m_fn;
    void* const ctx = m_ctx;
    const unsigned n = m_n;
    lock.unlock();
    if (id < n) fn(ctx, id);
    lock.lock();
    m_pending.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace lightlab::normals_detail
