// The glTF loader against the shared corpus and hand-made fixtures (no GL).
// Long file: one independent case after another over the loader's features, sharing this file's corpus
// fixtures; the error catalogue and the hostile cases live in loader_errors_test and loader_hostile_test.
#include "gltf_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "corpus.hpp"
#include "error.hpp"
#include "gltf_raw.hpp"
#include "load_error.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using test::loadError;

// A folder of this test's own: ctest runs the tests in parallel processes, so no two may share one.
fs::path scratchDir() {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(LIGHTLAB_TEST_OUTPUT_DIR) / "gltf_loader" / name;
  fs::create_directories(dir);
  return dir;
}

const std::string kCorpus = test::kCorpusDir;
const std::string kFixtures = std::string(LIGHTLAB_SOURCE_DIR) + "/tests/fixtures";

std::string valid(const std::string& name) {
  return kCorpus + "/valid/" + name;
}
std::string invalid(const std::string& name) {
  return kCorpus + "/invalid/" + name;
}
std::string fixture(const std::string& name) {
  return kFixtures + "/" + name;
}

std::vector<std::string> listFiles(const std::string& dir, const std::vector<std::string>& skip) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    // The .bin files are companions of the .gltf tests, not tests themselves.
    if (entry.path().extension() == ".bin") continue;
    if (std::find(skip.begin(), skip.end(), name) != skip.end()) continue;
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// What a corpus-driven suite is instantiated over: the folder's files, or one case that skips.
std::vector<std::string> corpusListing(const std::string& dir, const std::vector<std::string>& skip) {
  return test::corpusPresent() ? listFiles(dir, skip) : std::vector<std::string>{test::kCorpusMissing};
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

bool hasWarning(const Scene& scene, const std::string& part) {
  return std::any_of(scene.warnings.begin(), scene.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

void expectVec3(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.y, b.y, 1e-6f);
  EXPECT_NEAR(a.z, b.z, 1e-6f);
}

// Checks the invariants scene.hpp promises for every Mesh.
void expectWellFormed(const Scene& scene) {
  for (const Mesh& mesh : scene.meshes) {
    EXPECT_EQ(mesh.indices.size() % 3, 0u);
    for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
    if (!mesh.normals.empty()) {
      EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
    }
    if (!mesh.texcoords.empty()) {
      EXPECT_EQ(mesh.texcoords.size(), mesh.positions.size());
    }
    if (!mesh.colors.empty()) {
      EXPECT_EQ(mesh.colors.size(), mesh.positions.size());
    }
    EXPECT_LT(mesh.material, int(scene.materials.size()));
    for (const glm::vec3& p : mesh.positions) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    }
  }
  for (const MeshInstance& inst : scene.instances) {
    ASSERT_GE(inst.mesh, 0);
    ASSERT_LT(inst.mesh, int(scene.meshes.size()));
  }
  for (const Material& m : scene.materials) EXPECT_LT(m.baseColorTexture, int(scene.images.size()));
  for (const Image& img : scene.images) {
    EXPECT_EQ(img.rgba.size(), std::size_t(img.width) * std::size_t(img.height) * 4);
    EXPECT_TRUE(img.srgb);
  }
}

// --- The whole corpus -------------------------------------------------------------------------------

class ValidCorpus : public test::CorpusTestWithParam<std::string> {};

TEST_P(ValidCorpus, Loads) {
  const std::string path = valid(GetParam());
  LoadOptions options;
  int calls = 0;
  std::vector<ShadingNeeds> predicted;
  options.onParsed = [&](const std::vector<ShadingNeeds>& needs) {
    ++calls;
    predicted = needs;
  };
  Scene scene;
  ASSERT_NO_THROW(scene = loadScene(path, options)) << loadError(path);
  EXPECT_EQ(scene.source, path);
  // The early prediction covers what every loaded mesh turns out to need (it may hold more: meshes of
  // other scenes, or ones dropped later).
  EXPECT_EQ(calls, 1);
  for (const Mesh& mesh : scene.meshes) {
    const bool hasMaterial = mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size();
    ShadingNeeds actual;
    if (hasMaterial) {
      const Material& m = scene.materials[std::size_t(mesh.material)];
      actual.texture = m.baseColorTexture >= 0 && !mesh.texcoords.empty();
      actual.doubleSided = m.doubleSided;
    }
    actual.color = !mesh.colors.empty();
    EXPECT_NE(std::find(predicted.begin(), predicted.end(), actual), predicted.end())
        << "mesh " << mesh.name << ": texture " << actual.texture << " color " << actual.color
        << " double-sided " << actual.doubleSided << " was not predicted";
  }
  expectWellFormed(scene);
  if (scene.triangleCount() > 0) {
    EXPECT_FALSE(scene.bounds.empty());
  } else {
    EXPECT_TRUE(hasWarning(scene, "no triangles"));
  }
}

// mesh__valid.gltf is valid glTF that tinygltf 2.7 cannot parse; it has its own test below.
INSTANTIATE_TEST_SUITE_P(Corpus, ValidCorpus,
                         testing::ValuesIn(corpusListing(kCorpus + "/valid", {"mesh__valid.gltf"})),
                         testName);

class InvalidCorpus : public test::CorpusTestWithParam<std::string> {};

TEST_P(InvalidCorpus, RejectedWithPathAndReason) {
  const std::string path = invalid(GetParam());
  const std::string message = loadError(path);
  ASSERT_FALSE(message.empty()) << path << " was accepted";
  const std::string prefix = path + ": ";
  ASSERT_EQ(message.compare(0, prefix.size(), prefix), 0) << message;
  EXPECT_GT(message.size(), prefix.size() + 5) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidCorpus, testing::ValuesIn(corpusListing(kCorpus + "/invalid", {})),
                         testName);

TEST(InvalidCorpusListing, HasAll55TestFiles) {
  LIGHTLAB_REQUIRE_CORPUS();
  EXPECT_EQ(listFiles(kCorpus + "/invalid", {}).size(), 55u);
}

// --- Specific valid files -----------------------------------------------------------------------------

// --- The early shading prediction -----------------------------------------------------------------------

std::vector<ShadingNeeds> predictedNeeds(const std::string& path) {
  LoadOptions options;
  std::vector<ShadingNeeds> predicted;
  options.onParsed = [&](const std::vector<ShadingNeeds>& needs) { predicted = needs; };
  loadScene(path, options);
  return predicted;
}

TEST(ShadingPrediction, NamesTextureColourAndDoubleSidedAsTheFileDeclaresThem) {
  LIGHTLAB_REQUIRE_CORPUS();
  ShadingNeeds textured, colored, plain;
  textured.texture = true;  // BoxTextured: baseColorTexture and TEXCOORD_0
  colored.color = true;     // BoxVertexColors: COLOR_0, no texture
  EXPECT_EQ(predictedNeeds(valid("BoxTextured.gltf")), std::vector<ShadingNeeds>{textured});
  EXPECT_EQ(predictedNeeds(valid("BoxVertexColors.gltf")), std::vector<ShadingNeeds>{colored});
  EXPECT_EQ(predictedNeeds(valid("Box.gltf")), std::vector<ShadingNeeds>{plain});
}

TEST(ShadingPrediction, NotMadeForBuiltinsOrFilesThatDoNotParse) {
  LIGHTLAB_REQUIRE_CORPUS();
  int calls = 0;
  LoadOptions options;
  options.onParsed = [&](const std::vector<ShadingNeeds>&) { ++calls; };
  loadScene("builtin:pyramid", options);
  EXPECT_THROW(loadScene(invalid("glb__invalid_magic.glb"), options), Error);
  EXPECT_EQ(calls, 0);
}

TEST(GltfLoader, TriangleHasOneTriangleAsInTheFile) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("Triangle.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.instances.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.triangleCount(), 1u);
  ASSERT_EQ(mesh.positions.size(), 3u);
  expectVec3(mesh.positions[0], {0, 0, 0});
  expectVec3(mesh.positions[1], {1, 0, 0});
  expectVec3(mesh.positions[2], {0, 1, 0});
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(mesh.normals.empty());
  EXPECT_EQ(mesh.material, -1);
  expectVec3(scene.bounds.min, {0, 0, 0});
  expectVec3(scene.bounds.max, {1, 1, 0});
}

TEST(GltfLoader, NonIndexedGetsSequentialIndices) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("TriangleWithoutIndices.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(GltfLoader, SharedMeshGivesTwoInstancesOfOneMesh) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("SimpleMeshes.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.instances.size(), 2u);
  EXPECT_EQ(scene.instances[0].mesh, 0);
  EXPECT_EQ(scene.instances[1].mesh, 0);
  EXPECT_EQ(scene.instances[0].world, glm::mat4(1.0f));
  expectVec3(glm::vec3(scene.instances[1].world[3]), {1, 0, 0});
  EXPECT_EQ(scene.meshes[0].normals.size(), scene.meshes[0].positions.size());
}

