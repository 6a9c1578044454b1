#include "editor_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "panels.hpp"
#include "setting_controls.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

TEST(ScreenshotName, NumberedOnePastTheHighest) {
  EXPECT_EQ(nextScreenshotName("pyramid", {}), "pyramid_001.png");
  EXPECT_EQ(nextScreenshotName("pyramid", {"pyramid_001.png", "pyramid_007.png", "cube_020.png",
                                           "pyramid_x.png", "pyramid_002.jpg"}),
            "pyramid_008.png");
  EXPECT_EQ(nextScreenshotName("a", {"a_999.png"}), "a_1000.png");
}

TEST(ScreenshotName, CountsTheFilesInTheFolder) {
  const fs::path dir = fs::temp_directory_path() / ("lightlab_ui_naming_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_EQ(nextScreenshotPath(dir, "duck").filename(), "duck_001.png");
  std::ofstream(dir / "duck_004.png") << "x";
  EXPECT_EQ(nextScreenshotPath(dir, "duck").filename(), "duck_005.png");
  fs::remove_all(dir);
}

TEST(RecentFiles, MostRecentFirstWithoutDuplicatesAndPersisted) {
  RecentFiles r(3);
  r.add("a.glb");
  r.add("b.glb");
  r.add("a.glb");
  r.add("c.glb");
  r.add("d.glb");
  ASSERT_EQ(r.items(), (std::vector<std::string>{"d.glb", "c.glb", "a.glb"}));
  const fs::path file =
      fs::temp_directory_path() / ("lightlab_ui_recent_test_" + std::to_string(::getpid()) + ".txt");
  ASSERT_TRUE(r.save(file));
  RecentFiles back(3);
  back.load(file);
  EXPECT_EQ(back.items(), r.items());
  fs::remove(file);
  back.load(file);  // missing: empty, no throw
  EXPECT_TRUE(back.items().empty());
}

TEST(RecentFiles, ANewlineInANameStaysOneEntry) {
  const fs::path file = fs::temp_directory_path() / ("lightlab_ui_recent_nl_" + std::to_string(::getpid()));
  RecentFiles r;
  r.add("two\nlines.glb");
  r.add("quote\"and\\slash.glb");
  ASSERT_TRUE(r.save(file));
  RecentFiles back;
  back.load(file);
  EXPECT_EQ(back.items(), (std::vector<std::string>{"quote\"and\\slash.glb", "two\nlines.glb"}));
  fs::remove(file);
}

TEST(RecentFiles, TheOlderPlainListStillLoads) {
  const fs::path file = fs::temp_directory_path() / ("lightlab_ui_recent_old_" + std::to_string(::getpid()));
  {
    std::ofstream out(file);
    out << "newest.glb\r\n\nolder.gltf\nnewest.glb\n";  // CRLF, a blank line, a duplicate
  }
  RecentFiles back;
  back.load(file);
  EXPECT_EQ(back.items(), (std::vector<std::string>{"newest.glb", "older.gltf"}));
  // A damaged JSON list loads as empty rather than as garbage entries.
  {
    std::ofstream out(file);
    out << "[\"a.glb\", ";
  }
  back.load(file);
  EXPECT_TRUE(back.items().empty());
  fs::remove(file);
}

TEST(ConfigDir, FollowsXdgConfigHome) {
  // Per process: test runs of other build trees may use the same temporary folder at the same time.
  const fs::path base = fs::temp_directory_path() / ("lightlab_ui_xdg_test_" + std::to_string(::getpid()));
  ::setenv("XDG_CONFIG_HOME", base.c_str(), 1);
  const fs::path dir = editorConfigDir();
  EXPECT_EQ(dir, base / "lightlab");
  EXPECT_TRUE(fs::is_directory(dir));
  fs::remove_all(base);
  ::unsetenv("XDG_CONFIG_HOME");
}

// The keys step by the row's step within its soft range (ambient 0..1 of the hard 0..10): exact steps,
// stopping at the soft ends; a value typed beyond the soft range is neither pulled back nor pushed on.
TEST(Intensity, KeyStepsAreExactAndStayInTheSoftRange) {
  const SettingField& ambient = settingField("light.ambientIntensity");
  float a = 0.1f;
  a = stepSetting(ambient, a, 1);
  EXPECT_FLOAT_EQ(a, 0.15f);
  for (int i = 0; i < 40; ++i) a = stepSetting(ambient, a, 1);
  EXPECT_FLOAT_EQ(a, float(ambient.ui.max));
  for (int i = 0; i < 40; ++i) a = stepSetting(ambient, a, -1);
  EXPECT_FLOAT_EQ(a, 0.0f);
  EXPECT_FLOAT_EQ(stepSetting(ambient, 3.0f, 1), 3.0f);
  EXPECT_FLOAT_EQ(stepSetting(ambient, 3.0f, -1), 2.95f);
  EXPECT_FLOAT_EQ(stepSetting(ambient, 20.0f, 1), float(ambient.max));  // never past the hard range
  const SettingField& diffuse = settingField("light.diffuseIntensity");
  float d = 1.9f;
  for (int i = 0; i < 10; ++i) d = stepSetting(diffuse, d, 1);
  EXPECT_FLOAT_EQ(d, float(diffuse.ui.max));
}

}  // namespace
}  // namespace lightlab
