#pragma once
// Private to lightlab_render (render/normals*): what running the normals pass on several threads
// needs: how many threads, which vertex range each owns, per-thread scratch memory, the barrier
// between phases and the pool of parked workers.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "internal.hpp"

namespace lightlab::normals_detail {

/// How many threads to use for `triangles` triangles when `requested` were asked for (0 = choose).
unsigned chooseThreads(std::size_t triangles, unsigned requested);

/// Vertex ranges owned by each thread (bounds[t] to bounds[t + 1]), derived from the vertices the
/// triangle chunks touch. Returns false if the index order has too little locality for the split to
/// pay (most corners would spill).
bool splitVertexRanges(const std::uint32_t* idx, const std::uint32_t* remap, std::size_t triangles,
                       std::uint32_t vertexCount, unsigned threads, std::vector<std::uint32_t>& bounds);

/// Working memory kept per thread between calls. A fresh multi-megabyte block costs a page fault per
/// 4 KiB on first touch (about as much as the normals themselves at 1M triangles); a recompute after
/// a settings change reuses the block instead. It grows to the largest mesh seen and is never shrunk.
class Scratch {
 public:
  void* get(std::size_t bytes) {
    if (bytes > m_size) {
      m_data.reset(new unsigned char[bytes]);
      m_size = bytes;
    }
    return m_data.get();
  }

 private:
  std::unique_ptr<unsigned char[]> m_data;
  std::size_t m_size = 0;
};

/// Spin-then-yield barrier: the phases are milliseconds long, so a condition variable's wake-up
/// latency would be the larger cost.
class SpinBarrier {
 public:
  explicit SpinBarrier(unsigned n) : m_count(n) {}
  void arriveAndWait() {
    const unsigned gen = m_generation.load(std::memory_order_acquire);
    if (m_waiting.fetch_add(1, std::memory_order_acq_rel) + 1 == m_count) {
      m_waiting.store(0, std::memory_order_relaxed);
      m_generation.fetch_add(1, std::memory_order_acq_rel);
      return;
    }
    while (m_generation.load(std::memory_order_acquire) == gen) std::this_thread::yield();
  }

 private:
  const unsigned m_count;
  std::atomic<unsigned> m_waiting{0};
  std::atomic<unsigned> m_generation{0};
};

/// Worker threads started on first use, parked on a condition variable between calls and joined at
/// exit: starting a thread per call cost about as much as a tenth of the work at 1M triangles. One
/// call at a time uses the pool (others start threads of their own, as before the pool).
class WorkerPool {
 public:
  using Fn = void (*)(void*, unsigned);

  static WorkerPool& instance();
  ~WorkerPool();

  /// Whether the calling thread may use the pool; if so it must call run() and then release().
  bool acquire() { return m_inUse.try_lock(); }
  void release() { m_inUse.unlock(); }
  /// fn(ctx, t) for t in [0, n): t = 0 on the caller, the others on workers; returns when all are done.
  void run(unsigned n, Fn fn, void* ctx);

 private:
  WorkerPool() = default;
  void loop(unsigned id);

  std::mutex m_inUse;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::vector<std::thread> m_workers;
  Fn m_fn = nullptr;
  void* m_ctx = nullptr;
  unsigned m_n = 0;
  std::atomic<unsigned> m_pending{0};
  std::uint64_t m_generation = 0;
  bool m_stop = false;
};

}  // namespace lightlab::normals_detail
