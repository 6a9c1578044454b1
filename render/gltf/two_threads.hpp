#pragma once
// Internal to the render library: the loader's tiny pool of two, the loading thread and one helper,
// for checks and copies that are independent of each other but must fail as a serial run would.
#include <cstddef>
#include <exception>
#include <functional>

#include "internal.hpp"

namespace lightlab::gltf {

/// What a run of tasks ended with: the lowest-numbered task that threw and its exception, if any.
struct TaskFailure {
  std::size_t task = 0;
  std::exception_ptr error;  // null when every task ran to the end
  explicit operator bool() const { return error != nullptr; }
};

/// Runs task(0) .. task(n - 1), each once, on the calling thread and (with `twoThreads`) one helper
/// thread, claiming them in increasing order. Once task k has thrown, tasks after k are skipped, and
/// every task before k still runs, so the failure returned is the one a serial run would have met first.
/// `afterEach` runs on the calling thread after each task it ran (progress); an exception from it stops
/// the run like a task's. Returns only when both threads have stopped.
TaskFailure runTasks(std::size_t n, const std::function<void(std::size_t)>& task, bool twoThreads,
                     const std::function<void()>& afterEach = {});

/// runTasks, rethrowing the failure.
void runTasksOrThrow(std::size_t n, const std::function<void(std::size_t)>& task, bool twoThreads,
                     const std::function<void()>& afterEach = {});

}  // namespace lightlab::gltf