TEST(GltfLoader, BoxRootMatrixIsZUpToYUp) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("Box.gltf"));
  ASSERT_EQ(scene.instances.size(), 1u);
  const glm::mat4& w = scene.instances[0].world;
  // The file's column-major matrix [1,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1].
  const glm::mat4 expected(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0),
                           glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(w, expected);
  EXPECT_EQ(scene.meshes[0].positions.size(), 24u);
  EXPECT_EQ(scene.meshes[0].triangleCount(), 12u);
}

TEST(GltfLoader, SparseAccessorIsApplied) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("SimpleSparseAccessor.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.positions.size(), 14u);
  // Base: x = i % 7, y = i / 7; sparse values replace vertices 8, 10 and 12.
  for (int i = 0; i < 14; ++i) {
    glm::vec3 expected(float(i % 7), float(i / 7), 0.0f);
    if (i == 8) expected.y = 2.0f;
    if (i == 10) expected.y = 3.0f;
    if (i == 12) expected.y = 4.0f;
    expectVec3(mesh.positions[std::size_t(i)], expected);
  }
  EXPECT_FLOAT_EQ(scene.bounds.max.y, 4.0f);
}

TEST(GltfLoader, PrimitiveModes) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("MeshPrimitiveModes.gltf"));
  // Points, lines, line loop and line strip are skipped; the three triangle modes remain.
  ASSERT_EQ(scene.meshes.size(), 3u);
  ASSERT_EQ(scene.instances.size(), 3u);
  EXPECT_EQ(scene.meshes[0].triangleCount(), 6u);  // TRIANGLES, 18 indices
  EXPECT_EQ(scene.meshes[1].triangleCount(), 4u);  // TRIANGLE_STRIP, 6 indices
  EXPECT_EQ(scene.meshes[2].triangleCount(), 6u);  // TRIANGLE_FAN, 8 indices
  // Strip [2,3,1,4,6,5]: odd triangles swap their first two later vertices to keep the winding.
  EXPECT_EQ(scene.meshes[1].indices, (std::vector<std::uint32_t>{2, 3, 1, 3, 4, 1, 1, 4, 6, 4, 5, 6}));
  // Fan [0..6,1]: every triangle shares vertex 0, and the last one closes back to vertex 1.
  EXPECT_EQ(std::vector<std::uint32_t>(scene.meshes[2].indices.begin(), scene.meshes[2].indices.begin() + 3),
            (std::vector<std::uint32_t>{1, 2, 0}));
  EXPECT_EQ(std::vector<std::uint32_t>(scene.meshes[2].indices.end() - 3, scene.meshes[2].indices.end()),
            (std::vector<std::uint32_t>{6, 1, 0}));
  for (const char* mode : {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"}) {
    EXPECT_TRUE(hasWarning(scene, std::string(": ") + mode + " skipped")) << mode;
  }
  expectVec3(glm::vec3(scene.instances[0].world[3]), {-2, -3, 0});
}

