// The loader against hostile input: JSON nesting, wrongly typed fields, foreign and broken images,
// reduced decoding, the load budget and running out of memory. Fixtures are written here, at test time.
// Long file: independent cases over one concern (hostile input), sharing the fixture writers at the top.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "error.hpp"
#include "gltf_loader.hpp"
#include "load_error.hpp"
#include "png_io.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::loadError;
using test::readBytes;
using test::writeBytes;

fs::path scratch() { return test::scratchDir("loader_hostile"); }

template <typename T>
void append(std::vector<unsigned char>& out, const std::vector<T>& values) {
  const auto* p = reinterpret_cast<const unsigned char*>(values.data());
  out.insert(out.end(), p, p + values.size() * sizeof(T));
}

/// A one-triangle model with TEXCOORD_0; its buffer is tri.bin in `dir`.
json triangle(const fs::path& dir) {
  std::vector<unsigned char> bin;
  append(bin, std::vector<float>{-1, -1, 0, 1, -1, 0, 0, 1, 0});
  append(bin, std::vector<float>{0, 1, 1, 1, 0.5f, 0});
  writeBytes(dir / "tri.bin", bin);
  return json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1}}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
                 {"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24}],
    "buffers":[{"byteLength":60,"uri":"tri.bin"}]})");
}

/// `model` with a base colour texture from the image file `uri`.
json textured(json model, const std::string& uri) {
  model["materials"] = json::parse(R"([{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}])");
  model["textures"] = json::parse(R"([{"source":0}])");
  model["images"] = json::array({json{{"uri", uri}}});
  model["meshes"][0]["primitives"][0]["material"] = 0;
  return model;
}

std::string save(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}
std::string save(const fs::path& dir, const std::string& name, const json& model) {
  return save(dir, name, model.dump());
}

