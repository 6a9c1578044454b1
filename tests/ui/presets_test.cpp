// Lesson presets: every embedded one parses and validates with the model and split view it promises;
// malformed presets are refused naming the preset.
#include "presets.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "error.hpp"

namespace lightlab {
namespace {

TEST(Presets, EveryEmbeddedPresetParsesAndValidates) {
  const std::vector<Preset>& all = lessonPresets();
  ASSERT_EQ(all.size(), 7u);
  for (const Preset& p : all) {
    EXPECT_FALSE(p.name.empty()) << p.id;
    EXPECT_FALSE(p.explanation.empty()) << p.id;
    EXPECT_EQ(p.explanation.find('\n'), std::string::npos) << "one line: " << p.id;
    EXPECT_NO_THROW(validateSettings(p.settings, p.id));
    EXPECT_TRUE(p.settings.camera.automatic) << "a preset frames its model: " << p.id;
  }
  EXPECT_EQ(all.front().id, "seed_demo");
  EXPECT_TRUE(all.front().settings == Settings{}) << "the seed's demo is the defaults";
  EXPECT_EQ(all.front().model, "builtin:pyramid");
}

TEST(Presets, TheLessonsSayWhatTheyShow) {
  auto find = [](const std::string& id) -> const Preset& {
    for (const Preset& p : lessonPresets())
      if (p.id == id) return p;
    throw std::runtime_error("no preset " + id);
  };
  EXPECT_EQ(find("ambient_only").settings.light.diffuseIntensity, 0.0f);
  EXPECT_GT(find("ambient_only").settings.light.ambientIntensity, 0.0f);
  EXPECT_EQ(find("diffuse_only").settings.light.ambientIntensity, 0.0f);
  // Grazing: the light comes from 80 degrees off the default camera's axis (+Z), so its travel direction's
  // Z component is at most cos 80 = 0.174 in size.
  EXPECT_LT(std::fabs(find("grazing_light").settings.light.direction.z), 0.18f);
  const Preset& nm = find("normal_matrix");
  EXPECT_EQ(nm.model, "asset:squashed_sphere.gltf");
  EXPECT_EQ(nm.splitDifference, SplitDifference::NormalMatrix);
  EXPECT_EQ(nm.splitMode, SplitMode::SideBySide);
  EXPECT_EQ(find("gouraud_vs_phong").splitDifference, SplitDifference::VertexFragment);
  EXPECT_EQ(find("face_vs_vertex").splitDifference, SplitDifference::FaceVertex);
  EXPECT_EQ(find("face_vs_vertex").model, "builtin:pyramid");
}

TEST(Presets, MalformedPresetsAreRefusedNamingThem) {
  const char* bad[] = {
      "not json",
      "[]",
      R"({"explanation": "x", "model": "builtin:cube", "settings": {}})",
      R"({"name": "n", "explanation": "x", "model": "/etc/passwd", "settings": {}})",
      R"({"name": "n", "explanation": "x", "model": "builtin:cube"})",
      R"({"name": "n", "explanation": "x", "model": "builtin:cube", "settings": {"light": {"direction": [0, 0, 0]}}})",
      R"({"name": "n", "explanation": "x", "model": "builtin:cube", "settings": {"shading": "phong"}})",
      R"({"name": "n", "explanation": "x", "model": "builtin:cube", "settings": {}, "split": {"mode": "diagonal", "difference": "msaa"}})",
      R"({"name": "n", "explanation": "x", "model": "builtin:cube", "settings": {}, "split": {"mode": "wipe", "difference": "gamma"}})",
  };
  for (const char* json : bad) {
    try {
      parsePreset(json, "broken");
      ADD_FAILURE() << "accepted: " << json;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("preset broken"), std::string::npos) << e.what();
    }
  }
  const Preset ok = parsePreset(
      R"({"name": "n", "explanation": "x", "model": "builtin:cube", "settings": {"view": "cosine"}, "split": {"mode": "wipe", "difference": "msaa"}})",
      "fine");
  EXPECT_EQ(ok.settings.view, ViewMode::Cosine);
  EXPECT_EQ(ok.splitMode, SplitMode::Wipe);
  EXPECT_EQ(ok.splitDifference, SplitDifference::Msaa);
}

TEST(Presets, AssetModelsAreWrittenOutOnce) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lightlab_presets_test";
  std::filesystem::remove_all(dir);
  Preset p;
  p.id = "t";
  p.model = "builtin:sphere";
  EXPECT_EQ(presetModelSource(p, dir), "builtin:sphere");
  EXPECT_FALSE(std::filesystem::exists(dir));
  p.model = "asset:squashed_sphere.gltf";
  const std::string path = presetModelSource(p, dir);
  EXPECT_EQ(path, (dir / "squashed_sphere.gltf").string());
  ASSERT_TRUE(std::filesystem::exists(path));
  const auto first = std::filesystem::last_write_time(path);
  EXPECT_EQ(presetModelSource(p, dir), path);
  EXPECT_EQ(std::filesystem::last_write_time(path), first) << "unchanged bytes are not rewritten";
  { std::ofstream(path) << "tampered"; }
  presetModelSource(p, dir);
  std::ifstream in(path);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  EXPECT_NE(head, "tampered") << "a changed file is restored";
  p.model = "asset:nothing.gltf";
  EXPECT_THROW(presetModelSource(p, dir), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lightlab
