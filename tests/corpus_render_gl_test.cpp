// Every valid corpus file (and the scanned bunny) loads and renders: where it has triangles, the covered
// pixels lie inside the projection of the scene's bounding box and fill a fair share of it (a loader that
// scrambles indices, drops primitives or misplaces nodes leaves most of its own box empty, or draws
// outside it), and no covered pixel is darker than the ambient term allows (a NaN normal shows as black).
#include <gtest/gtest.h>

#include <filesystem>

#include "camera.hpp"
#include "corpus.hpp"
#include "error.hpp"
#include "gl_test_util.hpp"
#include "gltf_loader.hpp"

namespace lightlab {
namespace {

std::vector<std::string> corpusFiles() {
  if (!test::corpusPresent()) return {test::kCorpusMissing};  // one case, which skips
  std::vector<std::string> files;
  for (const char* dir : {"valid", "real"})
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(test::kCorpusDir) / dir))
      if (e.path().extension() == ".gltf" || e.path().extension() == ".glb")
        files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class CorpusRender : public test::CorpusTestWithParam<std::string> {};

// The pixel rectangle (x0, y0, x1, y1), ends exclusive, that the eight corners of the scene's bounding
// box project to under the settings' camera, clipped to the picture.
glm::ivec4 projectedBox(const Scene& scene, const Settings& s) {
  const int w = s.output.width, h = s.output.height;
  const glm::dmat4 clip = cameraMatrices(s.camera, scene.bounds, float(w) / float(h)).viewProj;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? scene.bounds.max.x : scene.bounds.min.x,
                       (corner & 2) ? scene.bounds.max.y : scene.bounds.min.y,
                       (corner & 4) ? scene.bounds.max.z : scene.bounds.min.z);
    const glm::dvec4 c = clip * glm::dvec4(p, 1.0);
    const glm::dvec2 px((c.x / c.w * 0.5 + 0.5) * w, (0.5 - c.y / c.w * 0.5) * h);  // row 0 at the top
    lo = glm::min(lo, px);
    hi = glm::max(hi, px);
  }
  return {std::clamp(int(std::floor(lo.x)), 0, w), std::clamp(int(std::floor(lo.y)), 0, h),
          std::clamp(int(std::ceil(hi.x)), 0, w), std::clamp(int(std::ceil(hi.y)), 0, h)};
}

// The least share of its projected bounding box a model must cover. Measured on the corpus at 96x96:
// the bunny 43%, a lone triangle 46% (half its box, less its edges), the boxes 100%.
constexpr double kLeastBoxShare = 0.35;

TEST_P(CorpusRender, LoadsAndDrawsWithoutBlackSpeckles) {
  // Validator-clean, but tinygltf 2.7 refuses an index accessor without a bufferView before we see it;
  // the corpus README asks for a clean error there.
  if (std::filesystem::path(GetParam()).filename() == "mesh__valid.gltf") {
    try {
      loadScene(GetParam());
      FAIL() << "expected tinygltf to refuse it";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(GetParam() + ": ", 0), 0u) << e.what();
    }
    return;
  }
  Scene scene;
  try {
    scene = loadScene(GetParam());
  } catch (const Error& e) {
    FAIL() << e.what();
  }
  Settings s;
  s.output.width = s.output.height = 96;
  s.output.msaa = 0;
  s.output.background = {0, 0, 0, 0};
  s.light.ambientIntensity = 0.2f;
  s.light.direction = {0.3f, -0.5f, -1.0f};
  for (NormalMode mode : {NormalMode::File, NormalMode::Face, NormalMode::Vertex}) {
    s.normals.mode = mode;
    const std::vector<std::uint8_t> img = test::render(scene, s);
    // The floor is the darkest surface the materials allow (texture, factor, vertex colours) times the
    // ambient term: a NaN or zero normal's black falls below it unless the material is that dark.
    const std::size_t covered =
        test::expectAboveAmbientFloor(scene, s, img, GetParam() + " mode " + toString(mode));
    if (scene.triangleCount() > 0) {
      const glm::ivec4 box = projectedBox(scene, s);
      const std::vector<std::uint8_t> mask = test::coverageMask(scene, s, img);
      std::size_t inside = 0, outside = 0;
      for (int y = 0; y < s.output.height; ++y)
        for (int x = 0; x < s.output.width; ++x) {
          if (!mask[std::size_t(y) * std::size_t(s.output.width) + std::size_t(x)]) continue;
          // A pixel of slack: a covered pixel's centre lies inside, its square may stick out.
          const bool in = x >= box.x - 1 && x <= box.z && y >= box.y - 1 && y <= box.w;
          (in ? inside : outside)++;
        }
      const double area = double(box.z - box.x) * double(box.w - box.y);
      const double share = area > 0 ? double(inside) / area : 0.0;
      EXPECT_EQ(outside, 0u) << GetParam() << " mode " << toString(mode) << ": covered pixels outside the "
                             << "projected bounding box " << box.x << "," << box.y << " - " << box.z << ","
                             << box.w;
      EXPECT_GE(share, kLeastBoxShare)
          << GetParam() << " mode " << toString(mode) << ": covers " << inside << " pixels, " << share * 100
          << "% of its projected bounding box (" << area << " pixels)";
      EXPECT_EQ(covered, inside + outside);
    }
  }

  // Shaders built ahead from the loader's prediction (as lightlab-render does while the model loads)
  // leave no trace: the frame is byte for byte the one drawn without them.
  LoadOptions options;
  std::vector<ShadingNeeds> predicted;
  options.onParsed = [&](const std::vector<ShadingNeeds>& needs) { predicted = needs; };
  scene = loadScene(GetParam(), options);
  s.normals.mode = NormalMode::File;
  const std::vector<std::uint8_t> direct = test::render(scene, s);
  Renderer renderer;
  OffscreenTarget target(s.output.width, s.output.height, s.output.msaa);
  renderer.prepare(s, predicted, target.renderTarget());
  EXPECT_EQ(renderer.scene(), nullptr);
  renderer.setScene(&scene);
  renderer.draw(s, target.renderTarget());
  EXPECT_EQ(renderer.stats().programsBuilt, 0) << GetParam() << ": a shader the prediction missed";
  EXPECT_TRUE(target.readRgba() == direct) << GetParam() << ": the prepared frame differs";
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusRender, ::testing::ValuesIn(corpusFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = std::filesystem::path(param.param).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace lightlab
