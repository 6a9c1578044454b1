// The editor's background load (app/background_load.*): results, failures and cancelling, as the frame
// loop sees them by polling.
#include "background_load.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace lightlab {
namespace {

using State = BackgroundLoad::State;

// Polls as the frame loop does, until the worker has returned.
void waitFinished(const BackgroundLoad& load) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!load.finished() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(load.finished());
}

TEST(BackgroundLoad, DeliversTheSceneOnceAndWakesTheLoop) {
  std::atomic<int> wakes{0};
  BackgroundLoad load("builtin:cube", {}, [&] { ++wakes; });
  waitFinished(load);
  ASSERT_EQ(load.state(), State::Done);
  EXPECT_GE(wakes.load(), 1);  // the end wakes a sleeping loop
  std::unique_ptr<Scene> scene = load.takeScene();
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->triangleCount(), 12u);  // the cube's 6 faces x 2
  EXPECT_EQ(scene->source, "builtin:cube");
  EXPECT_FALSE(load.takeScene());  // once
}

TEST(BackgroundLoad, AFailureKeepsTheLoadersMessage) {
  BackgroundLoad load("/nonexistent/folder/model.glb", {}, nullptr);
  waitFinished(load);
  EXPECT_EQ(load.state(), State::Failed);
  EXPECT_NE(load.error().find("model.glb"), std::string::npos) << load.error();
  EXPECT_FALSE(load.takeScene());
}

TEST(BackgroundLoad, ACancelledLoadNeverDeliversEvenIfItFinishes) {
  // Big enough that the cancel comes first; the loader may or may not notice it (LoadOptions::cancel),
  // either way the result is thrown away.
  BackgroundLoad load("builtin:sphere:2000000", {}, nullptr);
  load.cancel();
  EXPECT_EQ(load.state(), State::Cancelled);  // at once, not when the worker returns
  waitFinished(load);
  EXPECT_EQ(load.state(), State::Cancelled);
  EXPECT_FALSE(load.takeScene());
}

TEST(BackgroundLoad, ACancelAfterTheEndIsTooLate) {
  BackgroundLoad load("builtin:plane", {}, nullptr);
  waitFinished(load);
  load.cancel();
  EXPECT_EQ(load.state(), State::Done);
  EXPECT_TRUE(load.takeScene());
}

TEST(BackgroundLoad, ReportsWhatTheShadersNeedOnceTheFileIsParsed) {
  std::atomic<int> wakes{0};
  BackgroundLoad load(std::string(LIGHTLAB_SOURCE_DIR) + "/tests/fixtures/mirrored_node.gltf", {},
                      [&] { ++wakes; });
  waitFinished(load);
  ASSERT_EQ(load.state(), State::Done) << load.error();
  std::vector<ShadingNeeds> needs;
  ASSERT_TRUE(load.takeShadingNeeds(needs));
  EXPECT_FALSE(needs.empty());
  EXPECT_FALSE(load.takeShadingNeeds(needs));  // once
  EXPECT_GE(wakes.load(), 2);                  // parsed, then done
}

TEST(BackgroundLoad, BuiltinsReportNoShaderNeeds) {
  BackgroundLoad load("builtin:cube", {}, nullptr);
  waitFinished(load);
  std::vector<ShadingNeeds> needs;
  EXPECT_FALSE(load.takeShadingNeeds(needs));
}

TEST(LoadReaper, JoinsCancelledLoadsAsTheyFinish) {
  LoadReaper reaper;
  auto load = std::make_unique<BackgroundLoad>("builtin:sphere:200000", LoadOptions{}, nullptr);
  load->cancel();
  reaper.add(std::move(load));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!reaper.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    reaper.reap();
  }
  EXPECT_TRUE(reaper.empty());
}

}  // namespace
}  // namespace lightlab
