// Every valid corpus file (and the scanned bunny) loads and renders: where it has triangles, something
// is drawn, and no covered pixel is darker than the ambient term allows (a NaN normal shows as black).
#include <gtest/gtest.h>

#include <filesystem>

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
      EXPECT_GT(covered, 0u) << GetParam() << " drew nothing in mode " << toString(mode);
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
