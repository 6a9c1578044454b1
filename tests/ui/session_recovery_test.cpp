// The editor's crash recovery: a setup autosaved by a session that died is offered back once; a session
// that exits normally, or one still running, leaves nothing to restore.
#include "session_recovery.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace lightlab {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lightlab_recovery_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs a session in a child process that autosaves `json` and then ends as given: abruptly (as a crash
// or kill -9 would, skipping every destructor) or normally.
void childSession(const fs::path& dir, const std::string& json, bool crash) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    {
      SessionRecovery session(dir);
      session.autosave(json);
      if (crash) ::_exit(0);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
}

TEST(SessionRecovery, ASessionThatDiedIsOfferedBackWithItsLastSetup) {
  const fs::path dir = freshDir("crash");
  childSession(dir, R"({"light":{"ambientIntensity":0.3}})", true);
  SessionRecovery next(dir);
  ASSERT_TRUE(next.recoverable().has_value());
  EXPECT_EQ(*next.recoverable(), R"({"light":{"ambientIntensity":0.3}})");
  next.discardRecoverable();
  EXPECT_FALSE(next.recoverable().has_value());
  SessionRecovery afterDiscard(dir);
  EXPECT_FALSE(afterDiscard.recoverable().has_value()) << "a declined restore is offered again";
}

TEST(SessionRecovery, ANormalExitLeavesNothingToRestore) {
  const fs::path dir = freshDir("clean");
  childSession(dir, R"({"light":{}})", false);
  SessionRecovery next(dir);
  EXPECT_FALSE(next.recoverable().has_value());
  // Only the new session's own marker is left: the finished one removed its marker and autosave.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(SessionRecovery, ARunningSessionIsNotTakenForACrash) {
  const fs::path dir = freshDir("running");
  SessionRecovery first(dir);
  first.autosave("{}");
  SessionRecovery second(dir);  // a second editor beside the first one
  EXPECT_FALSE(second.recoverable().has_value());
}

TEST(SessionRecovery, TheNewestOfSeveralCrashesWins) {
  const fs::path dir = freshDir("several");
  childSession(dir, "\"older\"", true);
  const auto past = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") fs::last_write_time(e.path(), past);
  childSession(dir, "\"newer\"", true);
  SessionRecovery next(dir);
  ASSERT_TRUE(next.recoverable().has_value());
  EXPECT_EQ(*next.recoverable(), "\"newer\"");
}

TEST(SessionRecovery, EachAutosaveReplacesThePreviousWhole) {
  const fs::path dir = freshDir("replace");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    SessionRecovery session(dir);
    session.autosave(std::string(100000, 'a'));
    session.autosave("short");
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  SessionRecovery next(dir);
  ASSERT_TRUE(next.recoverable().has_value());
  EXPECT_EQ(*next.recoverable(), "short");
}

TEST(SessionRecovery, ProcessAliveTellsLiveFromGone) {
  EXPECT_TRUE(processAlive(long(::getpid())));
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  EXPECT_FALSE(processAlive(long(pid)));
  EXPECT_FALSE(processAlive(0));
}

}  // namespace
}  // namespace lightlab
