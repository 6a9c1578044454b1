// Golden images of the built-in scenes. Each render is compared with tests/golden/NAME.png under a stated
// tolerance, as Filament's renderdiff does: a pixel "differs" when any channel is more than kPixelTolerance
// off, and the test fails if more than kMaxDifferingShare of the pixels differ or any is more than
// kMaxPixelDifference off. On failure the render and a diff image go to the test output folder; a missing
// baseline is written there and in tests/golden/ and the test fails (look at it, then commit it).
// LIGHTLAB_UPDATE_GOLDEN=1 rewrites the baselines.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "builtin_models.hpp"
#include "gl_test_util.hpp"
#include "png_io.hpp"

namespace lightlab {
namespace {

// llvmpipe renders the same image on every run on this stack; the slack is for a Mesa point release
// moving edge coverage by a sample: a few edge pixels, never the shading.
constexpr int kPixelTolerance = 2;
constexpr double kMaxDifferingShare = 0.005;
constexpr int kMaxPixelDifference = 96;

struct GoldenCase {
  const char* name;
  const char* model;
  Settings (*settings)();
  glm::vec3 scale{1.0f};  ///< the instance's world matrix: a non-uniform one shows the normal matrix
};

Settings base() {
  Settings s;
  s.output.width = 320;
  s.output.height = 240;
  return s;
}

Settings pyramidDefaults() {
  return base();
}
Settings pyramidFace() {
  Settings s = base();
  s.normals.mode = NormalMode::Face;
  s.light.direction = {1, -0.5f, -1};
  return s;
}
Settings cubeAngled() {
  Settings s = base();
  s.camera.automatic = false;
  s.camera.eye = {2.6f, 2.0f, 3.4f};
  s.light.direction = {-0.4f, -1.0f, -0.6f};
  s.light.color = {1.0f, 0.9f, 0.7f};
  return s;
}
Settings sphereAngleArrows() {
  Settings s = base();
  s.normals.mode = NormalMode::Vertex;
  s.normals.weighting = Weighting::Angle;
  s.arrows.show = true;
  s.arrows.length = 0.15f;
  // The golden's 1-pixel lines at every vertex (the arrows' own look is tested in arrow_lines_test).
  s.arrows.maxArrows = 0;
  s.arrows.widthPx = 1.0f;
  s.arrows.heads = false;
  s.light.direction = {1, -1, -1};
  return s;
}
Settings torusGouraud() {
  Settings s = base();
  s.shading = Shading::Vertex;
  s.camera.automatic = false;
  s.camera.eye = {0.0f, 2.2f, 2.6f};
  s.light.direction = {0.5f, -1.0f, -0.3f};
  s.light.color = {0.6f, 0.8f, 1.0f};
  s.light.ambientIntensity = 0.2f;
  return s;
}
Settings planeCosine() {
  Settings s = base();
  s.view = ViewMode::Cosine;
  s.light.direction = {0.6f, 0.0f, -0.8f};
  return s;
}
// Lit from the upper left and the front, so the normals' X component (which the two normal matrices
// scale apart) decides the shading across the stretched sphere.
Settings sphereStretched() {
  Settings s = base();
  s.light.direction = {1.0f, -0.5f, -1.0f};
  return s;
}
Settings sphereNormalsView() {
  Settings s = base();
  s.view = ViewMode::Normals;
  s.output.background = {0, 0, 0, 0};
  return s;
}

const GoldenCase kCases[] = {
    {"pyramid_defaults", "pyramid", pyramidDefaults},
    {"pyramid_face", "pyramid", pyramidFace},
    {"cube_angled", "cube", cubeAngled},
    {"sphere_angle_arrows", "sphere", sphereAngleArrows},
    {"torus_gouraud", "torus", torusGouraud},
    {"plane_cosine", "plane:32", planeCosine},
    {"sphere_normals_view", "sphere", sphereNormalsView},
    {"sphere_stretched", "sphere", sphereStretched, {3.0f, 1.0f, 1.0f}},
};

Scene sceneOf(const GoldenCase& c) {
  Scene scene = makeBuiltin(c.model);
  if (c.scale != glm::vec3(1.0f)) {
    for (MeshInstance& inst : scene.instances) inst.world = glm::scale(glm::mat4(1.0f), c.scale) * inst.world;
    scene.bounds = computeWorldBounds(scene);
  }
  return scene;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesBaseline) {
  const GoldenCase& c = GetParam();
  const Scene scene = sceneOf(c);
  const Settings settings = c.settings();
  const std::vector<std::uint8_t> actual = test::render(scene, settings);
  const int w = settings.output.width, h = settings.output.height;
  // The golden tolerance lets 0.5% of the pixels go wrong; a black speckle must not be among them.
  EXPECT_GT(test::expectAboveAmbientFloor(scene, settings, actual, c.name), std::size_t(w) * h / 20);

  const std::filesystem::path golden =
      std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / (std::string(c.name) + ".png");
  const std::filesystem::path outDir = LIGHTLAB_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(outDir);
  const std::string actualPath = (outDir / (std::string(c.name) + ".png")).string();
  writePng(actualPath, w, h, actual, settingsToJson(settings), 6);

  const char* update = std::getenv("LIGHTLAB_UPDATE_GOLDEN");
  if (!std::filesystem::exists(golden) || (update && std::string(update) == "1")) {
    writePng(golden.string(), w, h, actual, settingsToJson(settings), 9);
    FAIL() << "baseline " << golden << " was missing (or updating): written from this render; look at it, "
           << "then commit it";
  }

  const PngImage expected = readPng(golden.string());
  ASSERT_EQ(expected.width, w);
  ASSERT_EQ(expected.height, h);
  std::vector<std::uint8_t> diff(actual.size(), 255);
  std::size_t differing = 0;
  int worst = 0;
  for (std::size_t i = 0; i < actual.size(); i += 4) {
    int d = 0;
    for (int ch = 0; ch < 4; ++ch)
      d = std::max(d, std::abs(int(actual[i + ch]) - int(expected.rgba[i + ch])));
    worst = std::max(worst, d);
    if (d > kPixelTolerance) ++differing;
    diff[i] = std::uint8_t(std::min(255, d * 8));
    diff[i + 1] = diff[i + 2] = 0;
  }
  const double share = double(differing) / (double(w) * h);
  if (share > kMaxDifferingShare || worst > kMaxPixelDifference) {
    writePng((outDir / (std::string(c.name) + ".diff.png")).string(), w, h, diff, "", 6);
    ADD_FAILURE() << c.name << ": " << differing << " pixels (" << share * 100 << "%) differ by more than "
                  << kPixelTolerance << ", worst " << worst << "; render " << actualPath
                  << ", diff beside it";
  }
}

// The stretched sphere's baseline can see the normal matrix: the seed's shortcut (the world matrix
// itself) turns the normals towards X by up to 53 degrees, which must show over most of the surface
// (more than 16/255 off; the golden tolerance allows 0.5% of pixels).
TEST(GoldenNormalMatrix, WorldMatrixRendersVisiblyDifferentFromTheStretchedBaseline) {
  const GoldenCase& c = kCases[std::size(kCases) - 1];
  ASSERT_EQ(std::string(c.name), "sphere_stretched");
  const std::filesystem::path golden = std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / "sphere_stretched.png";
  ASSERT_TRUE(std::filesystem::exists(golden)) << "the Golden test writes it";
  const PngImage baseline = readPng(golden.string());
  const Scene scene = sceneOf(c);
  Settings seeds = c.settings();
  ASSERT_EQ(seeds.normalMatrix, NormalMatrixMode::InverseTranspose);
  seeds.normalMatrix = NormalMatrixMode::World;
  const std::vector<std::uint8_t> img = test::render(scene, seeds);
  ASSERT_EQ(img.size(), baseline.rgba.size());
  const std::vector<std::uint8_t> mask = test::coverageMask(scene, seeds, img);
  const auto [covered, changed] = test::coveredDifference(mask, img, baseline.rgba, 16);
  ASSERT_GT(covered, mask.size() / 10);
  // 81% measured: the seed's matrix moves the terminator to the middle of the stretched sphere.
  EXPECT_GT(double(changed) / double(covered), 0.5) << changed << " of " << covered << " pixels";
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, Golden, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) { return param.param.name; });

}  // namespace
}  // namespace lightlab
