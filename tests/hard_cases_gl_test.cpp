// Hard input drawn end to end: degenerate and sliver triangles, huge and tiny scenes far from the origin,
// mirrored and non-uniformly scaled instances. Every covered pixel must carry at least the ambient term
// (a NaN or zero normal would show as a black speckle), and the model must fill the framed view.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "builtin_models.hpp"
#include "gl_test_util.hpp"
#include "hard_mesh.hpp"

namespace lightlab {
namespace {

constexpr int kSize = 128;
constexpr float kAmbient = 0.1f;

Scene sceneOf(Mesh mesh, const glm::mat4& world) {
  Scene s;
  s.meshes.push_back(std::move(mesh));
  s.instances.push_back({0, world});
  s.bounds = computeWorldBounds(s);
  return s;
}

// Counts covered pixels and asserts each is lit at least by the ambient term (white surface, white light).
std::size_t expectNoSpeckles(const Scene& scene, const Settings& s, const std::string& what) {
  const std::vector<std::uint8_t> img = test::render(scene, s);
  const int floor = int(kAmbient * 255.0f) - 1;
  std::size_t covered = 0;
  for (std::size_t i = 0; i < img.size(); i += 4) {
    if (img[i + 3] == 0) continue;
    ++covered;
    EXPECT_GE(img[i], floor) << what << ": speckle at pixel " << (i / 4) % kSize << "," << (i / 4) / kSize;
    if (img[i] < floor) break;
  }
  return covered;
}

Settings settingsFor(NormalMode mode, Weighting w) {
  Settings s;
  s.output.width = s.output.height = kSize;
  s.output.msaa = 0;
  s.output.background = {0, 0, 0, 0};
  s.light.ambientIntensity = kAmbient;
  s.light.direction = {0.4f, -0.3f, -1.0f};
  s.normals.mode = mode;
  s.normals.weighting = w;
  return s;
}

TEST(HardCases, DegenerateAndSliverTrianglesLeaveNoSpeckles) {
  const Scene scene = sceneOf(test::makeHardMesh(makeUvSphere(32, 64)), glm::mat4(1.0f));
  for (NormalMode mode : {NormalMode::Face, NormalMode::Vertex})
    for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max})
      for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
        Settings s = settingsFor(mode, w);
        s.shading = shading;
        const std::string what = std::string(toString(mode)) + "/" + toString(w) + "/" + toString(shading);
        // Framing fits the bounding box's sphere (radius sqrt 3 for the unit sphere) in the view, so the
        // sphere covers pi / 12 = 26% of a square image, a little less with its faceted silhouette.
        EXPECT_GT(expectNoSpeckles(scene, s, what), std::size_t(0.22 * kSize * kSize)) << what;
      }
}

TEST(HardCases, HugeTinyAndFarScenesAreFramedAndLit) {
  const struct {
    const char* name;
    glm::mat4 world;
  } cases[] = {
      {"tiny", glm::scale(glm::mat4(1.0f), glm::vec3(1e-4f))},
      {"huge_far",
       glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(1e6f, -2e6f, 5e5f)), glm::vec3(1e4f))},
      {"tiny_far", glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(1e2f, 0, 0)), glm::vec3(1e-3f))},
      {"mirrored", glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1))},
      {"squashed", glm::scale(glm::mat4(1.0f), glm::vec3(1, 0.05f, 1))},
  };
  for (const auto& c : cases) {
    const Scene scene = sceneOf(makeUvSphere(32, 64), c.world);
    for (NormalMode mode : {NormalMode::File, NormalMode::Vertex}) {
      const std::string what = std::string(c.name) + "/" + toString(mode);
      const std::size_t covered = expectNoSpeckles(scene, settingsFor(mode, Weighting::Area), what);
      // Squashed to 1/20 in Y, the sphere is an ellipse of area pi * 0.05 in a framed view 2 sqrt 2 wide: 2%.
      const double share = c.name == std::string("squashed") ? 0.015 : 0.22;
      EXPECT_GT(covered, std::size_t(share * kSize * kSize)) << what;
    }
  }
}

TEST(HardCases, SingularTransformDrawsNothingHarmful) {
  // A node scaled to zero along one axis: a flat disc seen edge-on or face-on, never NaN.
  const Scene scene = sceneOf(makeUvSphere(16, 32), glm::scale(glm::mat4(1.0f), glm::vec3(1, 1, 0)));
  expectNoSpeckles(scene, settingsFor(NormalMode::File, Weighting::Uniform), "flattened");
}

}  // namespace
}  // namespace lightlab
