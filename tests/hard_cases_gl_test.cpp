// Hard input drawn end to end: degenerate and sliver triangles, huge and tiny scenes far from the origin,
// mirrored and non-uniformly scaled instances. Every covered pixel must carry at least the ambient term
// (a NaN or zero normal would show as a black speckle), the model must fill the framed view, and where the
// surface is a sphere under a known matrix each pixel must show the formula's colour for the analytic
// normal there (an inverted or unscaled normal would not).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "builtin_models.hpp"
#include "camera.hpp"
#include "gl_test_util.hpp"
#include "hard_mesh.hpp"

namespace lightlab {
namespace {

constexpr int kSize = 128;
constexpr float kAmbient = 0.1f;
// Smooth normals on the 32x64 sphere shade within 3 levels of the analytic normal's colour (measured on
// every case here, both shading modes); an inverted normal leaves only the ambient, 100-200 levels off.
constexpr int kSmoothTolerance = 5;

Scene sceneOf(Mesh mesh, const glm::mat4& world) {
  Scene s;
  s.meshes.push_back(std::move(mesh));
  s.instances.push_back({0, world});
  s.bounds = computeWorldBounds(s);
  return s;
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

// The formula for a white surface, as the 0..255 value the framebuffer stores.
int formula(const Settings& s, const glm::dvec3& unitNormal) {
  const glm::dvec3 d = glm::normalize(glm::dvec3(s.light.direction));
  const double cosTheta = std::max(0.0, glm::dot(unitNormal, -d));
  const double v = s.light.ambientIntensity + s.light.diffuseIntensity * cosTheta;
  return int(std::lround(std::min(1.0, v) * 255.0));
}

struct Agreement {
  std::size_t checked = 0;  ///< covered pixels whose analytic surface faces the camera enough
  std::size_t off = 0;      ///< of those, pixels more than the tolerance from the formula
  int worst = 0;
};

// The surface seen through each covered pixel's centre is the unit sphere placed by `world`: cast the
// pixel's ray (in double, through the camera the renderer uses), meet the sphere in object space, and
// take the analytic world normal there, normalize(M^-T p). Pixels where the surface turns away from the
// eye by more than acos(kMinFacing) are left out: there a pixel spans a wide range of normals and the
// tessellated silhouette lies inside the true one.
Agreement compareWithAnalyticSphere(const std::vector<std::uint8_t>& img, const Scene& scene,
                                    const Settings& s, const glm::mat4& world, int tolerance) {
  constexpr double kMinFacing = 0.15;
  const CameraMatrices cam = cameraMatrices(s.camera, scene.bounds, 1.0f);
  const glm::dmat4 toObject = glm::inverse(glm::dmat4(cam.proj) * glm::dmat4(cam.view) * glm::dmat4(world));
  const glm::dmat3 normalToWorld = glm::transpose(glm::inverse(glm::dmat3(glm::mat3(world))));
  const glm::dvec3 eye(cam.eye);
  Agreement a;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = (std::size_t(y) * kSize + x) * 4;
      if (img[i + 3] != 255) continue;
      const double nx = (x + 0.5) / kSize * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / kSize * 2.0;
      const glm::dvec4 n4 = toObject * glm::dvec4(nx, ny, -1.0, 1.0);
      const glm::dvec4 f4 = toObject * glm::dvec4(nx, ny, 1.0, 1.0);
      const glm::dvec3 o = glm::dvec3(n4) / n4.w, dir = glm::normalize(glm::dvec3(f4) / f4.w - o);
      const double b = glm::dot(o, dir), disc = b * b - (glm::dot(o, o) - 1.0);
      if (disc < 0.0) continue;
      const glm::dvec3 p = o + (-b - std::sqrt(disc)) * dir;
      const glm::dvec3 normal = glm::normalize(normalToWorld * p);
      const glm::dvec3 hit(glm::dmat4(world) * glm::dvec4(p, 1.0));
      if (glm::dot(normal, glm::normalize(eye - hit)) < kMinFacing) continue;
      ++a.checked;
      const int d = std::abs(int(img[i]) - formula(s, normal));
      a.worst = std::max(a.worst, d);
      if (d > tolerance) ++a.off;
    }
  return a;
}

TEST(HardCases, DegenerateAndSliverTrianglesLeaveNoSpeckles) {
  const Scene scene = sceneOf(test::makeHardMesh(makeUvSphere(32, 64)), glm::mat4(1.0f));
  for (NormalMode mode : {NormalMode::Face, NormalMode::Vertex})
    for (Weighting w : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max})
      for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
        Settings s = settingsFor(mode, w);
        s.shading = shading;
        const std::string what = std::string(toString(mode)) + "/" + toString(w) + "/" + toString(shading);
        const std::vector<std::uint8_t> img = test::render(scene, s);
        // Framing puts the bounding sphere at 0.9 sin(fov/2) of the distance, so its silhouette covers
        // about 61% of a square image, a little less with its faceted outline.
        EXPECT_GT(test::expectAboveAmbientFloor(scene, s, img, what), std::size_t(0.55 * kSize * kSize))
            << what;
        // The degenerate triangles add no facets: smooth or flat, the sphere shades like a sphere. Smooth
        // normals came within 3 levels of the analytic normal's colour, flat facets of 5.6 degrees within
        // 12; a NaN, zero or flipped normal is a hundred off.
        const int tolerance = mode == NormalMode::Face ? 16 : kSmoothTolerance;
        const Agreement a = compareWithAnalyticSphere(img, scene, s, glm::mat4(1.0f), tolerance);
        EXPECT_GT(a.checked, std::size_t(0.5 * kSize * kSize)) << what;
        EXPECT_EQ(a.off, 0u) << what << ": worst " << a.worst;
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
      const Settings s = settingsFor(mode, Weighting::Area);
      const std::vector<std::uint8_t> img = test::render(scene, s);
      const std::size_t covered = test::expectAboveAmbientFloor(scene, s, img, what);
      // Squashed to 1/20 in Y, the sphere is an ellipse 1/20 as tall as the framed circle: 3%, most of it
      // seen at a grazing angle.
      const bool squashed = c.name == std::string("squashed");
      EXPECT_GT(covered, std::size_t((squashed ? 0.025 : 0.55) * kSize * kSize)) << what;
      const Agreement a = compareWithAnalyticSphere(img, scene, s, c.world, kSmoothTolerance);
      EXPECT_GT(a.checked, std::size_t((squashed ? 0.009 : 0.5) * kSize * kSize)) << what;
      EXPECT_EQ(a.off, 0u) << what << ": " << a.off << " of " << a.checked << " pixels off, worst "
                           << a.worst;
    }
  }
}

