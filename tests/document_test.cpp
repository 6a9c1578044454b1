// The editor's document without a window: the scene's generation, the one camera, what it draws and
// saves, where a setup goes, undo, and a background load adopted through poll().
#include "document.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

struct Said {
  std::vector<std::string> notes, errors;
};

DocumentHost hostFor(Said& said) {
  return {
      [&said](const std::string& text, bool error) { (error ? said.errors : said.notes).push_back(text); },
      [] {}};
}

TEST(Document, EachAdoptedSceneHasANewGeneration) {
  Said said;
  Document doc(hostFor(said), "");
  EXPECT_EQ(doc.generation(), 0u);
  EXPECT_EQ(doc.scene(), nullptr);
  ASSERT_TRUE(doc.openNow("builtin:cube"));
  EXPECT_EQ(doc.generation(), 1u);
  // The same source again is another scene: a cache keyed on it must not take it for the first.
  ASSERT_TRUE(doc.openNow("builtin:cube"));
  EXPECT_EQ(doc.generation(), 2u);
  // A failed open keeps the scene and its number.
  EXPECT_FALSE(doc.openNow("builtin:no-such-model"));
  EXPECT_EQ(doc.generation(), 2u);
  ASSERT_NE(doc.scene(), nullptr);
  EXPECT_EQ(doc.scene()->source, "builtin:cube");
  ASSERT_EQ(said.errors.size(), 1u);
}

TEST(Document, TheOrbitIsTheOnlyCamera) {
  Said said;
  Document doc(hostFor(said), "");
  ASSERT_TRUE(doc.openNow("builtin:sphere:200"));
  doc.camera().yawDeg = 30.0f;
  doc.camera().pitchDeg = -10.0f;
  // Whatever the edited settings hold in their camera field is not a second camera.
  doc.settings().camera.automatic = false;
  doc.settings().camera.eye = glm::vec3(100.0f, 0.0f, 0.0f);
  const CameraSettings orbit = doc.camera().toSettings();
  EXPECT_TRUE(doc.current().camera == orbit);
  EXPECT_TRUE(doc.toDraw().camera == orbit);
  EXPECT_FALSE(orbit.automatic);
  EXPECT_NEAR(glm::length(orbit.eye - orbit.target), doc.camera().distance, 1e-4f);
}

TEST(Document, DrawsOpaqueAndRecordsTheBackgroundAsSet) {
  Said said;
  Document doc(hostFor(said), "");
  doc.settings().output.background = glm::vec4(0.2f, 0.3f, 0.4f, 0.0f);
  EXPECT_EQ(doc.current().output.background.a, 0.0f);
  EXPECT_EQ(doc.toDraw().output.background.a, 1.0f);
  EXPECT_EQ(doc.toDraw().output.background.r, 0.2f);
}

TEST(Document, ASavedSetupHoldsTheOrbitAndBecomesTheTarget) {
  Said said;
  Document doc(hostFor(said), "");
  ASSERT_TRUE(doc.openNow("builtin:torus"));
  doc.camera().yawDeg = 45.0f;
  doc.settings().light.ambientIntensity = 0.375f;
  const std::string path = test::outputPath("document", "setup.json");
  ASSERT_TRUE(doc.saveSetup(path));
  EXPECT_EQ(doc.setupPath(), path);
  const Settings saved = loadSettingsFile(path);
  EXPECT_FALSE(saved.camera.automatic);
  const glm::vec3 eye = doc.camera().eye();
  EXPECT_NEAR(saved.camera.eye.x, eye.x, 1e-4f);
  EXPECT_NEAR(saved.camera.eye.z, eye.z, 1e-4f);
  EXPECT_EQ(saved.light.ambientIntensity, 0.375f);

  // Another document reads it back: the camera is the saved one, the epoch says the settings changed.
  Document other(hostFor(said), "");
  ASSERT_TRUE(other.openNow("builtin:torus"));
  const std::uint64_t epoch = other.settingsEpoch();
  ASSERT_TRUE(other.loadSetup(path, Document::SetupUse::Drop));
  EXPECT_GT(other.settingsEpoch(), epoch);
  EXPECT_EQ(other.setupPath(), "");  // dropped: applied, but Ctrl+S still asks where
  EXPECT_NEAR(other.camera().yawDeg, 45.0f, 1e-3f);
  EXPECT_EQ(other.settings().light.ambientIntensity, 0.375f);
  ASSERT_TRUE(other.loadSetup(path, Document::SetupUse::Dialog));
  EXPECT_EQ(other.setupPath(), path);
}

