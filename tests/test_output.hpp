#pragma once
// Where tests write what they make (renders, diffs, files to read back): the build's test output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace lightlab::test {

/// LIGHTLAB_TEST_OUTPUT_DIR/<group>/<name>, the folder created if needed.
inline std::string outputPath(const std::string& group, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(LIGHTLAB_TEST_OUTPUT_DIR) / group;
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

/// A fresh, empty LIGHTLAB_TEST_OUTPUT_DIR/<group>/<Suite.Test> for the running test.
inline std::filesystem::path scratchDir(const std::string& group) {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(LIGHTLAB_TEST_OUTPUT_DIR) / group /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void writeBytes(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

inline std::vector<unsigned char> readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace lightlab::test
