#pragma once
// A model load on a worker thread (read, parse, validate, convert: loadScene), polled by the editor's
// frame, which uploads the result on the GL thread. Cancelling never blocks the UI: the worker is told
// to stop (LoadOptions::cancel) and its result, whenever it comes, is thrown away.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scene.hpp"
#include "scene_source.hpp"

namespace lightlab {

/// One load in flight, or finished and not yet taken.
class BackgroundLoad {
 public:
  enum class State { Running, Done, Failed, Cancelled };

  /// Starts loading `source` on a new thread. `wake` is called from that thread when there is news
  /// (progress, the end), so a sleeping frame loop can look; it must be thread-safe.
  BackgroundLoad(std::string source, LoadOptions options, std::function<void()> wake);
  /// Cancels and waits for the worker (only at exit: the editor keeps cancelled loads in the reaper).
  ~BackgroundLoad();
  BackgroundLoad(const BackgroundLoad&) = delete;
  BackgroundLoad& operator=(const BackgroundLoad&) = delete;

  const std::string& source() const { return m_source; }
  State state() const { return m_state.load(); }
  /// The loader's fraction (0..1) and stage, as last reported.
  float fraction() const { return m_fraction.load(); }
  std::string stage() const;
  /// Asks the worker to stop; the state reads Cancelled from now on.
  void cancel();
  /// The loaded scene once Done (once); the error text once Failed.
  std::unique_ptr<Scene> takeScene();
  std::string error() const;
  /// The worker has returned (its thread can be joined without waiting).
  bool finished() const { return m_finished.load(); }
  double seconds() const { return m_seconds; }  ///< how long loadScene took, once finished
  /// What the file's meshes will need from the shader, once it is parsed (LoadOptions::onParsed), so the
  /// GL thread can build those shaders while the rest loads. True once, with `needs` filled.
  bool takeShadingNeeds(std::vector<ShadingNeeds>& needs);

 private:
  void run(LoadOptions options);

  std::string m_source;
  std::function<void()> m_wake;
  std::atomic<State> m_state{State::Running};
  std::atomic<bool> m_cancel{false}, m_finished{false}, m_parsed{false};
  std::vector<ShadingNeeds> m_needs;  // written before m_parsed is set
  std::atomic<float> m_fraction{0.0f};
  mutable std::mutex m_mutex;  // guards the strings and the scene
  std::string m_stage = "reading", m_error;
  std::unique_ptr<Scene> m_scene;
  double m_seconds = 0.0;
  std::thread m_thread;  // last: started once everything it uses exists
};

/// Cancelled loads whose workers are still running, joined as they finish (and at exit).
class LoadReaper {
 public:
  void add(std::unique_ptr<BackgroundLoad> load);
  /// Joins (destroys) the loads that have finished.
  void reap();
  bool empty() const { return m_loads.empty(); }

 private:
  std::vector<std::unique_ptr<BackgroundLoad>> m_loads;
};

}  // namespace lightlab
