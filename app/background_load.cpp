#include "background_load.hpp"

#include <algorithm>
#include <chrono>

namespace lightlab {

BackgroundLoad::BackgroundLoad(std::string source, LoadOptions options, std::function<void()> wake)
    : m_source(std::move(source)), m_wake(std::move(wake)) {
  m_thread = std::thread([this, options = std::move(options)]() mutable { run(std::move(options)); });
}

BackgroundLoad::~BackgroundLoad() {
  m_cancel = true;
  if (m_thread.joinable()) m_thread.join();
}

void BackgroundLoad::run(LoadOptions options) {
  const auto start = std::chrono::steady_clock::now();
  options.cancel = &m_cancel;
  // Progress wakes the UI only when the bar would move a visible step, not on every report.
  float lastWoken = -1.0f;
  options.onProgress = [this, &lastWoken](float fraction, const char* stage) {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_stage = stage ? stage : "";
    }
    m_fraction = std::clamp(fraction, 0.0f, 1.0f);
    if (fraction - lastWoken >= 0.01f) {
      lastWoken = fraction;
      if (m_wake) m_wake();
    }
  };
  options.onParsed = [this](const std::vector<ShadingNeeds>& needs) {
    m_needs = needs;
    m_parsed = true;
    if (m_wake) m_wake();
  };
  State result = State::Done;
  try {
    auto scene = std::make_unique<Scene>(loadScene(m_source, options));
    std::lock_guard<std::mutex> lock(m_mutex);
    m_scene = std::move(scene);
  } catch (const LoadCancelled&) {
    result = State::Cancelled;
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_error = e.what();
    result = State::Failed;
  }
  m_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A cancel that came too late for the loader to notice still wins.
  State running = State::Running;
  m_state.compare_exchange_strong(running, result);
  m_finished = true;
  if (m_wake) m_wake();
}

std::string BackgroundLoad::stage() const {
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_stage;
}

void BackgroundLoad::cancel() {
  m_cancel = true;
  State running = State::Running;
  m_state.compare_exchange_strong(running, State::Cancelled);
}

std::unique_ptr<Scene> BackgroundLoad::takeScene() {
  if (m_state.load() != State::Done) return nullptr;
  if (m_thread.joinable()) m_thread.join();  // Done is set last: the worker is returning
  std::lock_guard<std::mutex> lock(m_mutex);
  return std::move(m_scene);
}

bool BackgroundLoad::takeShadingNeeds(std::vector<ShadingNeeds>& needs) {
  if (!m_parsed.exchange(false)) return false;
  needs = std::move(m_needs);
  return true;
}

std::string BackgroundLoad::error() const {
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_error;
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
