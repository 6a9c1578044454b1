// The load's progress and cancel hooks (LoadOptions::onProgress, ::cancel) and its two-thread split:
// progress rises to 1 through the stages, a cancel stops the load with LoadCancelled wherever it is set,
// and two threads give the serial Scene bit for bit and the serial run's first error.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "corpus.hpp"
#include "error.hpp"
#include "gltf_export.hpp"
#include "scene_source.hpp"
#include "settings.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kOut = fs::path(LIGHTLAB_TEST_OUTPUT_DIR) / "load_progress";

/// A sphere of about `triangles` exported as .glb with its normals (made once per size).
std::string sphereFile(long triangles) {
  fs::create_directories(kOut);
  const std::string path = (kOut / ("sphere_" + std::to_string(triangles) + ".glb")).string();
  if (!fs::exists(path)) {
    Settings settings;
    settings.normals.mode = NormalMode::File;
    exportGltf(path, loadScene("builtin:sphere:" + std::to_string(triangles)), settings);
  }
  return path;
}

struct Report {
  float fraction;
  std::string stage;
};

std::vector<Report> progressOf(const std::string& source, unsigned threads) {
  std::vector<Report> reports;
  LoadOptions options;
  options.threads = threads;
  options.onProgress = [&](float f, const char* stage) { reports.push_back({f, stage}); };
  loadScene(source, options);
  return reports;
}

void expectRisingToOne(const std::vector<Report>& reports, const std::vector<std::string>& stages) {
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front().fraction, 0.0f);
  EXPECT_EQ(reports.back().fraction, 1.0f);
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    EXPECT_GE(reports[i].fraction, 0.0f);
    EXPECT_LE(reports[i].fraction, 1.0f);
    if (i > 0) {
      EXPECT_GE(reports[i].fraction, reports[i - 1].fraction) << "report " << i;
    }
    if (seen.empty() || seen.back() != reports[i].stage) seen.push_back(reports[i].stage);
  }
  EXPECT_EQ(seen, stages);  // each stage once, in order
}

TEST(LoadProgress, RisesThroughTheStagesToOne) {
  const std::vector<std::string> stages{"parsing", "validating", "converting"};
  for (unsigned threads : {1u, 2u}) {
    SCOPED_TRACE(threads);
    expectRisingToOne(progressOf(sphereFile(200000), threads), stages);
  }
  expectRisingToOne(progressOf("builtin:sphere:1000", 0), {"converting"});
}

TEST(LoadProgress, LargeFileAdvancesInManySteps) {
  // A cancel is polled where progress is reported; a 1M-triangle file validated in one piece would
  // leave the caller waiting for its whole validation.
  // One thread: with two, how many chunks the loading thread itself finishes (and reports) varies.
  const std::vector<Report> reports = progressOf(sphereFile(1000000), 1);
  const auto count = [&](const std::string& stage) {
    return std::count_if(reports.begin(), reports.end(), [&](const Report& r) { return r.stage == stage; });
  };
  EXPECT_GE(count("validating"), 10);
  EXPECT_GE(count("converting"), 2);
}

// Cancels at the first progress report of at least `fraction`, collecting the reports into `reports`.
void cancelAt(const std::string& source, float fraction, unsigned threads, std::vector<Report>& reports) {
  std::atomic<bool> cancel{false};
  LoadOptions options;
  options.threads = threads;
  options.cancel = &cancel;
  options.onProgress = [&](float f, const char* stage) {
    reports.push_back({f, stage});
    if (f >= fraction) cancel = true;
  };
  loadScene(source, options);
}

TEST(LoadCancel, SetFromTheProgressCallbackStopsTheLoadThere) {
  // At the reports of a load (the last one too), on one thread and on two, and for a built-in. With
  // two threads the reports differ between runs, so each cancel is set at a fraction the load reaches.
  for (const std::string& source : {sphereFile(200000), std::string("builtin:torus:5000")}) {
    for (unsigned threads : {1u, 2u}) {
      const std::vector<Report> all = progressOf(source, threads);
      const std::size_t step = std::max<std::size_t>(1, all.size() / 30);  // about 30 of them
      std::vector<float> fractions;
      for (std::size_t i = 0; i < all.size(); i += step) fractions.push_back(all[i].fraction);
      fractions.push_back(1.0f);
      for (float fraction : fractions) {
        SCOPED_TRACE(source + " threads " + std::to_string(threads) + " cancelled at " +
                     std::to_string(fraction));
        std::vector<Report> reports;
        try {
          cancelAt(source, fraction, threads, reports);
          ADD_FAILURE() << "the load finished";
        } catch (const LoadCancelled& e) {
          EXPECT_EQ(std::string(e.what()), source + ": load cancelled");
        } catch (const Error& e) {
          ADD_FAILURE() << "not LoadCancelled: " << e.what();
        }
        // Nothing reported after the report that set the flag.
        ASSERT_FALSE(reports.empty());
        EXPECT_GE(reports.back().fraction, fraction);
        for (std::size_t i = 0; i + 1 < reports.size(); ++i) EXPECT_LT(reports[i].fraction, fraction);
      }
    }
  }
}

