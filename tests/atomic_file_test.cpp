// Files LightLab writes are replaced whole or not at all: a failed write, a reader in the middle or a
// target that is not a file never destroys what was there.
#include "atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "error.hpp"
#include "png_io.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test, so leftover temporary files can be counted.
fs::path freshDir(const std::string& name) {
  const fs::path dir = test::outputPath("atomic_file", name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entryCount(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// Incompressible pixels, so the PNG is about as large as its pixels.
std::vector<std::uint8_t> noise(int w, int h) {
  std::vector<std::uint8_t> px(std::size_t(w) * std::size_t(h) * 4);
  std::uint32_t state = 99;
  for (auto& b : px) {
    state = state * 1664525u + 1013904223u;
    b = std::uint8_t(state >> 24);
  }
  return px;
}

TEST(AtomicFile, ReplacesTheContentAndLeavesNoTemporaryFile) {
  const fs::path dir = freshDir("replace");
  const fs::path target = dir / "a.json";
  writeFileAtomically(target.string(), "old");
  writeFileAtomically(target.string(), "new content");
  EXPECT_EQ(readAll(target), "new content");
  EXPECT_EQ(entryCount(dir), 1u);
}

TEST(AtomicFile, KeepsThePermissionsOfTheFileItReplaces) {
  const fs::path dir = freshDir("mode");
  const fs::path target = dir / "a.png";
  writeFileAtomically(target.string(), "x");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  writeFileAtomically(target.string(), "y");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::mask,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(AtomicFile, WithoutCommitTheTargetStaysAsItWas) {
  const fs::path dir = freshDir("abandon");
  const fs::path target = dir / "a.txt";
  writeFileAtomically(target.string(), "kept");
  {
    AtomicFile out(target.string());
    std::fputs("half of a new file", out.file());
  }  // an exception between the writes and the commit lands here
  EXPECT_EQ(readAll(target), "kept");
  EXPECT_EQ(entryCount(dir), 1u);
}

TEST(AtomicFile, ADirectoryTargetIsRefusedAndNotRemoved) {
  const fs::path dir = freshDir("directory");
  const fs::path target = dir / "shot.png";
  fs::create_directory(target);
  try {
    writePng(target.string(), 2, 2, noise(2, 2), "", 1);
    FAIL() << "writing over a directory succeeded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string() + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(entryCount(dir), 1u);
}

TEST(AtomicFile, AFifoIsRefusedBeforeAnythingOpensIt) {
  const fs::path dir = freshDir("fifo");
  const fs::path fifo = dir / "pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO for writing would block until a reader comes: the check must not open it.
  EXPECT_THROW(checkOutputPath(fifo.string()), Error);
  EXPECT_THROW(writeFileAtomically(fifo.string(), "x"), Error);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(AtomicFile, AMissingFolderIsNamed) {
  const fs::path dir = freshDir("missing");
  try {
    checkOutputPath((dir / "no" / "such" / "a.png").string());
    FAIL() << "a path in a missing folder was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, WritesThroughASymbolicLinkAndKeepsTheLink) {
  const fs::path dir = freshDir("symlink");
  const fs::path real = dir / "real.json";
  const fs::path link = dir / "link.json";
  writeFileAtomically(real.string(), "one");
  fs::create_symlink("real.json", link);
  writeFileAtomically(link.string(), "two");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(readAll(real), "two");
}

// A write that fails half way (here the file-size limit; a full disk behaves the same) leaves the
// previous PNG whole and removes only the temporary file.
TEST(AtomicFile, AFailedWriteKeepsThePreviousPng) {
  const fs::path dir = freshDir("failed_write");
  const fs::path target = dir / "shot.png";
  writePng(target.string(), 8, 8, noise(8, 8), "{}", 1);
  const std::string before = readAll(target);

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // the write then fails with EFBIG instead of killing the process
    rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      writePng(target.string(), 512, 512, noise(512, 512), "{}", 0);
    } catch (const Error&) {
      ::_exit(0);  // the expected failure
    }
    ::_exit(1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "a 1 MB PNG was written under a 64 KB file-size limit";
  EXPECT_EQ(readAll(target), before);
  EXPECT_EQ(entryCount(dir), 1u);
}

// A reader polling the file while it is rewritten always finds a whole PNG.
TEST(AtomicFile, AReaderNeverSeesAPartialPng) {
  const fs::path dir = freshDir("reader");
  const std::string target = (dir / "shot.png").string();
  const std::vector<std::uint8_t> px = noise(256, 256);
  writePng(target, 256, 256, px, "{}", 1);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 0; i < 30; ++i) writePng(target, 256, 256, px, "{}", 1);
    done = true;
  });
  int reads = 0, failures = 0;
  while (!done || reads < 10) {
    try {
      const PngImage img = readPng(target);
      if (img.rgba != px) ++failures;
    } catch (const Error&) {
      ++failures;
    }
    ++reads;
  }
  writer.join();
  EXPECT_EQ(failures, 0) << "of " << reads << " reads";
}

}  // namespace
}  // namespace lightlab
