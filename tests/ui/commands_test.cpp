#include "commands.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "orbit_camera.hpp"
#include "settings_schema.hpp"

namespace lightlab {
namespace {

/// Records what the commands ask of the application.
struct RecordingHost : CommandHost {
  std::vector<std::string> calls;
  void undo() override { calls.push_back("undo"); }
  void redo() override { calls.push_back("redo"); }
  bool canUndo() const override { return true; }
  bool canRedo() const override { return true; }
  void openModelDialog() override { calls.push_back("openModelDialog"); }
  void openModel(const std::string& s) override { calls.push_back("openModel " + s); }
  std::vector<std::string> recentFiles() const override { return {}; }
  void saveSetup() override { calls.push_back("saveSetup"); }
  void saveSetupAs() override { calls.push_back("saveSetupAs"); }
  void loadSetupDialog() override { calls.push_back("loadSetupDialog"); }
  void exportDialog() override { calls.push_back("exportDialog"); }
  void screenshot() override { calls.push_back("screenshot"); }
  void frameModel() override { calls.push_back("frameModel"); }
  void resetCamera() override { calls.push_back("resetCamera"); }
  void viewFrom(float yaw, float pitch) override {
    calls.push_back("viewFrom " + std::to_string(int(std::lround(yaw))) + " " +
                    std::to_string(int(std::lround(pitch))));
    eye = OrbitCamera{glm::vec3(0.0f), 1.0f, yaw, pitch}.eye();
  }
  void stepUiScale(int step) override { calls.push_back("stepUiScale " + std::to_string(step)); }
  glm::vec3 eye{0.0f};
  void closeDialogs() override { calls.push_back("closeDialogs"); }
  void quit() override { calls.push_back("quit"); }
};

struct Fixture {
  Settings settings;
  LightPanelState light;
  EditorWindows windows;
  RecordingHost host;
  CommandContext context{settings, light, windows, host};