bool hasWarning(const Scene& scene, const std::string& part) {
  for (const std::string& w : scene.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

/// A baseline greyscale JPEG whose every 8x8 block has only a zero DC difference: mid grey, 128, after
/// the decoder's level shift. One-code Huffman tables make any size a small file.
std::vector<unsigned char> greyJpeg(int width, int height) {
  std::vector<unsigned char> j = {0xFF, 0xD8};
  const auto segment = [&](unsigned char marker, const std::vector<unsigned char>& body) {
    j.insert(j.end(), {0xFF, marker, static_cast<unsigned char>((body.size() + 2) >> 8),
                       static_cast<unsigned char>((body.size() + 2) & 0xFF)});
    j.insert(j.end(), body.begin(), body.end());
  };
  std::vector<unsigned char> dqt(65, 1);
  dqt[0] = 0;
  segment(0xDB, dqt);
  segment(0xC0,
          {8, static_cast<unsigned char>(height >> 8), static_cast<unsigned char>(height & 0xFF),
           static_cast<unsigned char>(width >> 8), static_cast<unsigned char>(width & 0xFF), 1, 1, 0x11, 0});
  for (unsigned char table : {0x00, 0x10}) {
    std::vector<unsigned char> dht(18, 0);
    dht[0] = table;
    dht[1] = 1;  // one code of length 1, for symbol 0 (DC category 0, AC end of block)
    segment(0xC4, dht);
  }
  segment(0xDA, {1, 1, 0, 0, 63, 0});
  const std::size_t bits = 2 * std::size_t((width + 7) / 8) * std::size_t((height + 7) / 8);
  j.insert(j.end(), bits / 8, 0);
  if (bits % 8) j.push_back(static_cast<unsigned char>((1 << (8 - bits % 8)) - 1));
  j.insert(j.end(), {0xFF, 0xD9});
  return j;
}

// ---- JSON nesting --------------------------------------------------------------------------------

std::string nestedExtras(const fs::path& dir, int depth, const std::string& before = "") {
  std::string text = triangle(dir).dump();
  text.insert(text.size() - 1, ",\"extras\":" + before + std::string(std::size_t(depth), '[') + "0" +
                                   std::string(std::size_t(depth), ']'));
  return text;
}

// The root object is level 1, so extras may nest 511 more and no further.
TEST(LoaderJsonDepth, FiveHundredTwelveLevelsLoadAndOneMoreIsRefused) {
  const fs::path dir = scratch();
  EXPECT_EQ(loadError(save(dir, "ok.gltf", nestedExtras(dir, 511))), "");
  const std::string deep = save(dir, "deep.gltf", nestedExtras(dir, 512));
  EXPECT_EQ(loadError(deep), deep + ": the JSON nests arrays and objects deeper than 512 levels (at byte " +
                                 std::to_string(triangle(dir).dump().size() - 1 + 10 + 511) + ")");
}

TEST(LoaderJsonDepth, FifteenThousandLevelsAreRefusedInGltfAndGlb) {
  const fs::path dir = scratch();
  const std::string text = nestedExtras(dir, 15000);
  EXPECT_NE(loadError(save(dir, "deep.gltf", text)).find("deeper than 512"), std::string::npos);
  std::string body = text;
  body.resize((body.size() + 3) / 4 * 4, ' ');
  std::vector<unsigned char> glb = {'g', 'l', 'T', 'F', 2, 0, 0, 0};
  const auto le32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) glb.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  le32(std::uint32_t(20 + body.size()));
  le32(std::uint32_t(body.size()));
  le32(0x4E4F534A);
  glb.insert(glb.end(), body.begin(), body.end());
  writeBytes(dir / "deep.glb", glb);
  EXPECT_NE(loadError((dir / "deep.glb").string()).find("deeper than 512"), std::string::npos);
}

// Brackets in strings are text; an escaped quote does not end the string. A count that ignored either
// would see 1000 levels here.
TEST(LoaderJsonDepth, BracketsInsideStringsDoNotCount) {
  const fs::path dir = scratch();
  const std::string brackets = "\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\\\\\"";
  std::string text = triangle(dir).dump();
  text.insert(text.size() - 1,
              ",\"extras\":[" + brackets + "," + std::string(400, '[') + std::string(400, ']') + "]");
  EXPECT_EQ(loadError(save(dir, "strings.gltf", text)), "");
}

// ---- Raw fields ----------------------------------------------------------------------------------

TEST(LoaderRawFields, WronglyTypedOrNegativeFieldsAreNamed) {
  const fs::path dir = scratch();
  struct Bad {
    json::json_pointer where;
    json value;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {json::json_pointer("/accessors/0/byteOffset"), -4,
       "accessors[0].byteOffset must be a non-negative integer, not -4"},
      {json::json_pointer("/bufferViews/0/byteStride"), -12,
       "bufferViews[0].byteStride must be a non-negative integer, not -12"},
      {json::json_pointer("/buffers/0/byteLength"), std::uint64_t(1) << 40,
       "buffers[0].byteLength is 1099511627776, larger than any file this loader reads (2147483648 bytes)"},
      {json::json_pointer("/nodes/0/matrix"), "1 0 0 1",
       "nodes[0].matrix must be an array of numbers, not a string"},
      {json::json_pointer("/meshes/0/primitives/0/indices"), "0",
       "meshes[0].primitives[0].indices must be a non-negative integer, not a string"},
  };
  for (const Bad& b : bad) {
    json model = triangle(dir);
    model[b.where] = b.value;
    const std::string path = save(dir, "bad.gltf", model);
    EXPECT_EQ(loadError(path), path + ": " + b.message);
  }
}

TEST(LoaderRawFields, SparseOffsetOf2To40IsRefused) {
  const fs::path dir = scratch();
  json model = triangle(dir);
  model["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 4}});
  model["accessors"][0]["sparse"] = {{"count", 1},
                                     {"indices", {{"bufferView", 2}, {"componentType", 5121}}},
                                     {"values", {{"bufferView", 0}, {"byteOffset", std::uint64_t(1) << 40}}}};
  EXPECT_NE(loadError(save(dir, "sparse.gltf", model))
                .find("accessors[0].sparse.values.byteOffset is 1099511627776"),
            std::string::npos);
}

// ---- Colours -------------------------------------------------------------------------------------

TEST(LoaderColours, BaseColorFactorIsClampedToZeroOneWithAWarning) {
  const fs::path dir = scratch();
  json model = triangle(dir);
  model["materials"] = json::parse(R"([{"pbrMetallicRoughness":{"baseColorFactor":[-1, 2, 0.5, 1]}}])");
  model["meshes"][0]["primitives"][0]["material"] = 0;
  const Scene scene = loadGltf(save(dir, "m.gltf", model));
  EXPECT_EQ(scene.materials[0].baseColorFactor, glm::vec4(0.0f, 1.0f, 0.5f, 1.0f));
  EXPECT_TRUE(hasWarning(scene, "material 0 baseColorFactor is outside 0..1; clamped"));
}

TEST(LoaderColours, VertexColoursAreClampedAndCounted) {
  const fs::path dir = scratch();
  json model = triangle(dir);
  std::vector<unsigned char> bin = readBytes(dir / "tri.bin");
  append(bin, std::vector<float>{-1, 0.5f, 0.5f, 0.2f, 0.5f, 0.5f, 0.5f, 3});
  append(bin, std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f});
  writeBytes(dir / "tri.bin", bin);
  model["buffers"][0]["byteLength"] = bin.size();
  model["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 48}});
  model["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}});
  model["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 2;
  const Scene scene = loadGltf(save(dir, "c.gltf", model));
  ASSERT_EQ(scene.meshes[0].colors.size(), 3u);
  EXPECT_EQ(scene.meshes[0].colors[0], glm::vec4(0.0f, 0.5f, 0.5f, 0.2f));
  EXPECT_EQ(scene.meshes[0].colors[1], glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(scene.meshes[0].colors[2], glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_TRUE(hasWarning(scene, "2 of 3 COLOR_0 values are outside 0..1; clamped"));
}

// ---- Images --------------------------------------------------------------------------------------

const Image& onlyImage(const Scene& scene) {
  EXPECT_EQ(scene.images.size(), 1u);
  return scene.images.at(0);
}

void expectWhite(const Scene& scene, const std::string& warning) {
  const Image& img = onlyImage(scene);
  EXPECT_EQ(img.width, 1);
  EXPECT_EQ(img.height, 1);
  EXPECT_EQ(img.rgba, (std::vector<std::uint8_t>{255, 255, 255, 255}));
  EXPECT_TRUE(hasWarning(scene, warning)) << (scene.warnings.empty() ? "" : scene.warnings[0]);
}

TEST(LoaderImages, ForeignFormatsAreWhiteWithAWarningNamingThem) {
  const fs::path dir = scratch();
  const std::string ppm16 = "P6\n2048 2048\n65535\n" + std::string(64, '\x7f');
  const std::vector<std::pair<std::string, std::string>> foreign = {
      {ppm16, "not PNG or JPEG but a PNM/PPM/PGM image"},
      {"BM" + std::string(60, '\0'), "not PNG or JPEG but a BMP image"},
      {"GIF89a" + std::string(10, '\0'), "not PNG or JPEG but a GIF image"},
      {std::string("\0\0\x02", 3) + std::string(15, '\0'), "possibly a TGA image"},
  };
  for (const auto& [bytes, warning] : foreign) {
    save(dir, "image.bin", bytes);
    expectWhite(loadGltf(save(dir, "t.gltf", textured(triangle(dir), "image.bin"))), warning);
  }
}

TEST(LoaderImages, TruncatedPngAndJpegAreWhiteNeverPartlyDecoded) {
  const fs::path dir = scratch();
  std::vector<std::uint8_t> rgba(64 * 64 * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(i * 31);
  writePng((dir / "full.png").string(), 64, 64, rgba, "", 1);
  std::vector<unsigned char> png = readBytes(dir / "full.png");
  png.resize(png.size() / 2);
  writeBytes(dir / "half.png", png);
  expectWhite(loadGltf(save(dir, "p.gltf", textured(triangle(dir), "half.png"))),
              "a truncated or corrupt PNG");
  std::vector<unsigned char> jpeg = greyJpeg(256, 256);
  jpeg.resize(jpeg.size() / 3);
  writeBytes(dir / "third.jpg", jpeg);
  expectWhite(loadGltf(save(dir, "j.gltf", textured(triangle(dir), "third.jpg"))),
              "a truncated or corrupt JPEG");
}

TEST(LoaderImages, PngDecodesExactly) {
  const fs::path dir = scratch();
  std::vector<std::uint8_t> rgba(5 * 3 * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(i * 17 + 3);
  writePng((dir / "small.png").string(), 5, 3, rgba, "", 6);
  const Scene scene = loadGltf(save(dir, "t.gltf", textured(triangle(dir), "small.png")));
  const Image& img = onlyImage(scene);
  EXPECT_EQ(img.width, 5);
  EXPECT_EQ(img.height, 3);
  EXPECT_EQ(img.rgba, rgba);
}

// 8195 > 2 x 4096 gives a reduction of 4: 2049 columns, the last averaging the 3 source columns left.
TEST(LoaderImages, WidePngIsBoxFilteredAtAQuarter) {
  const fs::path dir = scratch();
  const int w = 8195, h = 6;
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgba[(std::size_t(y) * w + std::size_t(x)) * 4];
      p[0] = static_cast<std::uint8_t>(x % 256);
      p[1] = static_cast<std::uint8_t>(y * 40);
      p[2] = static_cast<std::uint8_t>((x / 4) % 2 ? 255 : 0);
      p[3] = 255;
    }
  }
  writePng((dir / "wide.png").string(), w, h, rgba, "", 1);
  const Scene scene = loadGltf(save(dir, "t.gltf", textured(triangle(dir), "wide.png")));
  const Image& img = onlyImage(scene);
  ASSERT_EQ(img.width, 2049);
  ASSERT_EQ(img.height, 2);  // rows 0-3, then the two left
  EXPECT_TRUE(hasWarning(scene, "is 8195x6; decoded at 1/4 size (2049x2)"));
  const auto at = [&](int x, int y, int c) {
    return int(img.rgba[(std::size_t(y) * 2049 + std::size_t(x)) * 4 + c]);
  };
  // Block 0: x 0..3, so R averages 1.5 (rounds to 2); G averages rows 0..3: 60; B is 0.
  EXPECT_EQ(at(0, 0, 0), 2);
  EXPECT_EQ(at(0, 0, 1), 60);
  EXPECT_EQ(at(0, 0, 2), 0);
  EXPECT_EQ(at(1, 0, 2), 255);
  // The second row of blocks averages rows 4 and 5: G = (160 + 200) / 2.
  EXPECT_EQ(at(0, 1, 1), 180);
  // Block 64 covers x 256..259, whose R is 0..3.
  EXPECT_EQ(at(64, 0, 0), 2);
  // The last block: x 8192..8194, R = 0, 1, 2 (8192 % 256 = 0) averages 1.
  EXPECT_EQ(at(2048, 0, 0), 1);
  EXPECT_EQ(at(2048, 1, 3), 255);
}

TEST(LoaderImages, JpegDecodesToItsGreyAndHugeOnesAtAReducedSize) {
  const fs::path dir = scratch();
  writeBytes(dir / "grey.jpg", greyJpeg(40, 24));
  const Scene smallScene = loadGltf(save(dir, "s.gltf", textured(triangle(dir), "grey.jpg")));
  const Image& small = onlyImage(smallScene);
  ASSERT_EQ(small.width, 40);
  ASSERT_EQ(small.height, 24);
  for (std::size_t i = 0; i < small.rgba.size(); ++i) ASSERT_EQ(small.rgba[i], i % 4 == 3 ? 255 : 128) << i;
  writeBytes(dir / "huge.jpg", greyJpeg(16384, 9000));
  const Scene scene = loadGltf(save(dir, "h.gltf", textured(triangle(dir), "huge.jpg")));
  const Image& huge = onlyImage(scene);
  EXPECT_EQ(huge.width, 4096);
  EXPECT_EQ(huge.height, 2250);
  EXPECT_EQ(huge.rgba[0], 128);
}

// ---- The budget ----------------------------------------------------------------------------------

TEST(LoaderBudget, TextureBytesAreCountedFromTheDeclaredSize) {
  const fs::path dir = scratch();
  LoadOptions options;
  options.budget.textureMB = 1;  // exactly a 512x512 RGBA image
  writePng((dir / "a.png").string(), 512, 512, std::vector<std::uint8_t>(512 * 512 * 4, 9), "", 1);
  writePng((dir / "b.png").string(), 513, 512, std::vector<std::uint8_t>(513 * 512 * 4, 9), "", 1);
  EXPECT_EQ(loadError(save(dir, "a.gltf", textured(triangle(dir), "a.png")), options), "");
  const std::string over = save(dir, "b.gltf", textured(triangle(dir), "b.png"));
  EXPECT_EQ(loadError(over, options)
                .find(over + ": the textures need 2 MB decoded (1 image, the largest image 0 (\"b.png\") "
                             "at 513x512), over the texture budget of 1 MB"),
            0u)
      << loadError(over, options);
}

// Nine images, each within the budget, together over it: refused before any is decoded, so even a file
// whose pixels would not decode is refused for its declared sizes.
TEST(LoaderBudget, TextureTotalIsCheckedBeforeAnyImageIsDecoded) {
  const fs::path dir = scratch();
  writePng((dir / "a.png").string(), 256, 256, std::vector<std::uint8_t>(256 * 256 * 4, 9), "", 1);
  std::vector<unsigned char> header = readBytes(dir / "a.png");
  header.resize(33);  // signature and IHDR only: decoding it would fail
  writeBytes(dir / "header.png", header);
  json model = textured(triangle(dir), "header.png");
  for (int i = 1; i < 9; ++i) model["images"].push_back({{"uri", "header.png"}});
  LoadOptions options;
  options.budget.textureMB = 2;  // 9 x 256 KB = 2.25 MB
  const std::string path = save(dir, "nine.gltf", model);
  EXPECT_NE(loadError(path, options).find("the textures need 3 MB decoded (9 images"), std::string::npos)
      << loadError(path, options);
  options.budget.textureMB = 3;
  const Scene scene = loadGltf(path, options);
  EXPECT_TRUE(hasWarning(scene, "image 8 (\"header.png\") could not be decoded (a truncated or corrupt PNG"));
}

/// `instances` nodes showing a mesh of one TRIANGLE_STRIP primitive of `stripIndices` indices.
json stripInstances(const fs::path& dir, int instances, int stripIndices) {
  json model = triangle(dir);
  std::vector<unsigned char> bin = readBytes(dir / "tri.bin");
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(stripIndices));
  for (int i = 0; i < stripIndices; ++i) indices[std::size_t(i)] = static_cast<std::uint8_t>(i % 3);
  append(bin, indices);
  writeBytes(dir / "tri.bin", bin);
  model["buffers"][0]["byteLength"] = bin.size();
  model["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", stripIndices}});
  model["accessors"].push_back(
      {{"bufferView", 2}, {"componentType", 5121}, {"count", stripIndices}, {"type", "SCALAR"}});
  model["meshes"][0]["primitives"][0]["indices"] = 2;
  model["meshes"][0]["primitives"][0]["mode"] = 5;
  model["nodes"] = json::array({json{{"children", json::array()}}});
  for (int i = 0; i < instances; ++i) {
    model["nodes"][0]["children"].push_back(i + 1);
    model["nodes"].push_back({{"mesh", 0}});
  }
  return model;
}

// A strip of 7 indices is 5 triangles; 4 instances draw 20 a frame but store 5 and 3 vertices.
TEST(LoaderBudget, EachDimensionIsCheckedAtItsLimit) {
  const fs::path dir = scratch();
  const std::string path = save(dir, "strip.gltf", stripInstances(dir, 4, 7));
  LoadOptions exact;
  exact.budget.vertices = 3;
  exact.budget.triangles = 5;
  exact.budget.drawnTriangles = 20;
  ASSERT_EQ(loadError(path, exact), "");
  LoadOptions o = exact;
  o.budget.vertices = 2;
  EXPECT_EQ(loadError(path, o),
            path +
                ": the meshes' vertex count (morphed copies included) 3 is over the budget of 2 "
                "(raise it with --max-vertices or the setting load.vertices)");
  o = exact;
  o.budget.triangles = 4;
  EXPECT_NE(loadError(path, o).find("triangle count (morphed copies included) 5 is over the budget of 4"),
            std::string::npos);
  o = exact;
  o.budget.drawnTriangles = 19;
  EXPECT_NE(
      loadError(path, o).find("triangles drawn a frame (every instance counted) 20 is over the budget of 19"),
      std::string::npos);
}

// Three nodes at weights of their own (two alike) make two morphed copies: 3 + 2 x 3 vertices.
TEST(LoaderBudget, MorphedCopiesCount) {
  const fs::path dir = scratch();
  json model = triangle(dir);
  model["accessors"].push_back({{"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  model["meshes"][0]["primitives"][0]["targets"] = json::parse(R"([{"POSITION": 2}])");
  model["meshes"][0]["weights"] = {0.0};
  model["nodes"] =
      json::parse(R"([{"mesh":0,"weights":[0.5]},{"mesh":0,"weights":[0.25]},{"mesh":0,"weights":[0.5]}])");
  model["scenes"] = json::parse(R"([{"nodes":[0,1,2]}])");
  const std::string path = save(dir, "morph.gltf", model);
  LoadOptions options;
  options.budget.vertices = 9;
  EXPECT_EQ(loadError(path, options), "");
  options.budget.vertices = 8;
  EXPECT_NE(loadError(path, options).find("vertex count (morphed copies included) 9 is over"),
            std::string::npos);
}

// ---- Out of memory -------------------------------------------------------------------------------

// In a child with its address space capped, 40 primitives sharing an implicit 64 MiB accessor (2.6 GB
// converted) run out of memory; the error says so and about how much was needed.
TEST(LoaderMemory, OutOfMemoryNamesTheFileAndTheNeed) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the cap allows";
#else
  const fs::path dir = scratch();
  json model = triangle(dir);
  model["accessors"][0] = {{"componentType", 5126}, {"count", (1 << 26) / 12}, {"type", "VEC3"}};
  json prims = json::array();
  for (int p = 0; p < 40; ++p) prims.push_back({{"attributes", {{"POSITION", 0}}}});
  model["meshes"][0]["primitives"] = prims;
  const std::string path = save(dir, "implicit.gltf", model);
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    long pages = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
      std::fclose(f);
    }
    const rlim_t cap = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE)) + (rlim_t(600) << 20);
    const rlimit limit{cap, cap};
    setrlimit(RLIMIT_AS, &limit);
    LoadOptions options;
    options.budget.vertices = 1 << 30;
    options.budget.triangles = 1 << 30;
    options.budget.drawnTriangles = 1 << 30;
    const std::string message = loadError(path, options);
    if (write(fds[1], message.data(), message.size()) < 0) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  std::string message;
  char buf[512];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) message.append(buf, std::size_t(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  const std::string prefix = path + ": out of memory while loading (about ";
  ASSERT_EQ(message.rfind(prefix, 0), 0u) << message;
  const long mb = std::stol(message.substr(prefix.size()));
  EXPECT_GT(mb, 2560) << message;  // 40 x 64 MiB of positions alone
  EXPECT_NE(message.find(" MB needed)"), std::string::npos) << message;
#endif
}

}  // namespace
}  // namespace lightlab
