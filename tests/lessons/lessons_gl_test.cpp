// The lessons headless: every preset renders its model visibly, the lessons that compare show a
// difference, and the split view's screenshot composes A and B exactly as the layout says.
#include <gtest/gtest.h>

#include <filesystem>

#include "gl_test_util.hpp"
#include "image_diff.hpp"
#include "presets.hpp"
#include "scene_source.hpp"
#include "split_renderer.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// Pixels brighter than the background in any channel by more than 8/255.
double litShare(const std::vector<std::uint8_t>& rgba) {
  std::size_t lit = 0;
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    if (rgba[i] > 8 || rgba[i + 1] > 8 || rgba[i + 2] > 8) ++lit;
  return double(lit) / double(rgba.size() / 4);
}

Settings small(Settings s) {
  s.output.width = 160;
  s.output.height = 90;
  return s;
}

TEST(LessonsGl, EveryPresetRendersSomethingVisible) {
  const fs::path dir = fs::path(LIGHTLAB_TEST_OUTPUT_DIR) / "lessons";
  for (const Preset& p : lessonPresets()) {
    const Scene scene = loadScene(presetModelSource(p, dir));
    const Settings s = small(p.settings);
    const std::vector<std::uint8_t> a = test::render(scene, s);
    EXPECT_GT(litShare(a), 0.05) << p.id;
    if (p.splitMode == SplitMode::Off) continue;
    // A lesson that compares must have something to compare.
    const SplitPair pair = splitPair(s, p.splitDifference);
    const std::vector<std::uint8_t> pa = test::render(scene, pair.a), pb = test::render(scene, pair.b);
    const DiffStats d = diffImages(pa.data(), pb.data(), pa.size() / 4);
    EXPECT_GT(d.max, 8) << p.id;
    EXPECT_GT(litShare(pb), 0.05) << p.id;
  }
}

TEST(LessonsGl, TheSquashedSphereIsSquashedByItsNode) {
  const Preset* nm = nullptr;
  for (const Preset& p : lessonPresets())
    if (p.id == "normal_matrix") nm = &p;
  ASSERT_NE(nm, nullptr);
  const Scene scene = loadScene(presetModelSource(*nm, fs::path(LIGHTLAB_TEST_OUTPUT_DIR) / "lessons"));
  ASSERT_EQ(scene.instances.size(), 1u);
  const glm::mat4& m = scene.instances[0].world;
  EXPECT_NEAR(m[1][1], 0.35f, 1e-6f);  // non-uniform: the normal matrix matters
  EXPECT_NEAR(m[0][0], 1.0f, 1e-6f);
}

struct SplitComposeGl : ::testing::Test {
  void SetUp() override {
    test::ensureContext();
    scene = loadScene("builtin:sphere:300");
    current = small(Settings{});
    current.light.direction = {0.6f, -0.5f, -0.6f};
    split.setScene(&scene, 1);
    a.setScene(&scene);
  }
  Scene scene;
  Settings current;
  SplitRenderer split;
  Renderer a;
};

TEST_F(SplitComposeGl, WipeShowsAThenBAroundTheDivider) {
  SplitState state;
  state.mode = SplitMode::Wipe;
  state.difference = SplitDifference::FaceVertex;
  state.wipe = 0.5f;
  const std::vector<std::uint8_t> shot = split.compose(a, state, current, 160, 90, 4);
  const SplitPair pair = splitPair(current, state.difference);
  const std::vector<std::uint8_t> pa = test::render(scene, pair.a), pb = test::render(scene, pair.b);
  ASSERT_EQ(shot.size(), pa.size());
  int fromA = 0, fromB = 0;
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 160; ++x) {
      const std::size_t i = std::size_t(y * 160 + x) * 4;
      if (x >= 79 && x <= 80) continue;  // the divider's two white columns
      const std::vector<std::uint8_t>& want = x < 80 ? pa : pb;
      ASSERT_EQ(shot[i], want[i]) << x << "," << y;
      ASSERT_EQ(shot[i + 1], want[i + 1]) << x << "," << y;
      (x < 80 ? fromA : fromB) += pa[i] != pb[i];
    }
  EXPECT_GT(fromA, 0) << "A and B differ on the left, so the left really is A";
  EXPECT_GT(fromB, 0);
  EXPECT_EQ(shot[std::size_t(45 * 160 + 80) * 4], 255);  // the divider is drawn in
}

TEST_F(SplitComposeGl, DifferenceIsTheHeatMapOfTheTwoRenders) {
  SplitState state;
  state.mode = SplitMode::Difference;
  state.difference = SplitDifference::VertexFragment;
  current.normals.mode = NormalMode::Vertex;
  const std::vector<std::uint8_t> shot = split.compose(a, state, current, 160, 90, 4);
  const SplitPair pair = splitPair(current, state.difference);
  const std::vector<std::uint8_t> pa = test::render(scene, pair.a), pb = test::render(scene, pair.b);
  std::vector<std::uint8_t> per;
  const DiffStats d = diffImages(pa.data(), pb.data(), pa.size() / 4, &per);
  EXPECT_GT(d.max, 0);
  EXPECT_EQ(shot, heatMap(per, heatScaleMax(d)));
}

TEST_F(SplitComposeGl, SideBySideHalvesKeepTheWholeModel) {
  SplitState state;
  state.mode = SplitMode::SideBySide;
  state.difference = SplitDifference::NormalMatrix;
  // The editor's orbit camera framing the unit sphere for the whole 120x90 (4:3) view: at 2.8 its angular
  // radius (20.9 degrees) fits the vertical half-field (22.5) but not a 60x90 half's horizontal one (15.5).
  current.camera.automatic = false;
  current.camera.eye = {0.0f, 0.0f, 2.8f};
  const std::vector<std::uint8_t> shot = split.compose(a, state, current, 120, 90, 4);
  // Neither half's outer columns touch the sphere: it fits each half whole (2 columns of divider between).
  for (int y = 0; y < 90; ++y)
    for (int x : {0, 57, 62, 119}) EXPECT_LT(int(shot[std::size_t(y * 120 + x) * 4]), 9) << x << "," << y;
  EXPECT_GT(litShare(shot), 0.1);
}

}  // namespace
}  // namespace lightlab