// A cancel set at the start of validation of a 1M-triangle file stops the load inside validation: by
// count, not by time (how soon is timed in tests/bench/process_bench.cpp, BM_LoadCancel). The whole load
// validates in many chunks, each a progress report where the flag is polled; the cancelled one reports
// none after the flag, converts nothing and does not finish.
TEST(LoadCancel, ALargeLoadStopsInsideValidationAtTheFlag) {
  const std::string path = sphereFile(1000000);
  const std::vector<Report> whole = progressOf(path, 1);
  const auto validating = [](const Report& r) { return r.stage == std::string("validating"); };
  ASSERT_GE(std::count_if(whole.begin(), whole.end(), validating), 10);
  for (unsigned threads : {1u, 2u}) {
    SCOPED_TRACE(threads);
    std::atomic<bool> cancel{false};
    std::vector<Report> reports;
    std::size_t afterFlag = 0;
    LoadOptions options;
    options.threads = threads;
    options.cancel = &cancel;
    options.onProgress = [&](float f, const char* stage) {
      if (cancel) ++afterFlag;
      reports.push_back({f, stage});
      if (!cancel && std::string(stage) == "validating") cancel = true;
    };
    EXPECT_THROW(loadScene(path, options), LoadCancelled);
    EXPECT_EQ(afterFlag, 0u);
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.back().stage, "validating");
    EXPECT_EQ(std::count_if(reports.begin(), reports.end(), validating), 1);
    EXPECT_LT(reports.back().fraction, 1.0f);
    EXPECT_LT(reports.size(), whole.size());
  }
}

// --- Two threads against one ------------------------------------------------------------------------

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t m = 0; m < a.meshes.size(); ++m) {
    SCOPED_TRACE("mesh " + std::to_string(m));
    EXPECT_EQ(a.meshes[m].name, b.meshes[m].name);
    EXPECT_TRUE(sameBytes(a.meshes[m].positions, b.meshes[m].positions));
    EXPECT_TRUE(sameBytes(a.meshes[m].normals, b.meshes[m].normals));
    EXPECT_TRUE(sameBytes(a.meshes[m].texcoords, b.meshes[m].texcoords));
    EXPECT_TRUE(sameBytes(a.meshes[m].colors, b.meshes[m].colors));
    EXPECT_TRUE(sameBytes(a.meshes[m].indices, b.meshes[m].indices));
    EXPECT_EQ(a.meshes[m].material, b.meshes[m].material);
  }
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (std::size_t i = 0; i < a.instances.size(); ++i) {
    EXPECT_EQ(a.instances[i].mesh, b.instances[i].mesh);
    EXPECT_EQ(std::memcmp(&a.instances[i].world, &b.instances[i].world, sizeof(glm::mat4)), 0);
  }
  EXPECT_EQ(a.materials, b.materials);
  ASSERT_EQ(a.images.size(), b.images.size());
  for (std::size_t i = 0; i < a.images.size(); ++i)
    EXPECT_TRUE(sameBytes(a.images[i].rgba, b.images[i].rgba));
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(std::memcmp(&a.bounds, &b.bounds, sizeof(Bounds)), 0);
}

Scene loadWith(const std::string& path, unsigned threads) {
  LoadOptions options;
  options.threads = threads;
  return loadScene(path, options);
}

TEST(LoadThreads, TwoGiveTheSerialSceneBitForBitOnALargeExport) {
  const std::string path = sphereFile(1000000);
  const Scene serial = loadWith(path, 1);
  ASSERT_EQ(serial.meshes.size(), 1u);
  EXPECT_GT(serial.triangleCount(), 900000u);
  expectSameScene(serial, loadWith(path, 2));
  expectSameScene(serial, loadWith(path, 0));
}

TEST(LoadThreads, TwoGiveTheSerialSceneBitForBitOnTheCorpus) {
  LIGHTLAB_REQUIRE_CORPUS();
  int files = 0;
  for (const char* folder : {"valid", "real"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(test::kCorpusDir) / folder)) {
      const std::string path = entry.path().string();
      if (entry.path().extension() != ".gltf" && entry.path().extension() != ".glb") continue;
      if (entry.path().filename() == "mesh__valid.gltf") continue;  // tinygltf cannot parse it
      SCOPED_TRACE(path);
      expectSameScene(loadWith(path, 1), loadWith(path, 2));
      ++files;
    }
  }
  EXPECT_GE(files, 10);
}

// --- The first error, whatever the threads ------------------------------------------------------------

constexpr std::uint32_t kVertices = 300000;
constexpr std::uint32_t kIndices = 900000;

/// A large indexed mesh (positions, texcoords, uint32 indices) in a .bin beside its .gltf, with the
/// defects a case plants; mesh 1 is a copy of mesh 0 drawn by a second node.
struct LargeModel {
  std::vector<float> positions = std::vector<float>(3 * kVertices, 0.25f);
  std::vector<float> texcoords = std::vector<float>(2 * kVertices, 0.5f);
  std::vector<std::uint32_t> indices = std::vector<std::uint32_t>(kIndices, 7u);
  json doc;

