// The seed's lighting equation, pixel for pixel, with expected values computed here from the formula:
//   out = surface * (color * ambient + color * diffuse * max(0, dot(N, -normalize(direction))))
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "gl_test_util.hpp"

namespace lightlab {
namespace {

constexpr int kSize = 64;

// A 2x2 quad at the origin with the given corners and one normal for all four (the file's NORMAL).
Scene quadScene(const glm::vec3 corners[4], glm::vec3 normal, const glm::mat4& world = glm::mat4(1.0f),
                glm::vec4 baseColor = glm::vec4(1.0f)) {
  Scene s;
  Mesh m;
  m.positions.assign(corners, corners + 4);
  m.normals.assign(4, normal);
  m.indices = {0, 1, 2, 0, 2, 3};
  m.material = 0;
  s.meshes.push_back(m);
  Material mat;
  mat.baseColorFactor = baseColor;
  s.materials.push_back(mat);
  s.instances.push_back({0, world});
  s.bounds = computeWorldBounds(s);
  return s;
}

Scene facingQuad(const glm::mat4& world = glm::mat4(1.0f), glm::vec4 baseColor = glm::vec4(1.0f)) {
  const glm::vec3 c[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  return quadScene(c, {0, 0, 1}, world, baseColor);
}

Settings headOnCamera(const DirectionalLight& light) {
  Settings s;
  s.light = light;
  s.output.width = s.output.height = kSize;
  s.output.msaa = 0;
  s.camera.automatic = false;
  s.camera.eye = {0, 0, 4};
  s.camera.target = {0, 0, 0};
  return s;
}

// The formula, computed independently of the shader, as the 0..255 value the framebuffer stores.
glm::ivec3 expected(const DirectionalLight& l, glm::vec3 normal, glm::vec3 surface = glm::vec3(1.0f)) {
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 d = glm::normalize(l.direction);
  const float cosTheta = std::max(0.0f, glm::dot(n, -d));
  const glm::vec3 c = glm::clamp(
      surface * (l.color * l.ambientIntensity + l.color * l.diffuseIntensity * cosTheta), 0.0f, 1.0f);
  return glm::ivec3(glm::round(c * 255.0f));
}

// Every pixel of the central 9x9 block is within 1/255 of `want`.
void expectCentre(const std::vector<std::uint8_t>& img, glm::ivec3 want) {
  for (int y = kSize / 2 - 4; y <= kSize / 2 + 4; ++y)
    for (int x = kSize / 2 - 4; x <= kSize / 2 + 4; ++x) {
      const glm::ivec3 got = test::pixel(img, kSize, x, y);
      for (int c = 0; c < 3; ++c)
        ASSERT_LE(std::abs(got[c] - want[c]), 1)
            << "pixel " << x << "," << y << " channel " << c << ": got " << got[c] << " want " << want[c];
    }
}

struct LightCase {
  const char* name;
  DirectionalLight light;
};

class LightingEquation : public ::testing::TestWithParam<LightCase> {};

TEST_P(LightingEquation, FlatQuadMatchesFormulaInBothShadingModes) {
  const DirectionalLight& light = GetParam().light;
  const Scene scene = facingQuad();
  for (Shading shading : {Shading::Fragment, Shading::Vertex}) {
    Settings s = headOnCamera(light);
    s.shading = shading;
    SCOPED_TRACE(toString(shading));
    expectCentre(test::render(scene, s), expected(light, {0, 0, 1}));
  }
}

DirectionalLight makeLight(glm::vec3 dir, float ambient, float diffuse, glm::vec3 color = glm::vec3(1.0f)) {
  DirectionalLight l;
  l.direction = dir;
  l.ambientIntensity = ambient;
  l.diffuseIntensity = diffuse;
  l.color = color;
  return l;
}

const float kS45 = std::sqrt(0.5f);
INSTANTIATE_TEST_SUITE_P(
    Cases, LightingEquation,
    ::testing::Values(
        LightCase{"HeadOn", makeLight({0, 0, -1}, 0.1f, 0.8f)},
        LightCase{"At45Degrees", makeLight({kS45, 0, -kS45}, 0.1f, 0.8f)},
        LightCase{"At60Degrees", makeLight({0, std::sin(glm::radians(60.0f)), -0.5f}, 0.0f, 1.0f)},
        LightCase{"BackLit", makeLight({0, 0, 1}, 0.2f, 0.8f)},
        LightCase{"Grazing", makeLight({1, 0, 0}, 0.15f, 0.8f)},
        LightCase{"ColouredLight", makeLight({0.3f, -0.2f, -1}, 0.1f, 0.7f, {1.0f, 0.5f, 0.25f})},
        LightCase{"Saturates", makeLight({0, 0, -1}, 0.5f, 0.8f)},
        LightCase{"UnnormalizedDirection", makeLight({0, 0, -5}, 0.1f, 0.6f)}),
    [](const ::testing::TestParamInfo<LightCase>& param) { return param.param.name; });

// The facing quad with its left edge's normals turned by -theta about Y and its right edge's by +theta:
// the normal varies across it, so per-fragment and per-vertex shading part by an amount known here.
// Per fragment the interpolated normal (sin theta (2t - 1), 0, cos theta) is renormalized before the
// cosine; per vertex the two edges' cosines are interpolated. Without the renormalization the fragment
// shader would give cos theta at the midpoint, where the true value is 1 for a head-on light.
TEST(Lighting, VaryingNormalsSeparateFragmentFromVertexShadingByTheComputedAmount) {
  const glm::vec3 c[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const float theta = glm::radians(50.0f), phi = glm::radians(20.0f);
  const glm::vec3 left(-std::sin(theta), 0, std::cos(theta)), right(std::sin(theta), 0, std::cos(theta));
  Scene scene = quadScene(c, left);
  scene.meshes[0].normals = {left, right, right, left};
  // Light travelling so that -direction = (sin phi, 0, cos phi): cos(theta + phi) at the left edge,
  // cos(theta - phi) at the right, both lit.
  const DirectionalLight light = makeLight({-std::sin(phi), 0, -std::cos(phi)}, 0.1f, 0.8f);
  const glm::dvec3 toLight(std::sin(phi), 0, std::cos(phi));
  auto value = [&](double cosTheta) { return int(std::lround((0.1 + 0.8 * cosTheta) * 255.0)); };
  // The camera at z = 4 looking at the quad head-on: a pixel's centre is at x = ndc * 4 tan(22.5 deg).
  const double halfWidth = 4.0 * std::tan(glm::radians(22.5));
  const int row = kSize / 2;
  Settings s = headOnCamera(light);
  s.shading = Shading::Fragment;
  const std::vector<std::uint8_t> fragment = test::render(scene, s);
  s.shading = Shading::Vertex;
  const std::vector<std::uint8_t> vertex = test::render(scene, s);
  int checked = 0;
  for (int px = 0; px < kSize; ++px) {
    const double x = ((px + 0.5) / kSize * 2.0 - 1.0) * halfWidth;
    if (std::abs(x) > 0.9) continue;  // clear of the quad's edges
    const double t = 0.5 * (x + 1.0);
    const glm::dvec3 n = (1.0 - t) * glm::dvec3(left) + t * glm::dvec3(right);
    const int wantFragment = value(glm::dot(glm::normalize(n), toLight));
    const int wantVertex =
        value((1.0 - t) * glm::dot(glm::dvec3(left), toLight) + t * glm::dot(glm::dvec3(right), toLight));
    EXPECT_LE(std::abs(test::pixel(fragment, kSize, px, row).x - wantFragment), 1)
        << "fragment, pixel " << px << ": want " << wantFragment;
    EXPECT_LE(std::abs(test::pixel(vertex, kSize, px, row).x - wantVertex), 1)
        << "vertex, pixel " << px << ": want " << wantVertex;
    ++checked;
  }
  EXPECT_GT(checked, 25);
  // At the midpoint the renormalized normal is +Z, so fragment shading gives cos phi = 0.940 and vertex
  // shading the mean of cos 70 and cos 30 degrees, 0.604: 0.8 * 0.336 * 255 = 68 levels apart.
  const double mid = 0.8 * (std::cos(phi) - 0.5 * (std::cos(theta + phi) + std::cos(theta - phi))) * 255.0;
  EXPECT_NEAR(mid, 68.5, 1.0);
  // Pixels 31 and 32 straddle x = 0 symmetrically; vertex shading is linear in x, fragment flat there.
  auto at = [&](const std::vector<std::uint8_t>& img) {
    return 0.5 * (test::pixel(img, kSize, kSize / 2 - 1, row).x + test::pixel(img, kSize, kSize / 2, row).x);
  };
  EXPECT_NEAR(at(fragment) - at(vertex), mid, 1.5);
}

TEST(Lighting, BaseColorFactorMultipliesTheSurface) {
  const DirectionalLight light = makeLight({kS45, 0, -kS45}, 0.2f, 0.7f);
  const glm::vec4 base(0.8f, 0.6f, 0.4f, 1.0f);
  expectCentre(test::render(facingQuad(glm::mat4(1.0f), base), headOnCamera(light)),
               expected(light, {0, 0, 1}, glm::vec3(base)));
}

TEST(Lighting, ViewModesShowOneTermEach) {
  const DirectionalLight light = makeLight({kS45, 0, -kS45}, 0.25f, 0.7f);
  const Scene scene = facingQuad();
  Settings s = headOnCamera(light);
  s.view = ViewMode::Ambient;
  expectCentre(test::render(scene, s), expected(makeLight(light.direction, 0.25f, 0.0f), {0, 0, 1}));
  s.view = ViewMode::Diffuse;
  expectCentre(test::render(scene, s), expected(makeLight(light.direction, 0.0f, 0.7f), {0, 0, 1}));
  s.view = ViewMode::Cosine;
  expectCentre(test::render(scene, s), expected(makeLight(light.direction, 0.0f, 1.0f), {0, 0, 1}));
  s.view = ViewMode::Normals;  // (0,0,1) * 0.5 + 0.5
  expectCentre(test::render(scene, s), glm::ivec3(128, 128, 255));
}

// --srgb: the texture is decoded from sRGB before lighting, and the lit linear colour is encoded for output.
TEST(Lighting, SrgbDecodesTexturesAndEncodesTheOutput) {
  Scene scene = facingQuad();
  Mesh& m = scene.meshes[0];
  m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Image texel;  // one uniform texel: the same value whatever the filtering
  texel.width = texel.height = 1;
  texel.rgba = {188, 128, 64, 255};
  texel.srgb = true;
  scene.images.push_back(texel);
  scene.materials[0].baseColorTexture = 0;
  const DirectionalLight light = makeLight({kS45, 0, -kS45}, 0.1f, 0.8f);
  Settings s = headOnCamera(light);

  auto decode = [](float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); };
  auto encode = [](float c) {
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  };
  const float factor = 0.1f + 0.8f * kS45;
  glm::ivec3 want;
  for (int c = 0; c < 3; ++c)
    want[c] = int(std::round(encode(std::min(1.0f, decode(texel.rgba[c] / 255.0f) * factor)) * 255.0f));
  s.output.srgb = true;
  expectCentre(test::render(scene, s), want);

  // Without --srgb the seed's arithmetic applies to the raw texel values.
  s.output.srgb = false;
  expectCentre(test::render(scene, s), expected(light, {0, 0, 1}, glm::vec3(188, 128, 64) / 255.0f));
}

// A quad in the object-space plane x + z = 0 (normal (1,0,1)/sqrt2), stretched 3x along world X. Its
// true world normal is S^-T n = (1/3, 0, 1) normalized; the seed's shortcut uses S n = (3, 0, 1).
TEST(NormalMatrix, InverseTransposeIsRightUnderNonUniformScaleAndWorldShowsTheSeedsError) {
  const glm::vec3 c[4] = {{-0.3f, -1, 0.3f}, {0.3f, -1, -0.3f}, {0.3f, 1, -0.3f}, {-0.3f, 1, 0.3f}};
  const glm::mat4 stretch = glm::scale(glm::mat4(1.0f), glm::vec3(3, 1, 1));
  const Scene scene = quadScene(c, glm::vec3(1, 0, 1), stretch);
  const DirectionalLight light = makeLight({0, 0, -1}, 0.0f, 1.0f);
  Settings s = headOnCamera(light);

  const glm::vec3 trueNormal = glm::normalize(glm::vec3(1.0f / 3.0f, 0, 1));
  const glm::vec3 seedNormal = glm::normalize(glm::vec3(3, 0, 1));
  s.normalMatrix = NormalMatrixMode::InverseTranspose;
  expectCentre(test::render(scene, s), expected(light, trueNormal));
  s.normalMatrix = NormalMatrixMode::World;
  expectCentre(test::render(scene, s), expected(light, seedNormal));
  // The two differ a lot: cos 0.949 against 0.316.
  EXPECT_GT(expected(light, trueNormal).x - expected(light, seedNormal).x, 150);
}

// Mirroring (negative determinant) flips the winding: the quad must still be drawn (not culled) and
// its normal mirrored with it.
TEST(NormalMatrix, MirroredInstanceStaysFrontFacingAndMirrorsItsNormal) {
  const glm::vec3 c[4] = {{-0.5f, -1, 0.5f}, {0.5f, -1, -0.5f}, {0.5f, 1, -0.5f}, {-0.5f, 1, 0.5f}};
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
  const Scene scene = quadScene(c, glm::vec3(1, 0, 1), mirror);
  // Light travelling along -(-1,0,1): straight onto the mirrored normal (-1,0,1)/sqrt2, cos = 1.
  const DirectionalLight light = makeLight({kS45, 0, -kS45}, 0.1f, 0.8f);
  expectCentre(test::render(scene, headOnCamera(light)), expected(light, glm::vec3(-1, 0, 1)));
}

// The classic 8-vertex cube seen face-on: face normals light its front face uniformly with the face's
// cosine; vertex normals (each corner the average of three faces) grade it from one side to the other.
TEST(FaceVsVertexNormals, EightVertexCubeIsFlatThenGraded) {
  Scene scene;
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f);
  m.indices = {4, 5, 7, 4, 7, 6,   // +Z
               0, 2, 3, 0, 3, 1,   // -Z
               1, 3, 7, 1, 7, 5,   // +X
               0, 4, 6, 0, 6, 2,   // -X
               2, 6, 7, 2, 7, 3,   // +Y
               0, 1, 5, 0, 5, 4};  // -Y
  scene.meshes.push_back(m);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  scene.bounds = computeWorldBounds(scene);
  const DirectionalLight light = makeLight({0.5f, 0, -1}, 0.0f, 1.0f);
  Settings s = headOnCamera(light);

  s.normals.mode = NormalMode::Face;
  const auto flat = test::render(scene, s);
  expectCentre(flat, expected(light, {0, 0, 1}));
  const int row = kSize / 2, left = kSize / 2 - 6, right = kSize / 2 + 6;
  EXPECT_EQ(test::pixel(flat, kSize, left, row), test::pixel(flat, kSize, right, row));

  s.normals.mode = NormalMode::Vertex;
  const auto smooth = test::render(scene, s);
  // Light comes from the left (travels +X): the left of the face, nearer the -X corners whose normals
  // lean towards the light, is brighter than the right.
  EXPECT_GT(test::pixel(smooth, kSize, left, row).x, test::pixel(smooth, kSize, right, row).x + 10);
}

}  // namespace
}  // namespace lightlab