TEST(HardCases, SingularTransformDrawsAFlatDiscFacingTheCamera) {
  // A node scaled to zero along Z: the sphere becomes the unit disc in the XY plane, seen face-on. The
  // hemisphere towards the camera is drawn; its normals all become +Z (the disc's own normal), never NaN.
  const Scene scene = sceneOf(makeUvSphere(16, 32), glm::scale(glm::mat4(1.0f), glm::vec3(1, 1, 0)));
  const Settings s = settingsFor(NormalMode::File, Weighting::Uniform);
  const std::vector<std::uint8_t> img = test::render(scene, s);
  const std::size_t covered = test::expectAboveAmbientFloor(scene, s, img, "flattened");
  // Framing puts the bounding sphere (radius 1) at 0.9 sin(fov/2) of the distance, so the disc, in the
  // plane of the target, spans 0.9 cos(22.5 deg) of the half-height: pi * (0.9 cos(22.5 deg) / 2)^2 =
  // 54.3% of the image, a little less for the 32-gon. The far hemisphere, flattened onto the same disc
  // with its normals along -Z, must not show through: every sampled pixel has the +Z colour.
  EXPECT_GT(covered, std::size_t(0.52 * kSize * kSize));
  EXPECT_LT(covered, std::size_t(0.555 * kSize * kSize));
  const int want = formula(s, {0, 0, 1});
  for (int y = kSize / 2 - 30; y <= kSize / 2 + 30; y += 6)
    for (int x = kSize / 2 - 30; x <= kSize / 2 + 30; x += 6)
      EXPECT_LE(std::abs(test::pixel(img, kSize, x, y).x - want), 1) << x << "," << y;
}

}  // namespace
}  // namespace lightlab
