#include "gltf/two_threads.hpp"

#include <atomic>
#include <limits>
#include <system_error>
#include <thread>
#include <vector>

namespace lightlab::gltf {
namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

struct Run {
  Run(std::size_t count, const std::function<void(std::size_t)>& work)
      : n(count), task(work), errors(count) {}

  std::size_t n;
  const std::function<void(std::size_t)>& task;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> failed{kNone};  // the lowest task that threw so far
  std::vector<std::exception_ptr> errors;  // by task; each slot written by the one thread that ran it

  void fail(std::size_t i, std::exception_ptr error) {
    errors[i] = std::move(error);
    std::size_t seen = failed.load();
    while (i < seen && !failed.compare_exchange_weak(seen, i)) {
    }
  }

  // Claims are increasing, so when a thread stops at a claim past `failed`, every earlier task was
  // claimed by one of the two threads and runs to its end.
  void work(const std::function<void()>* afterEach) {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n || i > failed.load()) return;
      try {
        task(i);
        if (afterEach != nullptr && *afterEach) (*afterEach)();
      } catch (...) {
        fail(i, std::current_exception());
      }
    }
  }
};

}  // namespace

TaskFailure runTasks(std::size_t n, const std::function<void(std::size_t)>& task, bool twoThreads,
                     const std::function<void()>& afterEach) {
  Run run(n, task);
  std::thread helper;
  if (twoThreads && n > 1) {
    try {
      helper = std::thread([&run] { run.work(nullptr); });
    } catch (const std::system_error&) {
      // No second thread to be had: the calling thread does it all.
    }
  }
  run.work(&afterEach);
  if (helper.joinable()) helper.join();
  const std::size_t failed = run.failed.load();
  if (failed == kNone) return {};
  return {failed, run.errors[failed]};
}

void runTasksOrThrow(std::size_t n, const std::function<void(std::size_t)>& task, bool twoThreads,
                     const std::function<void()>& afterEach) {
  const TaskFailure failure = runTasks(n, task, twoThreads, afterEach);
  if (failure) std::rethrow_exception(failure.error);
}

}  // namespace lightlab::gltf