TEST(GltfLoader, MorphTargetsAtDefaultWeights) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("SimpleMorph.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.positions.size(), 3u);
  // Vertex 2: (0.5,0.5,0) + 0.5*(-1,1,0) + 0.5*(1,1,0).
  expectVec3(mesh.positions[0], {0, 0, 0});
  expectVec3(mesh.positions[1], {1, 0, 0});
  expectVec3(mesh.positions[2], {0.5f, 1.5f, 0});
  // No top-level "scene" and one scene: scene 0 is drawn.
  EXPECT_EQ(scene.instances.size(), 1u);
}

// SimpleMorph with its node list replaced by `nodes` (all in scene 0), written to this test's folder.
std::string simpleMorphWithNodes(const nlohmann::json& nodes) {
  std::ifstream in(valid("SimpleMorph.gltf"));
  nlohmann::json gltf = nlohmann::json::parse(in);
  gltf["nodes"] = nodes;
  gltf["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
  for (std::size_t i = 0; i < nodes.size(); ++i) gltf["scenes"][0]["nodes"].push_back(i);
  const std::string path = (scratchDir() / "morph.gltf").string();
  std::ofstream(path) << gltf.dump();
  return path;
}

TEST(GltfLoader, NodeMorphWeightsOverrideTheMeshs) {
  LIGHTLAB_REQUIRE_CORPUS();
  // SimpleMorph's vertex 2 is (0.5, 0.5, 0) with targets (-1, 1, 0) and (1, 1, 0); the mesh's weights are
  // 0.5 and 0.5. glTF: a node's own weights replace the mesh's for that node.
  const std::string path = simpleMorphWithNodes(nlohmann::json::parse(R"([
      {"mesh": 0, "weights": [1.0, 0.0]},
      {"mesh": 0, "translation": [2, 0, 0]},
      {"mesh": 0, "weights": [1.0, 0.0], "translation": [4, 0, 0]},
      {"mesh": 0, "weights": [0.5, 0.5], "translation": [6, 0, 0]}])"));
  Scene scene;
  ASSERT_NO_THROW(scene = loadScene(path)) << loadError(path);
  expectWellFormed(scene);
  ASSERT_EQ(scene.instances.size(), 4u);
  const auto vertex2 = [&](int instance) {
    return scene.meshes[std::size_t(scene.instances[std::size_t(instance)].mesh)].positions[2];
  };
  expectVec3(vertex2(0), {0.5f - 1.0f, 0.5f + 1.0f, 0});  // weights (1, 0)
  expectVec3(vertex2(1), {0.5f, 1.5f, 0});                // the mesh's (0.5, 0.5)
  expectVec3(vertex2(3), {0.5f, 1.5f, 0});                // the same as the mesh's
  // One copy per distinct set of weights: nodes 0 and 2 share one, nodes 1 and 3 use the mesh's.
  EXPECT_EQ(scene.instances[0].mesh, scene.instances[2].mesh);
  EXPECT_EQ(scene.instances[1].mesh, scene.instances[3].mesh);
  EXPECT_NE(scene.instances[0].mesh, scene.instances[1].mesh);
  EXPECT_EQ(scene.meshes.size(), 2u);
}

TEST(GltfLoader, NodeMorphWeightsOnEveryNodeLeaveOnlyTheMorphedCopy) {
  LIGHTLAB_REQUIRE_CORPUS();
  const std::string path =
      simpleMorphWithNodes(nlohmann::json::parse(R"([{"mesh": 0, "weights": [0.0, 1.0]}])"));
  Scene scene;
  ASSERT_NO_THROW(scene = loadScene(path)) << loadError(path);
  expectWellFormed(scene);
  // The conversion at the mesh's own weights is used by no node and dropped.
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(scene.instances[0].mesh, 0);
  expectVec3(scene.meshes[0].positions[2], {0.5f + 1.0f, 0.5f + 1.0f, 0});  // weights (0, 1)
}

TEST(GltfLoader, ManyDistinctNodeMorphWeightsAreRefusedNotMultipliedWithoutBound) {
  LIGHTLAB_REQUIRE_CORPUS();
  nlohmann::json nodes = nlohmann::json::array();
  for (int i = 0; i < 5000; ++i) nodes.push_back({{"mesh", 0}, {"weights", {i * 1e-4, 0.0}}});
  const std::string path = simpleMorphWithNodes(nodes);
  const std::string message = loadError(path);
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("more than 4096 morphed copies"), std::string::npos) << message;
}

