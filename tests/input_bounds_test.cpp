// The bounds every input is held to before it can cost gigabytes: settings JSON nested deeper than a
// settings document ever is, from a file and from a PNG's settings chunk; built-in models against the
// load budget, from the size asked for; buffers whose data does not reach their declared byteLength; an
// image whose declared mimeType disagrees with its bytes (the bytes decide, with a warning).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "builtin_models.hpp"
#include "error.hpp"
#include "load_error.hpp"
#include "png_io.hpp"
#include "scene_source.hpp"
#include "settings.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::loadError;
using test::readBytes;
using test::writeBytes;

fs::path scratch() { return test::scratchDir("input_bounds"); }

std::string settingsError(const std::string& path) {
  try {
    loadSettingsFile(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// {"light": [[...]]} with `arrays` brackets: the object is level 1, the first '[' (byte 10) level 2.
std::string deepSettings(int arrays) {
  return "{\"light\": " + std::string(std::size_t(arrays), '[') + std::string(std::size_t(arrays), ']') + "}";
}

// ---- Settings JSON ---------------------------------------------------------------------------------

// 32 levels is the bound: the 33rd is the 32nd '[' at byte 10 + 31.
TEST(SettingsBounds, NestingPastTheBoundInAFileIsRefusedAtTheFirstLevelOver) {
  const fs::path dir = scratch();
  const std::string path = (dir / "deep.json").string();
  std::ofstream(path) << deepSettings(2000);
  EXPECT_EQ(settingsError(path), path + ": the JSON nests arrays and objects deeper than 32 levels (at byte 41)");
}

TEST(SettingsBounds, NestingAtTheBoundReachesTheReader) {
  const fs::path dir = scratch();
  const std::string path = (dir / "at_bound.json").string();
  std::ofstream(path) << deepSettings(31);  // 32 levels: the reader sees it and refuses its shape
  EXPECT_EQ(settingsError(path), path + ": light: expected an object");
}

TEST(SettingsBounds, NestedObjectsCountAsArraysDo) {
  std::string text = "{\"light\": ";
  for (int i = 0; i < 2000; ++i) text += "{\"a\":";
  text += "0" + std::string(2000, '}') + "}";
  try {
    settingsFromJson(text, "objects.json");
    FAIL() << "accepted";
  } catch (const Error& e) {
    // Level 33 is the 32nd {"a": object, each 5 bytes from byte 10.
    EXPECT_STREQ(e.what(), "objects.json: the JSON nests arrays and objects deeper than 32 levels (at byte 165)");
  }
}

// The settings chunk of a PNG (a LightLab render dropped on the editor, --settings shot.png) is read by
// the same gate.
TEST(SettingsBounds, NestingInAPngSettingsChunkIsRefusedNamingThePng) {
  const fs::path dir = scratch();
  const std::string path = (dir / "shot.png").string();
  writePng(path, 1, 1, {128, 128, 128, 255}, deepSettings(2000), 1);
  ASSERT_EQ(readPng(path).settingsJson, deepSettings(2000));  // the chunk holds it as written
  EXPECT_EQ(settingsError(path), path + ": the JSON nests arrays and objects deeper than 32 levels (at byte 41)");
}

TEST(SettingsBounds, TextOverSixteenMebibytesIsRefusedBeforeParsing) {
  const std::string text = "{}" + std::string((std::size_t(16) << 20) - 1, ' ');
  try {
    settingsFromJson(text, "big.json");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "big.json: the JSON is " + std::to_string(text.size()) +
                                         " bytes, more than the 16777216 this reader takes");
  }
  EXPECT_EQ(settingsFromJson("{}" + std::string((std::size_t(16) << 20) - 2, ' '), "fits.json"), Settings{});
}

// ---- Built-ins and the load budget ------------------------------------------------------------------

std::string builtinError(const std::string& source, const LoadBudget& budget) {
  LoadOptions options;
  options.budget = budget;
  try {
    loadScene(source, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Refused from the count asked for, before the sphere is made: the message holds 200000, which the made
// sphere (4 r (r - 1) triangles on its grid of r = 224 rings) does not have.
TEST(BuiltinBudget, OverTheTriangleBudgetIsRefusedFromTheCountAskedFor) {
  LoadBudget budget;
  budget.triangles = 100000;
  EXPECT_EQ(builtinError("builtin:sphere:200000", budget),
            "builtin:sphere:200000: the meshes' triangle count (morphed copies included) 200000 is over the "
            "budget of 100000 (raise it with --max-triangles or the setting load.triangles)");
  EXPECT_EQ(makeBuiltin("sphere:200000").triangleCount(), std::size_t(4 * 224 * 223));
}

TEST(BuiltinBudget, OverTheVertexBudgetIsRefusedFromHalfTheCountAskedFor) {
  LoadBudget budget;
  budget.vertices = 1000;
  EXPECT_EQ(builtinError("builtin:plane:4000", budget),
            "builtin:plane:4000: the meshes' vertex count (morphed copies included) 2000 is over the budget "
            "of 1000 (raise it with --max-vertices or the setting load.vertices)");
}

// A grid rounds the count: builtin:torus:1090 has minor = round(sqrt(1090 / 4)) = 17 and 2 x 34 x 17 =
// 1156 triangles. Asked for within the budget, made over it: refused with what was made.
TEST(BuiltinBudget, WhatIsMadeIsCheckedExactlyToo) {
  LoadBudget budget;
  budget.triangles = 1100;
  EXPECT_EQ(builtinError("builtin:torus:1090", budget),
            "builtin:torus:1090: the meshes' triangle count (morphed copies included) 1156 is over the budget "
            "of 1100 (raise it with --max-triangles or the setting load.triangles)");
  budget.triangles = 1156;
  EXPECT_EQ(builtinError("builtin:torus:1090", budget), "");
}

TEST(BuiltinBudget, TheDefaultBudgetRefusesTwentyMillionTriangles) {
  for (const char* source : {"builtin:sphere:20000000", "builtin:torus:20000000", "builtin:icosphere:20000000"}) {
    EXPECT_EQ(builtinError(source, LoadBudget{}),
              std::string(source) + ": the meshes' vertex count (morphed copies included) 10000000 is over the "
                                    "budget of 8388608 (raise it with --max-vertices or the setting load.vertices)");
  }
}

// ---- Buffers against their data ---------------------------------------------------------------------

/// The triangle: positions (36 bytes) in buffer 0, which `buffer` describes.
json triangleWith(const json& buffer) {
  json model = json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}]})");
  model["buffers"] = json::array({buffer});
  return model;
}

std::vector<unsigned char> positions() {
  const float p[9] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return {b, b + sizeof p};
}

void le32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

/// A GLB of `model`'s JSON and a BIN chunk of `bin` (padded with zeros to 4 bytes, as writers do).
std::vector<unsigned char> glb(const json& model, std::vector<unsigned char> bin) {
  std::string text = model.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  bin.resize((bin.size() + 3) / 4 * 4, 0);
  std::vector<unsigned char> out = {'g', 'l', 'T', 'F'};
  le32(out, 2);
  le32(out, std::uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
  le32(out, std::uint32_t(text.size()));
  le32(out, 0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    le32(out, std::uint32_t(bin.size()));
    le32(out, 0x004E4942);
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

const char* const kPositionsBase64 = "AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAA";  // positions()

TEST(BufferLengths, ADataUriOfAnotherLengthNamesTheBufferAndBothLengths) {
  const fs::path dir = scratch();
  const std::string uri = std::string("data:application/octet-stream;base64,") + kPositionsBase64;
  for (const std::uint64_t declared : {std::uint64_t(37), std::uint64_t(1) << 30, std::uint64_t(32)}) {
    const fs::path path = dir / "data_uri.gltf";
    std::ofstream(path) << triangleWith({{"byteLength", declared}, {"uri", uri}}).dump();
    EXPECT_EQ(loadError(path.string()), path.string() + ": buffer 0 declares byteLength " +
                                            std::to_string(declared) + " but its data URI holds 36 bytes");
  }
}

TEST(BufferLengths, AnExternalFileOfAnotherLengthNamesTheFileAndBothLengths) {
  const fs::path dir = scratch();
  writeBytes(dir / "tri.bin", positions());
  const fs::path path = dir / "external.gltf";
  std::ofstream(path) << triangleWith({{"byteLength", 40}, {"uri", "tri.bin"}}).dump();
  EXPECT_EQ(loadError(path.string()),
            path.string() + ": buffer 0 declares byteLength 40 but its file \"tri.bin\" holds 36 bytes");
}

TEST(BufferLengths, ABinChunkShorterThanByteLengthIsAnError) {
  const fs::path dir = scratch();
  const fs::path path = dir / "short.glb";
  writeBytes(path, glb(triangleWith({{"byteLength", 37}}), positions()));  // the chunk: 36 bytes
  EXPECT_EQ(loadError(path.string()),
            path.string() + ": buffer 0 declares byteLength 37 but the GLB's BIN chunk holds 36 bytes");
  writeBytes(path, glb(triangleWith({{"byteLength", 36}}), {}));
  EXPECT_EQ(loadError(path.string()),
            path.string() + ": buffer 0 has no uri and the GLB has no BIN chunk to hold its 36 bytes");
}

// glTF 2.0, GLB: the BIN chunk may be up to 3 bytes longer than buffer.byteLength (its padding).
TEST(BufferLengths, ABinChunkLongerByItsPaddingLoadsQuietlyAndByMoreWithAWarning) {
  const fs::path dir = scratch();
  const fs::path path = dir / "padded.glb";
  std::vector<unsigned char> bin = positions();
  bin.push_back(0);  // 37 bytes, padded to a chunk of 40
  writeBytes(path, glb(triangleWith({{"byteLength", 37}}), bin));
  Scene padded = loadScene(path.string());
  EXPECT_EQ(padded.triangleCount(), 1u);
  EXPECT_TRUE(padded.warnings.empty()) << padded.warnings.front();
  bin = positions();
  bin.resize(40, 0);  // 4 bytes past byteLength: more than padding
  writeBytes(path, glb(triangleWith({{"byteLength", 36}}), bin));
  Scene longer = loadScene(path.string());
  EXPECT_EQ(longer.triangleCount(), 1u);
  ASSERT_EQ(longer.warnings.size(), 1u);
  EXPECT_EQ(longer.warnings[0], "the GLB's BIN chunk holds 40 bytes, more than buffer 0's 36 and the 3 bytes of "
                                "padding the GLB format allows");
}

// ---- An image's declared type against its bytes ---------------------------------------------------

// An orange 2x2 PNG in a GLB's bufferView declared image/jpeg: the texture is the PNG's orange (a decode
// as JPEG fails and falls back to white), with one warning naming the declared type.
TEST(ImageMimeType, APngDeclaredJpegDecodesByItsBytesWithAWarning) {
  const fs::path dir = scratch();
  const std::vector<std::uint8_t> orange = {200, 120, 40, 255, 200, 120, 40, 255,
                                            200, 120, 40, 255, 200, 120, 40, 255};
  writePng((dir / "orange.png").string(), 2, 2, orange, "", 6);
  const std::vector<unsigned char> png = readBytes(dir / "orange.png");
  std::vector<unsigned char> bin = positions();
  const float uv[6] = {0, 1, 1, 1, 0.5f, 0};
  bin.insert(bin.end(), reinterpret_cast<const unsigned char*>(uv), reinterpret_cast<const unsigned char*>(uv) + 24);
  bin.insert(bin.end(), png.begin(), png.end());
  json model = triangleWith({{"byteLength", bin.size()}});
  model["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 1;
  model["meshes"][0]["primitives"][0]["material"] = 0;
  model["accessors"].push_back({{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
  model["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 24}});
  model["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", png.size()}});
  model["images"] = json::array({{{"bufferView", 2}, {"mimeType", "image/jpeg"}}});
  model["textures"] = json::array({{{"source", 0}}});
  model["materials"] = json::parse(R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}])");
  const fs::path path = dir / "lying_mime.glb";
  writeBytes(path, glb(model, bin));

  const Scene scene = loadScene(path.string());
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].width, 2);
  EXPECT_EQ(scene.images[0].height, 2);
  EXPECT_EQ(scene.images[0].rgba, orange);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0], "image 0 is declared \"image/jpeg\" but its bytes are a PNG; decoded as PNG");
}

}  // namespace
}  // namespace lightlab
