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
  auto encode = [](float c) { return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; };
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