TEST(GltfLoader, NodeMorphWeightsMustMatchTheTargets) {
  LIGHTLAB_REQUIRE_CORPUS();
  std::string path = simpleMorphWithNodes(nlohmann::json::parse(R"([{"mesh": 0, "weights": [1.0]}])"));
  std::string message = loadError(path);
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("node 0 has 1 morph weights but mesh 0 primitive 0 has 2 morph targets"),
            std::string::npos)
      << message;
  path = simpleMorphWithNodes(nlohmann::json::parse(R"([{"weights": [1.0, 0.0]}])"));
  message = loadError(path);
  EXPECT_NE(message.find("node 0 has morph weights but no mesh"), std::string::npos) << message;
}

TEST(GltfLoader, TextureDecodedFromDataUri) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("BoxTextured.gltf"));
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].width, 256);
  EXPECT_EQ(scene.images[0].height, 256);
  EXPECT_EQ(scene.images[0].rgba.size(), 256u * 256u * 4u);
  EXPECT_TRUE(scene.images[0].srgb);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].baseColorTexture, 0);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].texcoords.size(), scene.meshes[0].positions.size());
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfLoader, VertexColorsBecomeRgba) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("BoxVertexColors.gltf"));
  ASSERT_FALSE(scene.meshes.empty());
  ASSERT_EQ(scene.meshes[0].colors.size(), scene.meshes[0].positions.size());
  for (const glm::vec4& c : scene.meshes[0].colors) EXPECT_EQ(c.w, 1.0f);
}

TEST(GltfLoader, DefaultSceneIsHonoured) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("MultipleScenes.gltf"));
  // "scene": 1 draws only node 1 (mesh 1), not scene 0.
  ASSERT_EQ(scene.instances.size(), 1u);
  ASSERT_EQ(scene.meshes.size(), 1u);
}

