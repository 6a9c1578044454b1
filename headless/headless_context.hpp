#pragma once
// A current OpenGL core-profile context without a window, on OSMesa (llvmpipe).
#include <memory>
#include <vector>

namespace lightlab {

/// Creates an OSMesa core context (3.3 or later) and makes it current; rendering goes to FBOs.
/// Throws Error if OSMesa cannot give a core context.
class HeadlessContext {
 public:
  HeadlessContext();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab
