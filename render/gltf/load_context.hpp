#pragma once
// Internal to the render library: what every step of a glTF load shares: its progress and cancel hooks
// (LoadOptions::onProgress, ::cancel) and how many threads it may use.
#include <atomic>
#include <cstddef>
#include <string>

#include "internal.hpp"
#include "scene_source.hpp"

namespace lightlab::gltf {

/// The load's stages, in order; each owns a share of the one 0..1 fraction the caller sees.
enum class LoadStage { Parsing, Validating, Converting };

/// The progress, cancel and thread settings of one load. report() is for the loading thread only;
/// poll() may be called from any thread.
class LoadContext {
 public:
  LoadContext(const std::string& path, const LoadOptions& options);

  /// Throws LoadCancelled once the caller's flag reads true.
  void poll() const {
    if (m_cancel != nullptr && m_cancel->load(std::memory_order_relaxed)) throwCancelled();
  }
  /// `done` (0..1) of `stage` is finished: tells the caller (never a smaller fraction than before),
  /// then polls, so a flag set from the callback stops the load right there.
  void report(LoadStage stage, double done);
  /// Whether this load splits its large steps across two threads, given their size in elements.
  bool twoThreads(std::size_t elements) const;
  const std::string& path() const { return m_path; }

 private:
  [[noreturn]] void throwCancelled() const;

  const std::string& m_path;
  const LoadOptions& m_options;
  const std::atomic<bool>* m_cancel;
  float m_reported = -1.0f;  // the last fraction the caller saw
};

}  // namespace lightlab::gltf