// The bind pose computed from the file's own data: each vertex skinned by its joints' world matrices
// times their inverse bind matrices, by its weights (glTF ignores the skinned node's own transform).
TEST(GltfLoader, SkinnedMeshDrawnInBindPose) {
  LIGHTLAB_REQUIRE_CORPUS();
  const std::string path = valid("RiggedSimple.gltf");
  const test::RawGltf raw(path);
  const auto& attributes = raw.json["meshes"][0]["primitives"][0]["attributes"];
  const auto positions = raw.accessor<3>(attributes["POSITION"]);
  const auto joints = raw.accessor<4>(attributes["JOINTS_0"]);
  const auto weights = raw.accessor<4>(attributes["WEIGHTS_0"]);
  const auto& skin = raw.json["skins"][0];
  const auto inverseBind = raw.accessor<16>(skin["inverseBindMatrices"]);
  const std::vector<glm::dmat4> world = raw.worldMatrices();
  std::vector<glm::dmat4> jointMatrix;
  for (std::size_t k = 0; k < inverseBind.size(); ++k) {
    glm::dmat4 ibm;
    for (int i = 0; i < 16; ++i) ibm[i / 4][i % 4] = inverseBind[k][std::size_t(i)];
    jointMatrix.push_back(world[skin["joints"][k].get<std::size_t>()] * ibm);
  }

  const Scene scene = loadScene(path);
  ASSERT_EQ(scene.instances.size(), 1u);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.positions.size(), positions.size());
  EXPECT_EQ(mesh.indices.size(), 564u);
  const glm::dmat4 placed(scene.instances[0].world);
  double worst = 0.0;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const glm::dvec4 p(positions[v][0], positions[v][1], positions[v][2], 1.0);
    glm::dvec4 want(0.0);
    for (std::size_t c = 0; c < 4; ++c) want += weights[v][c] * (jointMatrix[std::size_t(joints[v][c])] * p);
    const glm::dvec4 got = placed * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
    worst = std::max(worst, glm::length(glm::dvec3(got) - glm::dvec3(want)));
  }
  // The file's matrices are float and its rest pose a hair off the bind pose (joint 3 turned by 0.002
  // rad): within 1e-3 of the 9.15-long cylinder.
  EXPECT_LT(worst, 1e-3);
  // Stood up by the root's Z-up to Y-up matrix: the cylinder's length lies along world Y.
  EXPECT_NEAR(scene.bounds.min.y, -4.575, 1e-3);
  EXPECT_NEAR(scene.bounds.max.y, 4.575, 1e-3);
}

TEST(GltfLoader, GlbWithBinChunkLoads) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("glb__valid_buffer.glb"));
  EXPECT_TRUE(scene.meshes.empty());
}

TEST(GltfLoader, LightOnlyFileIsAnEmptySceneWithWarning) {
  LIGHTLAB_REQUIRE_CORPUS();
  const Scene scene = loadScene(valid("KHR_lights_punctual__node__valid.gltf"));
  EXPECT_EQ(scene.triangleCount(), 0u);
  EXPECT_TRUE(hasWarning(scene, "no triangles"));
}

TEST(GltfLoader, MeshValidIsAClearErrorBecauseTinygltfCannotParseIt) {
  LIGHTLAB_REQUIRE_CORPUS();
  const std::string message = loadError(valid("mesh__valid.gltf"));
  EXPECT_NE(message.find("has no bufferView"), std::string::npos) << message;
  EXPECT_NE(message.find("tinygltf"), std::string::npos) << message;
}

// --- Specific reasons for what tinygltf accepts --------------------------------------------------------

struct ReasonCase {
  const char* file;
  const char* reason;
};

class InvalidReason : public test::CorpusTestWithParam<ReasonCase> {};