  const Command* press(int key, int mods = 0, InputAction action = InputAction::Press) {
    InputEvent e{InputEvent::Key};
    e.key = key;
    e.mods = mods;
    e.action = action;
    return dispatchKey(context, e);
  }
};

// Everything a command can change, so a test can tell whether it did anything.
std::string observable(const Fixture& f) {
  const Settings& s = f.settings;
  std::string out = settingsToJson(s);
  out += std::to_string(f.light.followCamera) + std::to_string(f.windows.help) +
         std::to_string(f.windows.probe) + std::to_string(f.windows.accuracy) +
         std::to_string(f.windows.screenshotOptions);
  for (const std::string& c : f.host.calls) out += "|" + c;
  return out;
}

TEST(Commands, EveryKeyReachesItsOwnCommandAndDoesSomething) {
  for (const Command& c : commands()) {
    for (const KeyChord& k : c.keys) {
      if (k.key == 0) continue;
      // From two different states, so that a command setting a value already set still shows.
      bool changed = false;
      for (bool flipped : {false, true}) {
        Fixture f;
        if (flipped) {
          f.settings.view = ViewMode::Normals;
          f.windows.screenshotOptions = true;
        }
        const std::string before = observable(f);
        const Command* ran = f.press(k.key, k.mods);
        ASSERT_NE(ran, nullptr) << chordText(k);
        EXPECT_STREQ(ran->id, c.id) << chordText(k);
        changed |= observable(f) != before;
      }
      EXPECT_TRUE(changed) << c.id << " did nothing";
    }
  }
}

TEST(Commands, NoTwoCommandsShareAChord) {
  std::set<std::pair<int, int>> seen;
  for (const Command& c : commands())
    for (const KeyChord& k : c.keys) {
      if (k.key != 0) {
        EXPECT_TRUE(seen.insert({k.key, k.mods}).second) << chordText(k) << " bound twice";
      }
    }
}

TEST(Commands, EveryMenuCommandIsInItsMenuAndEveryKeyInTheHelp) {
  const std::vector<HelpRow> rows = helpRows();
  for (const Command& c : commands()) {
    if (c.menu) {
      bool listed = false;
      for (const Command* m : menuCommands(c.menu)) listed |= m == &c;
      EXPECT_TRUE(listed) << c.id;
      bool known = false;
      for (const char* name : menuNames()) known |= std::string(name) == c.menu;
      EXPECT_TRUE(known) << c.id << " names a menu the bar does not draw";
    } else {
      EXPECT_FALSE(keysText(c).empty()) << c.id << " is in no menu and has no key: unreachable";
    }
    if (keysText(c).empty()) continue;
    bool helped = false;
    for (const HelpRow& r : rows) helped |= r.keys == keysText(c);
    EXPECT_TRUE(helped) << c.id << " (" << keysText(c) << ") is missing from the help";
  }
}

TEST(Commands, SeedKeysStepTheIntensities) {
  Fixture f;
  f.settings.light.ambientIntensity = 0.2f;
  f.settings.light.diffuseIntensity = 0.6f;
  f.press(kKeyA);
  f.press(kKeyA, 0, InputAction::Repeat);  // held down: keeps stepping
  f.press(kKeyX);
  EXPECT_FLOAT_EQ(f.settings.light.ambientIntensity, 0.3f);
  EXPECT_FLOAT_EQ(f.settings.light.diffuseIntensity, 0.55f);
  f.press(kKeyS, kModShift);  // Shift does not change a key it does not refine
  EXPECT_FLOAT_EQ(f.settings.light.ambientIntensity, 0.25f);
}

// The keys' help rows name the step the schema gives the keys.
TEST(Commands, IntensityKeysHelpNamesTheSchemasStep) {
  const std::pair<const char*, std::string> keys[] = {{"ambient-up", "ambient +"},
                                                      {"ambient-down", "ambient -"},
                                                      {"diffuse-up", "diffuse +"},
                                                      {"diffuse-down", "diffuse -"}};
  for (const auto& [id, prefix] : keys) {
    const std::string path = prefix[0] == 'a' ? "light.ambientIntensity" : "light.diffuseIntensity";
    const Command* c = nullptr;
    for (const Command& command : commands())
      if (std::string(command.id) == id) c = &command;
    ASSERT_NE(c, nullptr) << id;
    EXPECT_EQ(c->label, prefix + shortestText(float(settingField(path).ui.step))) << id;
  }
}

TEST(Commands, CtrlChordsAreNotTheirPlainKeys) {
  Fixture f;
  f.press(kKeyZ, kModCtrl);
  f.press(kKeyZ, kModCtrl | kModShift);
  f.press(kKeyY, kModCtrl);
  f.press(kKeyS, kModCtrl);
  f.press(kKeyS, kModCtrl | kModShift);
  EXPECT_EQ(f.host.calls, (std::vector<std::string>{"undo", "redo", "redo", "saveSetup", "saveSetupAs"}));
  const float diffuse = f.settings.light.diffuseIntensity, ambient = f.settings.light.ambientIntensity;
  EXPECT_FLOAT_EQ(diffuse, Settings{}.light.diffuseIntensity);  // Ctrl+Z is not Z
  EXPECT_FLOAT_EQ(ambient, Settings{}.light.ambientIntensity);  // Ctrl+S is not S
  EXPECT_EQ(f.press(kKeyA, kModCtrl), nullptr);                 // an unbound Ctrl chord does nothing
  EXPECT_FLOAT_EQ(f.settings.light.ambientIntensity, ambient);
}

TEST(Commands, TogglesIgnoreKeyRepeatAndReleases) {
  Fixture f;
  const NormalMode start = f.settings.normals.mode;
  f.press(kKeyN);
  const NormalMode toggled = f.settings.normals.mode;
  EXPECT_NE(toggled, start);
  EXPECT_EQ(f.press(kKeyN, 0, InputAction::Repeat), nullptr);
  EXPECT_EQ(f.press(kKeyN, 0, InputAction::Release), nullptr);
  EXPECT_EQ(f.settings.normals.mode, toggled);
  EXPECT_EQ(f.press(kKeyO, kModCtrl, InputAction::Repeat), nullptr);
  EXPECT_TRUE(f.host.calls.empty());
}

TEST(Commands, ArrowsTurnTheLightBy15DegreesOrByOneWithShift) {
  Fixture f;
  f.settings.light.direction = {0.0f, 0.0f, -1.0f};  // from +Z: azimuth 0, elevation 0
  f.press(kKeyRight);
  // Light from azimuth 15 (from +Z toward +X) travels toward -(sin 15, 0, cos 15).
  const float a = 15.0f * 3.14159265f / 180.0f;
  EXPECT_NEAR(f.settings.light.direction.x, -std::sin(a), 1e-5f);
  EXPECT_NEAR(f.settings.light.direction.z, -std::cos(a), 1e-5f);
  f.press(kKeyUp, kModShift);
  EXPECT_NEAR(f.settings.light.direction.y, -std::sin(1.0f * 3.14159265f / 180.0f), 1e-5f);
  EXPECT_NEAR(f.light.azimuthDeg, 15.0f, 1e-4f);
}

TEST(Commands, ViewKeysAndEscape) {
  Fixture f;
  f.press(kKey4);
  EXPECT_EQ(f.settings.view, ViewMode::Cosine);
  f.press(kKeyV);
  EXPECT_EQ(f.settings.view, ViewMode::Normals);
  f.press(kKeyV);
  EXPECT_EQ(f.settings.view, ViewMode::Combined);  // wraps
  f.windows.screenshotOptions = true;
  f.press(kKeyEscape);
  EXPECT_FALSE(f.windows.screenshotOptions);
  EXPECT_EQ(f.host.calls, std::vector<std::string>{"closeDialogs"});
}

TEST(Commands, ChordText) {
  EXPECT_EQ(chordText({kKeyZ, kModCtrl | kModShift}), "Ctrl+Shift+Z");
  EXPECT_EQ(chordText({kKeyF12, 0}), "F12");
  EXPECT_EQ(chordText({kKey5, 0}), "5");
  const Command* help = commandForKey(kKeyF1, 0, false);
  ASSERT_NE(help, nullptr);
  EXPECT_EQ(keysText(*help), "H or F1");
}

}  // namespace
}  // namespace lightlab

