#pragma once
// Measures accuracy off the main thread: a hidden GLFW window (made on the main thread, sharing
// nothing) gives the worker a GL context of its own, so the viewport keeps drawing while it measures.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "accuracy.hpp"

struct GLFWwindow;

namespace lightlab {

/// One measurement at a time on a worker thread, with progress and Cancel. Call from the main thread.
class AccuracyWorker {
 public:
  /// What a measurement ended with.
  struct Result {
    bool cancelled = false;
    std::string error;  ///< empty when it finished
    AccuracyReport report;
  };

  /// `wake` (thread-safe) is called from the worker when there is news: progress, the end.
  explicit AccuracyWorker(std::function<void()> wake) : m_wake(std::move(wake)) {}
  AccuracyWorker(const AccuracyWorker&) = delete;
  AccuracyWorker& operator=(const AccuracyWorker&) = delete;
  /// Cancels a running measurement and waits for its thread, then destroys the hidden window.
  ~AccuracyWorker();

  /// Starts measuring `scene` (kept alive by the worker) under `settings` with measureAccuracyFor, at
  /// settings.output's size (`options`' own size is not used). False, with the reason in
  /// `error`, when the worker's context cannot be made or a measurement is already running.
  bool start(std::shared_ptr<const Scene> scene, const Settings& settings, AccuracyOptions options,
             std::string& error);
  bool busy() const { return m_thread.joinable(); }
  float progress() const { return m_progress.load(); }
  /// Asks the measurement to stop; take() then reports it cancelled.
  void cancel() { m_cancel = true; }
  bool cancelling() const { return m_cancel.load(); }
  /// Once the thread has ended: its result (the thread is joined). Nothing while it runs or when idle.
  std::optional<Result> take();

 private:
  void run(std::shared_ptr<const Scene> scene, Settings settings, AccuracyOptions options);

  std::function<void()> m_wake;
  GLFWwindow* m_context = nullptr;  ///< the hidden window whose context the worker makes current
  std::thread m_thread;
  std::atomic<bool> m_cancel{false}, m_done{false};
  std::atomic<float> m_progress{0.0f};
  Result m_result;  ///< written by the worker before m_done is set
};

}  // namespace lightlab