TEST_P(InvalidReason, NamesTheProblem) {
  const std::string message = loadError(invalid(GetParam().file));
  EXPECT_NE(message.find(GetParam().reason), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, InvalidReason,
    testing::Values(
        ReasonCase{"mesh_data__index_buffer_oob.gltf", "element 5 is 5 but there are only 4 vertices"},
        ReasonCase{"mesh_data__index_buffer_primitive_restart.gltf", "primitive restart value 255"},
        ReasonCase{"node__node_loop.gltf", "node loop"},
        ReasonCase{"node__node_loop_scene.gltf", "node loop"},
        ReasonCase{"node__infinite_transform.gltf", "1e309"},
        ReasonCase{"buffer_view__invalid_length.gltf", "does not fit buffer 0 (4 bytes)"},
        ReasonCase{"buffer_view__invalid_stride_too_big.gltf", "greater than its byteLength"},
        ReasonCase{"buffer_view__invalid_stride_wrong_target.gltf", "index views must be tightly packed"},
        ReasonCase{"buffer_view__unresolved_buffer.gltf", "bufferView 0 buffer refers to 1"},
        ReasonCase{"mesh__accessor_unequal_count.gltf", "has 4 elements but POSITION has 3"},
        ReasonCase{"mesh__position_accessor_invalid_format.gltf", "is VEC4 FLOAT, must be VEC3 FLOAT"},
        ReasonCase{"mesh__unresolved_positions.gltf", "POSITION of mesh 0 primitive 0 refers to 0"},
        ReasonCase{"node__unresolved_mesh.gltf", "node 0 mesh refers to 0"},
        ReasonCase{"scene__unresolved_default_scene.gltf", "default scene 0 does not exist"},
        ReasonCase{"scene__unresolved_node.gltf", "scene 0 node refers to 0"},
        ReasonCase{"accessor__unresolved_bufferviews.gltf", "accessor 0 bufferView refers to 0"},
        ReasonCase{"accessor_data__invalid_elements_float.gltf", "accessor 0 element 0 contains -inf"},
        ReasonCase{"asset__1_0_version.gltf", "unsupported glTF version \"1.0\""},
        ReasonCase{"json__bom.gltf", "byte order mark"}, ReasonCase{"json__empty_file.gltf", "file is empty"},
        ReasonCase{"glb__empty_file.glb", "file is empty"}, ReasonCase{"glb__invalid_magic.glb", "magic"},
        ReasonCase{"glb__invalid_version.glb", "version 0"},
        ReasonCase{"glb__length_mismatch.glb", "declares 49 bytes but the file has 48"},
        ReasonCase{"root__invalid_collection_type.gltf", "'samplers' must be an array"},
        ReasonCase{"mesh__empty_object.gltf", "'attributes' property is missing"},
        ReasonCase{"mesh_data__normals_tangents_non_unit_invalid_sign.gltf", "must be +1 or -1"},
        ReasonCase{"KHR_lights_punctual__node__unresolved_light_no_root_ext.gltf",
                   "KHR_lights_punctual light"},
        ReasonCase{"buffer__not_found.gltf", "not_found.bin"}),
    [](const testing::TestParamInfo<ReasonCase>& param) {
      std::string s = param.param.file;
      for (char& c : s) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return s;
    });

TEST(GltfLoader, AccessorOverflowNamesTheNeed) {
  LIGHTLAB_REQUIRE_CORPUS();
  // The corpus file's buffer has no uri, which stops the load before its accessors are read.
  const std::string path = invalid("accessor__alignment.gltf");
  EXPECT_EQ(loadError(path), path + ": buffer 0 has no uri (only a .glb may omit it)");
  // Given its 28 bytes, its last accessor alone (10 SHORT VEC3s in a 16-byte view) overflows by the
  // amount computed here: 10 elements x 3 components x 2 bytes = 60.
  std::ifstream in(path);
  nlohmann::json gltf = nlohmann::json::parse(in);
  gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64," + std::string(36, 'A') + "AA==";
  gltf["accessors"] = nlohmann::json::array({gltf["accessors"][3]});
  const std::string withData = (scratchDir() / "alignment_with_data.gltf").string();
  std::ofstream(withData) << gltf.dump();
  EXPECT_EQ(loadError(withData), withData + ": accessor 0 needs " + std::to_string(10 * 3 * 2) +
                                     " bytes (offset 0, 10 elements, stride 6) but bufferView 0 holds 16");
}

TEST(GltfLoader, MissingFileIsAClearError) {
  const std::string path = fixture("does_not_exist.gltf");
  EXPECT_EQ(loadError(path), path + ": file not found");
}

// --- Fixtures -----------------------------------------------------------------------------------------

TEST(GltfLoaderFixtures, UriClimbingOutIsRefusedUnlessAllowed) {
  const std::string path = fixture("escape/model/climb.gltf");
  const std::string message = loadError(path);
  EXPECT_EQ(message.compare(0, path.size(), path), 0) << message;
  EXPECT_NE(message.find("\"../triangle.bin\""), std::string::npos) << message;
  LoadOptions options;
  options.allowExternalUris = true;
  Scene scene;
  ASSERT_NO_THROW(scene = loadScene(path, options)) << loadError(path, options);
  EXPECT_EQ(scene.triangleCount(), 1u);
}

TEST(GltfLoaderFixtures, AbsoluteUriIsRefused) {
  const std::string message = loadError(fixture("absolute_uri.gltf"));
  EXPECT_NE(message.find("\"/etc/lightlab-absolute-uri-test.bin\""), std::string::npos) << message;
}

TEST(GltfLoaderFixtures, AbsoluteUriLoadsWhenAllowed) {
  // The absolute path depends on the checkout, so this model is written at run time.
  const fs::path dir = scratchDir();
  fs::create_directories(dir);
  const std::string bin = fs::absolute(fixture("triangle.bin")).lexically_normal().string();
  const std::string path = (dir / "absolute.gltf").string();
  std::ofstream(path) << R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],)"
                      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
                      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
                      << R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
                      << R"("buffers":[{"byteLength":36,"uri":")" << bin << R"("}]})";
  EXPECT_NE(loadError(path).find(bin), std::string::npos);
  LoadOptions options;
  options.allowExternalUris = true;
  Scene scene;
  ASSERT_NO_THROW(scene = loadScene(path, options)) << loadError(path, options);
  EXPECT_EQ(scene.triangleCount(), 1u);
  fs::remove_all(dir);
}

