#include "background_load.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>

#include "timing.hpp"

namespace lightlab {

namespace {
std::atomic<int> g_detached{0};
constexpr auto kJoinWait = std::chrono::seconds(1);
}  // namespace

struct BackgroundLoad::Shared {
  std::string source;
  std::atomic<State> state{State::Running};
  std::atomic<bool> cancel{false}, finished{false}, parsed{false}, detached{false};
  std::atomic<float> fraction{0.0f};
  std::mutex mutex;  // guards the strings, the scene, the needs and the time
  std::string stage = "reading", error;
  std::unique_ptr<Scene> scene;
  PreparedStreams streams;
  std::vector<ShadingNeeds> needs;
  double seconds = 0.0, streamsSeconds = 0.0;
  std::condition_variable changed;  // with `mutex`: parsed, or finished
  std::mutex wakeMutex;             // guards wake, which the owner clears when it lets the worker go
  std::function<void()> wake;

  void notify() {
    std::lock_guard<std::mutex> lock(wakeMutex);
    if (wake) wake();
  }
};

BackgroundLoad::BackgroundLoad(std::string source, LoadOptions options, Settings settings,
                               std::function<void()> wake)
    : m_source(source), m_shared(std::make_shared<Shared>()) {
  m_shared->source = std::move(source);
  m_shared->wake = std::move(wake);
  m_thread = std::thread([shared = m_shared, options = std::move(options), settings]() mutable {
    run(shared, std::move(options), settings);
  });
}

BackgroundLoad::~BackgroundLoad() {
  cancel();
  const auto deadline = std::chrono::steady_clock::now() + kJoinWait;
  while (!m_shared->finished && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (!m_thread.joinable()) return;
  if (m_shared->finished) {
    m_thread.join();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(m_shared->wakeMutex);
    m_shared->wake = nullptr;  // the window it woke is going away
  }
  ++g_detached;
  m_shared->detached = true;
  m_thread.detach();
}

int BackgroundLoad::detachedWorkers() {
  return g_detached.load();
}

void BackgroundLoad::run(const std::shared_ptr<Shared>& shared, LoadOptions options,
                         const Settings& settings) {
  Shared& s = *shared;
  const auto start = std::chrono::steady_clock::now();
  options.cancel = &s.cancel;
  // Progress wakes the UI only when the bar would move a visible step, not on every report.
  float lastWoken = -1.0f;
  options.onProgress = [&s, &lastWoken](float fraction, const char* stage) {
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      s.stage = stage ? stage : "";
    }
    s.fraction = std::clamp(fraction, 0.0f, 1.0f);
    if (fraction - lastWoken >= 0.01f) {
      lastWoken = fraction;
      s.notify();
    }
  };
  options.onParsed = [&s](const std::vector<ShadingNeeds>& needs) {
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      s.needs = needs;
      s.parsed = true;
    }
    s.changed.notify_all();
    s.notify();
  };
  State result = State::Done;
  try {
    auto scene = std::make_unique<Scene>(loadScene(s.source, options));
    // What the GL thread's first draw would compute there, computed here (the bar shows it as a stage).
    options.onProgress(1.0f, "computing normals");
    PreparedStreams streams;
    const auto streamsStart = std::chrono::steady_clock::now();
    if (!s.cancel) streams = prepareStreams(*scene, settings);
    std::lock_guard<std::mutex> lock(s.mutex);
    s.streamsSeconds = secondsSince(streamsStart);
    s.scene = std::move(scene);
    s.streams = std::move(streams);
  } catch (const LoadCancelled&) {
    result = State::Cancelled;
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.error = e.what();
    result = State::Failed;
  }
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.seconds = secondsSince(start);
  }
  // A cancel that came too late for the loader to notice still wins.
  State running = State::Running;
  s.state.compare_exchange_strong(running, result);
  s.notify();
  if (s.detached) --g_detached;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.finished = true;  // the owner may join or drop its share from here on
  }
  s.changed.notify_all();
}

bool BackgroundLoad::waitForShadingNeeds(std::vector<ShadingNeeds>& needs) {
  {
    std::unique_lock<std::mutex> lock(m_shared->mutex);
    m_shared->changed.wait(lock, [this] { return m_shared->parsed.load() || m_shared->finished.load(); });
  }
  return takeShadingNeeds(needs);
}

BackgroundLoad::State BackgroundLoad::wait() {
  std::unique_lock<std::mutex> lock(m_shared->mutex);
  m_shared->changed.wait(lock, [this] { return m_shared->finished.load(); });
  return m_shared->state.load();
}

BackgroundLoad::State BackgroundLoad::state() const {
  return m_shared->state.load();
}

float BackgroundLoad::fraction() const {
  return m_shared->fraction.load();
}

bool BackgroundLoad::finished() const {
  return m_shared->finished.load();
}

std::string BackgroundLoad::stage() const {
  std::lock_guard<std::mutex> lock(m_shared->mutex);
  return m_shared->stage;
}

void BackgroundLoad::cancel() {
  m_shared->cancel = true;
  State running = State::Running;
  m_shared->state.compare_exchange_strong(running, State::Cancelled);
}

std::unique_ptr<Scene> BackgroundLoad::takeScene() {
  if (m_shared->state.load() != State::Done) return nullptr;
  std::lock_guard<std::mutex> lock(m_shared->mutex);
  return std::move(m_shared->scene);
}

PreparedStreams BackgroundLoad::takeStreams() {
  std::lock_guard<std::mutex> lock(m_shared->mutex);
  return std::move(m_shared->streams);
}

std::string BackgroundLoad::error() const {
  std::lock_guard<std::mutex> lock(m_shared->mutex);
  return m_shared->error;
}

double BackgroundLoad::seconds() const {
  std::lock_guard<std::mutex> lock(m_shared->mutex);
  return m_shared->seconds;
}

double BackgroundLoad::streamsSeconds() const {
  std::lock_guard<std::mutex> lock(m_shared->mutex);
  return m_shared->streamsSeconds;
}

bool BackgroundLoad::takeShadingNeeds(std::vector<ShadingNeeds>& needs) {
  if (!m_shared->parsed.exchange(false)) return false;
  std::lock_guard<std::mutex> lock(m_shared->mutex);
  needs = std::move(m_shared->needs);
  return true;
}

void LoadReaper::add(std::unique_ptr<BackgroundLoad> load) {
  if (load) m_loads.push_back(std::move(load));
  reap();
}

void LoadReaper::reap() {
  m_loads.erase(std::remove_if(m_loads.begin(), m_loads.end(),
                               [](const std::unique_ptr<BackgroundLoad>& l) { return l->finished(); }),
                m_loads.end());
}

}  // namespace lightlab