// A start-up setup that names no camera leaves the first model framed, as if there were no setup; one that
// names a camera keeps it over the model.
TEST(Document, AStartupSetupFramesTheFirstSceneUnlessItNamesACamera) {
  Said said;
  Document plain(hostFor(said), "");
  plain.setAspect(1.5f);
  ASSERT_TRUE(plain.openNow("builtin:torus"));
  const std::string lightOnly = test::outputPath("document", "light_only.json");
  std::ofstream(lightOnly) << R"({"light": {"direction": [-1, 0, 0]}})";
  Document started(hostFor(said), "");
  started.setAspect(1.5f);
  ASSERT_TRUE(started.loadSetup(lightOnly, Document::SetupUse::Startup));
  ASSERT_TRUE(started.openNow("builtin:torus"));
  EXPECT_TRUE(started.current().camera == plain.current().camera);
  EXPECT_EQ(started.settings().light.direction, glm::vec3(-1.0f, 0.0f, 0.0f));  // the setup's light stays

  const std::string withCamera = test::outputPath("document", "with_camera.json");
  std::ofstream(withCamera) << R"({"camera": {"automatic": false, "eye": [0, 0, 9], "target": [0, 0, 0]}})";
  Document kept(hostFor(said), "");
  kept.setAspect(1.5f);
  ASSERT_TRUE(kept.loadSetup(withCamera, Document::SetupUse::Startup));
  ASSERT_TRUE(kept.openNow("builtin:torus"));
  EXPECT_NEAR(kept.current().camera.eye.z, 9.0f, 1e-4f);
}

TEST(Document, UndoStepsBackOverEditsButNotTheCamera) {
  Said said;
  Document doc(hostFor(said), "");
  ASSERT_TRUE(doc.openNow("builtin:cube"));
  bool following = false;
  doc.resetHistory(following);
  const float before = doc.settings().light.diffuseIntensity;
  doc.settings().light.diffuseIntensity = 0.25f;
  doc.commitEdit(following);
  doc.camera().yawDeg = 60.0f;
  ASSERT_TRUE(doc.canUndo());
  doc.undo(following);
  EXPECT_EQ(doc.settings().light.diffuseIntensity, before);
  EXPECT_EQ(doc.camera().yawDeg, 60.0f);
  doc.redo(following);
  EXPECT_EQ(doc.settings().light.diffuseIntensity, 0.25f);
}

TEST(Document, ABackgroundLoadIsAdoptedByPoll) {
  Said said;
  Document doc(hostFor(said), "");
  ASSERT_TRUE(doc.open("builtin:sphere:2000"));
  LoadNews news;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!news.adopted && !news.ended && std::chrono::steady_clock::now() < deadline) {
    news = doc.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(news.adopted);
  EXPECT_EQ(doc.generation(), 1u);
  ASSERT_NE(doc.scene(), nullptr);
  EXPECT_EQ(doc.scene()->source, "builtin:sphere:2000");
  EXPECT_EQ(doc.loading(), nullptr);
  ASSERT_FALSE(said.notes.empty());
  EXPECT_EQ(said.notes.back().rfind("Opened builtin:sphere:2000", 0), 0u) << said.notes.back();
}

}  // namespace
}  // namespace lightlab