namespace lightlab {
namespace {

// Blender's numpad: 1 front, 3 right, 7 top; Ctrl the opposite side. The eye must end up on the
// named axis (checked on the orbit camera's own eye, not on the table's angles).
TEST(Commands, NumpadViewsLookFromTheNamedSide) {
  struct Case {
    int key, mods;
    const char* id;
    glm::vec3 eye;
  };
  const Case cases[] = {
      {kKeyKp1, 0, "view-front", {0, 0, 1}}, {kKeyKp1, kModCtrl, "view-back", {0, 0, -1}},
      {kKeyKp3, 0, "view-right", {1, 0, 0}}, {kKeyKp3, kModCtrl, "view-left", {-1, 0, 0}},
      {kKeyKp7, 0, "view-top", {0, 1, 0}},   {kKeyKp7, kModCtrl, "view-bottom", {0, -1, 0}},
  };
  for (const Case& c : cases) {
    Fixture f;
    const Command* ran = f.press(c.key, c.mods);
    ASSERT_NE(ran, nullptr) << c.id;
    EXPECT_STREQ(ran->id, c.id);
    ASSERT_EQ(f.host.calls.size(), 1u) << c.id;
    EXPECT_GT(glm::dot(f.host.eye, c.eye), 0.9999f) << c.id << ": " << f.host.calls[0];
    EXPECT_STREQ(ran->menu, "View");
  }
  // The row's 1 and 3 stay the view modes; Numpad 5 does nothing (there is one projection).
  Fixture f;
  EXPECT_STREQ(f.press(kKey1)->id, "view-combined");
  EXPECT_STREQ(f.press(kKey3)->id, "view-diffuse");
  EXPECT_EQ(f.press(325), nullptr);
  EXPECT_EQ(chordText({kKeyKp7, kModCtrl}), "Ctrl+Numpad 7");
}

TEST(Commands, CtrlPlusMinusAndZeroScaleTheUi) {
  Fixture f;
  EXPECT_STREQ(f.press(kKeyEqual, kModCtrl)->id, "ui-larger");
  EXPECT_STREQ(f.press(kKeyKpAdd, kModCtrl)->id, "ui-larger");
  EXPECT_STREQ(f.press(kKeyMinus, kModCtrl)->id, "ui-smaller");
  EXPECT_STREQ(f.press(kKey0, kModCtrl)->id, "ui-reset");
  EXPECT_EQ(f.host.calls,
            (std::vector<std::string>{"stepUiScale 1", "stepUiScale 1", "stepUiScale -1", "stepUiScale 0"}));
  EXPECT_EQ(f.press(kKeyEqual), nullptr);  // a plain = is not a zoom
  EXPECT_EQ(chordText({kKeyEqual, kModCtrl}), "Ctrl+=");
}

}  // namespace
}  // namespace lightlab
