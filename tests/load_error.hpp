#pragma once
// The loader tests' one way to ask for a load's error: the message of the Error it throws, checked to be
// the same on one thread and on two.
#include <gtest/gtest.h>

#include <string>

#include "error.hpp"
#include "scene_source.hpp"

namespace lightlab::test {

/// The error loading `path` with `options` on `threads` threads reports, or "" if the load succeeded.
inline std::string loadErrorWith(const std::string& path, LoadOptions options, unsigned threads) {
  options.threads = threads;
  try {
    loadScene(path, options);
  } catch (const Error& e) {
    return e.what();
  }
  return std::string();
}

/// Loads and returns the error message, or "" if the load succeeded: the loader's two-thread split must
/// not change which error is reported.
inline std::string loadError(const std::string& path, const LoadOptions& options = {}) {
  const std::string serial = loadErrorWith(path, options, 1);
  EXPECT_EQ(loadErrorWith(path, options, 2), serial) << path;
  return serial;
}

}  // namespace lightlab::test
