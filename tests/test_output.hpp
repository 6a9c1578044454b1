#pragma once
// Where tests write what they make (renders, diffs, files to read back): the build's test output folder.
#include <filesystem>
#include <string>

namespace lightlab::test {

/// LIGHTLAB_TEST_OUTPUT_DIR/<group>/<name>, the folder created if needed.
inline std::string outputPath(const std::string& group, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(LIGHTLAB_TEST_OUTPUT_DIR) / group;
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace lightlab::test