TEST(GltfLoaderFixtures, UndecodableTextureBecomesWhiteWithWarning) {
  const Scene scene = loadScene(fixture("undecodable_texture.gltf"));
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].width, 1);
  EXPECT_EQ(scene.images[0].height, 1);
  EXPECT_EQ(scene.images[0].rgba, (std::vector<std::uint8_t>{255, 255, 255, 255}));
  EXPECT_TRUE(hasWarning(scene, "image 0 \"broken\" could not be decoded")) << scene.warnings.size();
  EXPECT_EQ(scene.materials[0].baseColorTexture, 0);
  EXPECT_EQ(scene.triangleCount(), 1u);
}

TEST(GltfLoaderFixtures, HugeAccessorCountIsRejectedBeforeAllocating) {
  const std::string message = loadError(fixture("huge_count.gltf"));
  EXPECT_NE(message.find("4000000000 elements"), std::string::npos) << message;
  EXPECT_NE(message.find("bufferView 0 holds 36"), std::string::npos) << message;
}

TEST(GltfLoaderFixtures, HugeImplicitAccessorIsRejected) {
  const fs::path dir = scratchDir();
  fs::create_directories(dir);
  const std::string path = (dir / "implicit.gltf").string();
  // No bufferView means all zeros, so only the loader's own limit stands between this and 13 TB.
  std::ofstream(path) << R"({"asset":{"version":"2.0"},"nodes":[{"mesh":0}],)"
                      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
                      << R"("accessors":[{"componentType":5126,"count":1099511627776,"type":"VEC3"}]})";
  const std::string message = loadError(path);
  EXPECT_NE(message.find("has no bufferView and declares 1099511627776 elements"), std::string::npos)
      << message;
  fs::remove_all(dir);
}

TEST(GltfLoaderFixtures, MirroredNodeHasNegativeDeterminant) {
  const Scene scene = loadScene(fixture("mirrored_node.gltf"));
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_LT(glm::determinant(scene.instances[0].world), 0.0f);
  expectVec3(scene.bounds.min, {-1, 0, 0});
}

TEST(GltfLoaderFixtures, DeepHierarchyIsRejected) {
  const fs::path dir = scratchDir();
  fs::create_directories(dir);
  const std::string path = (dir / "deep.gltf").string();
  std::ofstream out(path);
  out << R"({"asset":{"version":"2.0"},"nodes":[)";
  for (int i = 0; i < 100; ++i)
    out << (i ? "," : "") << (i < 99 ? "{\"children\":[" + std::to_string(i + 1) + "]}" : "{}");
  out << "]}";
  out.close();
  EXPECT_NE(loadError(path).find("nested deeper than 64"), std::string::npos) << loadError(path);
  fs::remove_all(dir);
}

TEST(GltfLoaderFixtures, BadNormalsAreKeptWithWarnings) {
  const Scene scene = loadScene(fixture("bad_normals.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.meshes[0].normals.size(), 3u);
  expectVec3(scene.meshes[0].normals[1], {0, 0, 0});
  EXPECT_TRUE(hasWarning(scene, "1 of 3 NORMALs have zero or non-finite length"));
  EXPECT_TRUE(hasWarning(scene, "1 of 3 NORMALs are not unit length"));
}

TEST(GltfLoaderFixtures, MissingTextureFileBecomesWhiteWithWarning) {
  const Scene scene = loadScene(fixture("missing_texture.gltf"));
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].rgba, (std::vector<std::uint8_t>{255, 255, 255, 255}));
  EXPECT_TRUE(hasWarning(scene, "missing_texture.png"));
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].baseColorFactor, glm::vec4(1, 0.5f, 0.25f, 1));
  EXPECT_TRUE(scene.materials[0].doubleSided);
  EXPECT_EQ(scene.meshes[0].material, 0);
}

