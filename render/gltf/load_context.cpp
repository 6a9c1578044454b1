#include "gltf/load_context.hpp"

#include <algorithm>

namespace lightlab::gltf {
namespace {

// Where each stage starts and ends in the caller's fraction, roughly their shares of a large load's time.
constexpr float kStageStart[] = {0.0f, 0.35f, 0.65f};
constexpr float kStageEnd[] = {0.35f, 0.65f, 1.0f};
constexpr const char* kStageName[] = {"parsing", "validating", "converting"};

// Below this many elements a second thread costs more to start (~0.1 ms) than it saves.
constexpr std::size_t kTwoThreadElements = std::size_t(1) << 16;

}  // namespace

LoadContext::LoadContext(const std::string& path, const LoadOptions& options)
    : m_path(path), m_options(options), m_cancel(options.cancel) {}

void LoadContext::report(LoadStage stage, double done) {
  const auto s = std::size_t(stage);
  const float f = kStageStart[s] + (kStageEnd[s] - kStageStart[s]) * float(std::clamp(done, 0.0, 1.0));
  // Small steps are not worth a call (a 1M-triangle load has hundreds of chunks); stage starts and the
  // end always are.
  const bool due =
      f >= m_reported + 0.005f || (done == 0.0 && f > m_reported) || (f == 1.0f && f > m_reported);
  if (m_options.onProgress && due) {
    m_reported = f;
    m_options.onProgress(f, kStageName[s]);
  }
  poll();
}

bool LoadContext::twoThreads(std::size_t elements) const {
  if (m_options.threads == 1) return false;
  return m_options.threads >= 2 || elements >= kTwoThreadElements;
}

void LoadContext::throwCancelled() const {
  throw LoadCancelled(m_path, "load cancelled");
}

}  // namespace lightlab::gltf
