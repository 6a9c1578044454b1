// Models too small for float's normal range: a quad 2^-140 across (its corners subnormal floats, which
// the GPU flushes to zero) loads rescaled exactly and renders the picture of its unit-size twin; its
// normals are unit length and finite in every normal mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gl_test_util.hpp"
#include "normals.hpp"
#include "scene_source.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

// An oblong quad facing +Z, off centre, its corners dyadic so any power-of-two scale of them is exact.
const std::vector<glm::dvec3> kCorners = {{-1.0, -0.5, 0.0}, {1.0, -0.5, 0.0}, {1.0, 0.75, 0.0}, {-1.0, 0.75, 0.0}};

/// The quad at `scale` as a glTF with an embedded .bin, written to the test output folder.
std::string quadGltf(const std::string& name, double scale) {
  const fs::path dir = fs::path(LIGHTLAB_TEST_OUTPUT_DIR) / "tiny_scale";
  fs::create_directories(dir);
  std::vector<float> p;
  for (const glm::dvec3& c : kCorners)
    for (int i = 0; i < 3; ++i) p.push_back(float(c[i] * scale));
  const std::vector<std::uint16_t> idx = {0, 1, 2, 0, 2, 3};
  std::ofstream bin(dir / (name + ".bin"), std::ios::binary);
  bin.write(reinterpret_cast<const char*>(p.data()), std::streamsize(p.size() * 4));
  bin.write(reinterpret_cast<const char*>(idx.data()), std::streamsize(idx.size() * 2));
  bin.close();
  nlohmann::json model = nlohmann::json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
                 {"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],
    "buffers":[{"byteLength":60}]})");
  model["accessors"][0]["min"] = {p[0], p[1], 0.0f};
  model["accessors"][0]["max"] = {p[6], p[7], 0.0f};
  model["buffers"][0]["uri"] = name + ".bin";
  const fs::path path = dir / (name + ".gltf");
  std::ofstream(path) << model.dump();
  return path.string();
}

const double kTiny = std::ldexp(1.0, -140);  // the corners 2^-140 .. 2^-141: subnormal, exact

TEST(TinyScale, TheQuadsCornersAreSubnormalInTheFile) {
  ASSERT_EQ(std::fpclassify(float(0.5 * kTiny)), FP_SUBNORMAL);
  ASSERT_EQ(std::fpclassify(float(0.75 * kTiny)), FP_SUBNORMAL);
}

// Rescaled, every world position (world matrix times position, in double) is the file's, bit for bit.
TEST(TinyScale, RescalingKeepsEveryWorldPositionExactly) {
  const Scene scene = loadScene(quadGltf("tiny_world", kTiny));
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.instances.size(), 1u);
  const glm::dmat4 world(scene.instances[0].world);
  for (std::size_t i = 0; i < kCorners.size(); ++i) {
    const glm::dvec3 p(scene.meshes[0].positions[i]);
    EXPECT_GE(glm::length(p), std::ldexp(1.0, -100)) << "the vertex data is still below the GPU's range";
    const glm::dvec3 w = glm::dvec3(world * glm::dvec4(p, 1.0));
    EXPECT_EQ(w, kCorners[i] * kTiny) << i;
  }
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("subnormal positions"), std::string::npos) << scene.warnings[0];
}

TEST(TinyScale, NormalsAreUnitAndFiniteInEveryMode) {
  const Scene scene = loadScene(quadGltf("tiny_normals", kTiny));
  for (const NormalMode mode : {NormalMode::Vertex, NormalMode::Face})
    for (const Weighting weighting : {Weighting::Uniform, Weighting::Area, Weighting::Angle}) {
      NormalSettings settings;
      settings.mode = mode;
      settings.weighting = weighting;
      const ShadedMesh shaded = buildShadedMesh(scene.meshes[0], settings);
      EXPECT_EQ(shaded.fallbackNormals, 0u);
      for (const Vertex& v : shaded.vertices) {
        EXPECT_NEAR(v.m_normal.x, 0.0f, 1e-6f);
        EXPECT_NEAR(v.m_normal.y, 0.0f, 1e-6f);
        EXPECT_NEAR(v.m_normal.z, 1.0f, 1e-6f);  // the quad faces +Z: unit, finite, the analytic normal
      }
    }
}

// The automatic camera frames each quad's bounds: scale drops out of the picture. Tolerance: one level
// in any channel (the framing's float roundings at the two scales), and the unit quad must cover a fifth
// of the picture so a blank pair cannot pass.
TEST(TinyScale, RendersThePictureOfItsUnitSizeTwin) {
  Settings s;
  s.output.width = 96;
  s.output.height = 72;
  s.output.background = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
  s.light.direction = glm::vec3(0.3f, -0.2f, -1.0f);
  const Scene unit = loadScene(quadGltf("unit_picture", 1.0));
  const Scene tiny = loadScene(quadGltf("tiny_picture", kTiny));
  const std::vector<std::uint8_t> a = test::render(unit, s), b = test::render(tiny, s);
  ASSERT_EQ(a.size(), b.size());
  int covered = 0, worst = 0;
  for (int y = 0; y < s.output.height; ++y)
    for (int x = 0; x < s.output.width; ++x) {
      const glm::ivec3 pa = test::pixel(a, s.output.width, x, y), pb = test::pixel(b, s.output.width, x, y);
      covered += pa != glm::ivec3(51, 102, 153);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(pa[c] - pb[c]));
    }
  EXPECT_GE(covered, s.output.width * s.output.height / 5);
  EXPECT_LE(worst, 1);
}

}  // namespace
}  // namespace lightlab
