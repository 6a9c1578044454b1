// Golden images of the built-in scenes. Each render is compared with tests/golden/NAME.png under the
// scene's own tolerance (kCases): a pixel "differs" when any channel is more than `pixel`/255 off, and the
// test fails if more than `differing` pixels differ or any is more than `worst`/255 off. On failure the
// render and a diff image go to the test output folder.
//
// A baseline is never written by the run it is checked in: a missing one fails (the render is left in the
// output folder as a candidate), and LIGHTLAB_UPDATE_GOLDEN=1 writes every baseline from this build and
// fails the run all the same, so a regenerated baseline only passes once it is looked at and committed
// (docs/testing.md: with the reason in the commit message).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <glm/gtc/matrix_transform.hpp>

#include "builtin_models.hpp"
#include "gl_test_util.hpp"
#include "png_io.hpp"

namespace lightlab {
namespace {

// Where the tolerances come from, measured on this stack (Mesa's OSMesa) against the committed baselines:
// - llvmpipe at LP_NUM_THREADS=1, 2 and 4 (it bins the frame into tiles per thread) renders the same
//   picture at every count; against the baselines (written by an earlier build) sphere_angle_arrows has
//   255 pixels 1/255 off and torus_gouraud 1, every other scene 0.
// - softpipe (GALLIUM_DRIVER=softpipe: another rasteriser and shader compiler, the stand-in for a Mesa
//   that rounds differently): the pyramids up to 2/255 off (57 and 182 pixels past 1/255, none past 2),
//   cube_angled one silhouette pixel 92/255 off, the normals view 4 pixels 1/255 off; and its lines fall
//   on other pixels (3983 pixels of sphere_angle_arrows), which no tolerance that sees the arrows allows.
// So a pixel differs past 2/255; at most 16 pixels may (measured: at most 1, an edge pixel), none past
// 96/255 (the edge pixel's 92). The arrows' scene allows its 16 pixels any difference, as a moved line
// pixel is a full-contrast one. The wrong implementations each scene is named for change at least 306
// pixels past 2/255 (tests/mutants/cases/golden_*.json; docs/testing.md has each one's figures).
struct Tolerance {
  int pixel;              ///< a pixel differs when a channel is more than this many 1/255 steps off
  std::size_t differing;  ///< at most this many pixels may differ
  int worst;              ///< and none by more than this
};

constexpr Tolerance kShading{2, 16, 96};
constexpr Tolerance kLines{2, 16, 255};

struct GoldenCase {
  const char* name;
  const char* model;
  Settings (*settings)();
  Tolerance tolerance;
  glm::vec3 scale{1.0f};  ///< the instance's world matrix: a non-uniform one shows the normal matrix
};

// gtest prints a failing parameter by this rather than as its bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) {
  *os << c.name;
}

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
    {"pyramid_defaults", "pyramid", pyramidDefaults, kShading},
    {"pyramid_face", "pyramid", pyramidFace, kShading},
    {"cube_angled", "cube", cubeAngled, kShading},
    {"sphere_angle_arrows", "sphere", sphereAngleArrows, kLines},
    {"torus_gouraud", "torus", torusGouraud, kShading},
    {"plane_cosine", "plane:32", planeCosine, kShading},
    {"sphere_normals_view", "sphere", sphereNormalsView, kShading},
    {"sphere_stretched", "sphere", sphereStretched, kShading, {3.0f, 1.0f, 1.0f}},
};

Scene sceneOf(const GoldenCase& c) {
  Scene scene = makeBuiltin(c.model);
  if (c.scale != glm::vec3(1.0f)) {
    for (MeshInstance& inst : scene.instances) inst.world = glm::scale(glm::mat4(1.0f), c.scale) * inst.world;
    scene.bounds = computeWorldBounds(scene);
  }
  return scene;
}

// The comparison of a render with its baseline: per pixel the largest |difference| over RGBA, in 1/255.
struct Comparison {
  std::size_t over[9] = {};  ///< pixels differing by more than 0, 1, 2, 4, 8, 16, 32, 64, 128
  std::size_t differing = 0;  ///< pixels differing by more than the tolerance's `pixel`
  int worst = 0;
  std::vector<std::uint8_t> diff;  ///< red = 8x the difference, for the eye
};
constexpr int kSteps[9] = {0, 1, 2, 4, 8, 16, 32, 64, 128};

