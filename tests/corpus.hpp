#pragma once
// Where the shared glTF corpus is, and how a test that needs it skips (naming the folder) when it is not.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace lightlab::test {

/// The corpus root, from the LIGHTLAB_CORPUS_DIR cache variable.
inline const std::string kCorpusDir = LIGHTLAB_CORPUS_DIR;

/// The one parameter a corpus-driven suite gets where the corpus is missing: a case that skips, so that
/// discovery neither crashes on the missing folder nor silently registers no case at all.
inline const std::string kCorpusMissing = "corpus_missing";

/// The first corpus folder the tests read that does not exist, or "" when they all do.
inline std::string missingCorpusFolder() {
  for (const char* sub : {"valid", "invalid", "real"}) {
    const std::filesystem::path dir = std::filesystem::path(kCorpusDir) / sub;
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return dir.string();
  }
  return std::string();
}

inline bool corpusPresent() {
  return missingCorpusFolder().empty();
}

/// Parameterised tests over corpus files: each case skips where the corpus is missing.
template <typename T>
class CorpusTestWithParam : public testing::TestWithParam<T> {
 protected:
  void SetUp() override {
    const std::string missing = missingCorpusFolder();
    if (!missing.empty())
      GTEST_SKIP() << "corpus folder " << missing << " not found (set LIGHTLAB_CORPUS_DIR)";
  }
};

}  // namespace lightlab::test

/// The first statement of a test that reads the corpus: skips it, naming the missing folder.
#define LIGHTLAB_REQUIRE_CORPUS()                                                   \
  if (const std::string lightlab_missing = ::lightlab::test::missingCorpusFolder(); \
      !lightlab_missing.empty())                                                    \
  GTEST_SKIP() << "corpus folder " << lightlab_missing << " not found (set LIGHTLAB_CORPUS_DIR)"
