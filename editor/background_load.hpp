#pragma once
// A model load on a worker thread (read, parse, validate, convert: loadScene, then the first draw's
// vertex streams: prepareStreams), polled by the editor's frame or waited for by lightlab-render, which
// upload the result on the GL thread. Cancelling never blocks the UI: the worker is told to stop
// (LoadOptions::cancel) and its result, whenever it comes, is thrown away.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "prepared_streams.hpp"
#include "scene.hpp"
#include "scene_source.hpp"

namespace lightlab {

/// One load in flight, or finished and not yet taken.
class BackgroundLoad {
 public:
  enum class State { Running, Done, Failed, Cancelled };

  /// Starts loading `source` on a new thread, and building its streams for a draw with `settings`.
  /// `wake` is called from that thread when there is news (progress, the end), so a sleeping frame
  /// loop can look; it must be thread-safe.
  BackgroundLoad(std::string source, LoadOptions options, Settings settings, std::function<void()> wake);
  /// Cancels; joins the worker if it ends within a second, else lets it go (it then wakes no one, and
  /// detachedWorkers() counts it until it returns), so quitting never waits on a long parse.
  ~BackgroundLoad();
  BackgroundLoad(const BackgroundLoad&) = delete;
  BackgroundLoad& operator=(const BackgroundLoad&) = delete;

  const std::string& source() const { return m_source; }
  State state() const;
  /// The loader's fraction (0..1) and stage, as last reported.
  float fraction() const;
  std::string stage() const;
  /// Asks the worker to stop; the state reads Cancelled from now on.
  void cancel();
  /// The loaded scene once Done (once); the error text once Failed.
  std::unique_ptr<Scene> takeScene();
  /// The streams built for the scene (once, after takeScene).
  PreparedStreams takeStreams();
  std::string error() const;
  /// The worker has returned (its thread can be joined without waiting).
  bool finished() const;
  double seconds() const;         ///< how long the load and the streams took, once finished
  double streamsSeconds() const;  ///< the streams' share of it
  /// Blocks until the file is parsed or the load ends: takeShadingNeeds then (false when it ended
  /// before the file was parsed, `needs` left as it was).
  bool waitForShadingNeeds(std::vector<ShadingNeeds>& needs);
  /// Blocks until the worker has returned; its final state.
  State wait();
  /// What the file's meshes will need from the shader, once it is parsed (LoadOptions::onParsed), so the
  /// GL thread can build those shaders while the rest loads. True once, with `needs` filled.
  bool takeShadingNeeds(std::vector<ShadingNeeds>& needs);
  /// Workers let go by a destructor that are still running: the process must then end with _Exit,
  /// not by running static destructors under them.
  static int detachedWorkers();

 private:
  struct Shared;  // what the worker and the owner share; the worker keeps it alive
  static void run(const std::shared_ptr<Shared>& shared, LoadOptions options, const Settings& settings);

  std::string m_source;
  std::shared_ptr<Shared> m_shared;
  std::thread m_thread;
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