Comparison compare(const std::vector<std::uint8_t>& actual, const std::vector<std::uint8_t>& expected,
                   int pixelTolerance) {
  Comparison c;
  c.diff.assign(actual.size(), 255);
  for (std::size_t i = 0; i + 3 < actual.size(); i += 4) {
    int d = 0;
    for (std::size_t ch = 0; ch < 4; ++ch) d = std::max(d, std::abs(int(actual[i + ch]) - int(expected[i + ch])));
    c.worst = std::max(c.worst, d);
    for (std::size_t k = 0; k < std::size(kSteps); ++k) c.over[k] += d > kSteps[k];
    c.differing += d > pixelTolerance;
    c.diff[i] = std::uint8_t(std::min(255, d * 8));
    c.diff[i + 1] = c.diff[i + 2] = 0;
  }
  return c;
}

std::string histogram(const Comparison& c) {
  std::string out;
  for (std::size_t k = 0; k < std::size(kSteps); ++k)
    out += (k ? ", >" : ">") + std::to_string(kSteps[k]) + ": " + std::to_string(c.over[k]);
  return out + ", worst " + std::to_string(c.worst);
}

std::filesystem::path goldenPath(const GoldenCase& c) {
  return std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / (std::string(c.name) + ".png");
}

bool regenerating() {
  const char* update = std::getenv("LIGHTLAB_UPDATE_GOLDEN");
  return update && std::string(update) == "1";
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesBaseline) {
  const GoldenCase& c = GetParam();
  const Scene scene = sceneOf(c);
  const Settings settings = c.settings();
  const std::vector<std::uint8_t> actual = test::render(scene, settings);
  const int w = settings.output.width, h = settings.output.height;
  // The golden tolerance lets a few pixels go wrong; a black speckle must not be among them.
  EXPECT_GT(test::expectAboveAmbientFloor(scene, settings, actual, c.name), std::size_t(w) * h / 20);

  const std::filesystem::path golden = goldenPath(c);
  const std::filesystem::path outDir = LIGHTLAB_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(outDir);
  const std::string actualPath = (outDir / (std::string(c.name) + ".png")).string();
  writePng(actualPath, w, h, actual, settingsToJson(settings), 6);

  // Regenerating writes the baseline and fails: it passes on the next run only once committed.
  if (regenerating()) {
    writePng(golden.string(), w, h, actual, settingsToJson(settings), 9);
    FAIL() << "LIGHTLAB_UPDATE_GOLDEN=1: baseline " << golden << " rewritten from this build; look at it "
           << "and commit it with the reason it changed";
  }
  // A missing baseline fails; the render is not adopted as one.
  ASSERT_TRUE(std::filesystem::exists(golden))
      << "baseline " << golden << " is missing: the render is " << actualPath
      << "; to adopt it run with LIGHTLAB_UPDATE_GOLDEN=1, look at it and commit it";

  const PngImage expected = readPng(golden.string());
  ASSERT_EQ(expected.width, w);
  ASSERT_EQ(expected.height, h);
  const Tolerance& t = c.tolerance;
  const Comparison cmp = compare(actual, expected.rgba, t.pixel);
  RecordProperty("difference", histogram(cmp));
  if (cmp.differing > t.differing || cmp.worst > t.worst) {
    writePng((outDir / (std::string(c.name) + ".diff.png")).string(), w, h, cmp.diff, "", 6);
    ADD_FAILURE() << c.name << ": " << cmp.differing << " pixels differ by more than " << t.pixel
                  << "/255 (at most " << t.differing << " may), worst " << cmp.worst << " (at most " << t.worst
                  << "); pixels over each step: " << histogram(cmp) << "; render " << actualPath
                  << ", diff beside it";
  }
  if (std::getenv("LIGHTLAB_GOLDEN_REPORT")) std::printf("golden %s: %s\n", c.name, histogram(cmp).c_str());
}

// The stretched sphere's baseline can see the normal matrix: the seed's shortcut (the world matrix
// itself) turns the normals towards X by up to 53 degrees, which must show over most of the surface
// (more than 16/255 off; the golden tolerance allows 0.5% of pixels).
TEST(GoldenNormalMatrix, WorldMatrixRendersVisiblyDifferentFromTheStretchedBaseline) {
  const GoldenCase& c = kCases[std::size(kCases) - 1];
  ASSERT_EQ(std::string(c.name), "sphere_stretched");
  const std::filesystem::path golden = std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / "sphere_stretched.png";
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing (LIGHTLAB_UPDATE_GOLDEN=1 writes it)";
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