// --- The corpus defects that tinygltf hides behind "'uri' is missing" -----------------------------------

/// Writes a copy of a corpus file whose uri-less buffers get zero-filled data URIs, so the loader reaches
/// the defect the validator test is about.
std::string withZeroBuffers(const std::string& name, const fs::path& dir) {
  std::ifstream in(invalid(name));
  nlohmann::json doc = nlohmann::json::parse(in);
  for (auto& buffer : doc["buffers"]) {
    const std::size_t n = buffer["byteLength"].get<std::size_t>();
    std::string b64(4 * ((n + 2) / 3), 'A');
    if (n % 3 == 1) b64.replace(b64.size() - 2, 2, "==");
    if (n % 3 == 2) b64.back() = '=';
    buffer["uri"] = "data:application/octet-stream;base64," + b64;
  }
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << doc.dump();
  return path;
}

class HiddenDefect : public test::CorpusTestWithParam<ReasonCase> {};

TEST_P(HiddenDefect, IsFoundOnceTheBufferExists) {
  const fs::path dir = scratchDir();
  const std::string message = loadError(withZeroBuffers(GetParam().file, dir));
  EXPECT_NE(message.find(GetParam().reason), std::string::npos) << message;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, HiddenDefect,
    testing::Values(
        ReasonCase{"accessor__alignment.gltf", "byteOffset 1 is not a multiple of its component size 4"},
        ReasonCase{"accessor__small_stride.gltf", "element is 16 bytes but bufferView 0 has byteStride 4"},
        ReasonCase{"accessor__invalid_sparse_count_and_stride.gltf", "sparse count 2 must be in 1..1"},
        ReasonCase{"mesh__indices_bytestride.gltf", "has byteStride 12; index views must be tightly packed"}),
    [](const testing::TestParamInfo<ReasonCase>& param) {
      std::string s = param.param.file;
      for (char& c : s) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return s;
    });

// --- Robustness ---------------------------------------------------------------------------------------

// Corruptions and truncations of every valid file must load into a well-formed Scene or throw an Error
// naming the file, nothing else. Under the sanitizer build this is a small fuzz pass over the loader.
TEST(GltfLoaderRobustness, CorruptedValidFilesNeverCrash) {
  LIGHTLAB_REQUIRE_CORPUS();
  const fs::path dir = scratchDir();
  fs::create_directories(dir);
  std::uint32_t seed = 12345;
  const auto next = [&seed]() {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  const char kDigits[] = "0123456789-.e9";
  const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t loads = 0, loaded = 0;
  for (const std::string& name : listFiles(kCorpus + "/valid", {})) {
    std::ifstream in(valid(name), std::ios::binary);
    const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string path = (dir / name).string();
    // Where the first data URI's payload starts: changing a character there changes the buffer's bytes
    // (indices, floats) while the JSON stays valid.
    const std::size_t base64 = original.find(";base64,");
    for (int round = 0; round < 48; ++round) {
      std::string bytes = original;
      if (round % 8 == 7) {
        bytes.resize(next() % bytes.size());
      } else if (round % 8 >= 5 && base64 != std::string::npos) {
        const std::size_t payload = base64 + 8;
        const std::size_t end = std::min(bytes.find('"', payload), bytes.size());
        for (int k = 0; k < 1 + round % 3 && end > payload; ++k)
          bytes[payload + next() % (end - payload)] = kBase64[next() % 64];
      } else {
        const std::size_t at = next() % bytes.size();
        // Digits hit counts, offsets and indices far more often than random bytes do.
        bytes[at] = round % 2 ? kDigits[next() % (sizeof kDigits - 1)] : char(next() & 0xFF);
      }
      std::ofstream(path, std::ios::binary) << bytes;
      try {
        LoadOptions options;  // the early shading prediction reads the file before validation: fuzz it too
        options.onParsed = [](const std::vector<ShadingNeeds>&) {};
        const Scene scene = loadScene(path, options);
        expectWellFormed(scene);
        ++loaded;
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      }
      ++loads;
    }
  }
  std::printf("%zu of %zu corrupted files loaded, the others were refused\n", loaded, loads);
  // Both outcomes happen, so the pass reaches past the parser.
  EXPECT_GT(loaded, loads / 20) << loaded << " of " << loads;
  EXPECT_LT(loaded, loads) << loaded << " of " << loads;
  EXPECT_GT(loads, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lightlab
