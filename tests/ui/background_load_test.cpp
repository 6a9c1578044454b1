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
  BackgroundLoad load("builtin:cube", {}, Settings{}, [&] { ++wakes; });
  waitFinished(load);
  ASSERT_EQ(load.state(), State::Done);
  EXPECT_GE(wakes.load(), 1);  // the end wakes a sleeping loop
  std::unique_ptr<Scene> scene = load.takeScene();
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->triangleCount(), 12u);  // the cube's 6 faces x 2
  EXPECT_EQ(scene->source, "builtin:cube");
  EXPECT_FALSE(load.takeScene());  // once
}

// The first draw's streams come with the scene, built for the settings the load was started with: the
// vertex normals of a mesh the loader gave none, as the GL thread would have built them.
TEST(BackgroundLoad, BuildsTheFirstDrawsStreamsForItsSettings) {
  Settings settings;
  settings.normals.mode = NormalMode::Vertex;
  settings.normals.weighting = Weighting::Angle;
  BackgroundLoad load("builtin:sphere:2000", {}, settings, nullptr);
  waitFinished(load);
  ASSERT_EQ(load.state(), State::Done);
  const std::unique_ptr<Scene> scene = load.takeScene();
  const PreparedStreams streams = load.takeStreams();
  ASSERT_EQ(streams.meshes.size(), scene->meshes.size());
  EXPECT_EQ(streams.normals, settings.normals);
  const ShadedMesh expected = buildShadedMesh(scene->meshes[0], settings.normals);
  ASSERT_EQ(streams.meshes[0].vertices.size(), expected.vertices.size());
  for (std::size_t i = 0; i < expected.vertices.size(); i += 97)
    EXPECT_EQ(streams.meshes[0].vertices[i].m_normal, expected.vertices[i].m_normal) << i;
  // The ambient view reads no normal: nothing is built for it.
  settings.view = ViewMode::Ambient;
  BackgroundLoad ambient("builtin:sphere:2000", {}, settings, nullptr);
  waitFinished(ambient);
  EXPECT_TRUE(ambient.takeStreams().meshes.empty());
}

TEST(BackgroundLoad, AFailureKeepsTheLoadersMessage) {
  BackgroundLoad load("/nonexistent/folder/model.glb", {}, Settings{}, nullptr);
  waitFinished(load);
  EXPECT_EQ(load.state(), State::Failed);
  EXPECT_NE(load.error().find("model.glb"), std::string::npos) << load.error();
  EXPECT_FALSE(load.takeScene());
}

TEST(BackgroundLoad, ACancelledLoadNeverDeliversEvenIfItFinishes) {
  // Big enough that the cancel comes first; the loader may or may not notice it (LoadOptions::cancel),
  // either way the result is thrown away.
  BackgroundLoad load("builtin:sphere:2000000", {}, Settings{}, nullptr);
  load.cancel();
  EXPECT_EQ(load.state(), State::Cancelled);  // at once, not when the worker returns
  waitFinished(load);
  EXPECT_EQ(load.state(), State::Cancelled);
  EXPECT_FALSE(load.takeScene());
}

TEST(BackgroundLoad, ACancelAfterTheEndIsTooLate) {
  BackgroundLoad load("builtin:plane", {}, Settings{}, nullptr);
  waitFinished(load);
  load.cancel();
  EXPECT_EQ(load.state(), State::Done);
  EXPECT_TRUE(load.takeScene());
}

TEST(BackgroundLoad, ReportsWhatTheShadersNeedOnceTheFileIsParsed) {
  std::atomic<int> wakes{0};
  BackgroundLoad load(std::string(LIGHTLAB_SOURCE_DIR) + "/tests/fixtures/mirrored_node.gltf", {}, Settings{},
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
  BackgroundLoad load("builtin:cube", {}, Settings{}, nullptr);
  waitFinished(load);
  std::vector<ShadingNeeds> needs;
  EXPECT_FALSE(load.takeShadingNeeds(needs));
}

TEST(LoadReaper, JoinsCancelledLoadsAsTheyFinish) {
  LoadReaper reaper;
  auto load = std::make_unique<BackgroundLoad>("builtin:sphere:200000", LoadOptions{}, Settings{}, nullptr);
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