  LargeModel() {
    const std::size_t p = positions.size() * 4, t = texcoords.size() * 4, i = indices.size() * 4;
    const json prim = {{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}};
    doc = {{"asset", {{"version", "2.0"}}},
           {"scenes", {{{"nodes", {0, 1}}}}},
           {"nodes", {{{"mesh", 0}}, {{"mesh", 1}}}},
           {"meshes", {{{"primitives", {prim}}}, {{"primitives", {prim}}}}},
           {"buffers", {{{"uri", "large.bin"}, {"byteLength", p + t + i}}}},
           {"bufferViews",
            {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", p}},
             {{"buffer", 0}, {"byteOffset", p}, {"byteLength", t}},
             {{"buffer", 0}, {"byteOffset", p + t}, {"byteLength", i}}}},
           {"accessors",
            {{{"bufferView", 0}, {"componentType", 5126}, {"count", kVertices}, {"type", "VEC3"}},
             {{"bufferView", 1}, {"componentType", 5126}, {"count", kVertices}, {"type", "VEC2"}},
             {{"bufferView", 2}, {"componentType", 5125}, {"count", kIndices}, {"type", "SCALAR"}}}}};
  }

  std::string write(const std::string& name) const {
    const fs::path dir = kOut / name;
    fs::create_directories(dir);
    std::ofstream bin(dir / "large.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(positions.data()), std::streamsize(positions.size() * 4));
    bin.write(reinterpret_cast<const char*>(texcoords.data()), std::streamsize(texcoords.size() * 4));
    bin.write(reinterpret_cast<const char*>(indices.data()), std::streamsize(indices.size() * 4));
    bin.close();
    std::ofstream(dir / "large.gltf") << doc.dump();
    return (dir / "large.gltf").string();
  }
};

std::string errorWith(const std::string& path, unsigned threads) {
  try {
    loadWith(path, threads);
  } catch (const Error& e) {
    return e.what();
  }
  return std::string();
}

// The expected reason, and the same message on one thread and on two.
void expectFirstError(const LargeModel& model, const std::string& name, const std::string& reason) {
  const std::string path = model.write(name);
  const std::string serial = errorWith(path, 1);
  EXPECT_EQ(serial, path + ": " + reason);
  EXPECT_EQ(errorWith(path, 2), serial);
}

const float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(LoadThreads, TheLargeModelLoads) {
  const std::string path = LargeModel().write("clean");
  EXPECT_EQ(errorWith(path, 2), "");
}

TEST(LoadThreads, FirstBadIndexInElementOrder) {
  LargeModel model;
  model.indices[700002] = 0xFFFFFFFFu;  // a later chunk
  model.indices[300001] = kVertices;    // an earlier one
  expectFirstError(model, "two_indices",
                   "indices of mesh 0 primitive 0 (accessor 2) element 300001 is 300000 but there are only "
                   "300000 vertices");
}

TEST(LoadThreads, IndexErrorBeforeAnyFloatError) {
  LargeModel model;
  model.positions[5] = kNaN;          // floats are checked after every index list
  model.indices[899999] = kVertices;  // the last chunk
  expectFirstError(model, "index_and_float",
                   "indices of mesh 0 primitive 0 (accessor 2) element 899999 is 300000 but there are only "
                   "300000 vertices");
}

TEST(LoadThreads, FirstNonFiniteFloatInAccessorOrder) {
  LargeModel model;
  model.texcoords[1] = kNaN;                                                 // accessor 1, element 0
  model.positions[3 * 250000 + 2] = std::numeric_limits<float>::infinity();  // accessor 0, element 250000
  expectFirstError(
      model, "two_floats",
      "accessor 0 (POSITION of mesh 0 primitive 0) element 250000 contains inf (glTF floats must "
      "be finite)");
}

TEST(LoadThreads, IndexErrorOfAnEarlierMeshBeforeALaterMeshsStructure) {
  LargeModel model;
  model.indices[600000] = kVertices + 5;
  model.doc["meshes"][1]["primitives"][0]["attributes"]["POSITION"] = 9;
  expectFirstError(model, "index_then_structure",
                   "indices of mesh 0 primitive 0 (accessor 2) element 600000 is 300005 but there are only "
                   "300000 vertices");
}

TEST(LoadThreads, StructureErrorOfAnEarlierMeshBeforeALaterMeshsIndices) {
  LargeModel model;
  model.doc["accessors"].push_back(model.doc["accessors"][2]);  // accessor 3: the same bad list
  model.doc["meshes"][1]["primitives"][0]["indices"] = 3;
  model.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 9;
  model.indices[10] = kVertices;
  expectFirstError(model, "structure_then_index",
                   "TEXCOORD_0 of mesh 0 primitive 0 refers to 9, which does not exist (there are 4)");
}

}  // namespace
}  // namespace lightlab
