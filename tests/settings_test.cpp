#include "settings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "error.hpp"
#include "png_io.hpp"
#include "settings_schema.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

std::string outPath(const std::string& name) {
  return test::outputPath("settings", name);
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Every field away from its default, with values that are not exact in binary.
Settings nonDefault() {
  Settings s;
  s.light.color = {0.9f, 0.7f, 0.3f};
  s.light.ambientIntensity = 0.23f;
  s.light.direction = {0.1f, -0.7f, -0.3f};
  s.light.diffuseIntensity = 1.7f;
  s.wireframe = true;
  s.normals.mode = NormalMode::Vertex;
  s.normals.weighting = Weighting::Max;
  s.normals.weld = true;
  s.normals.creaseDeg = 42.5f;
  s.shading = Shading::Vertex;
  s.normalMatrix = NormalMatrixMode::World;
  s.view = ViewMode::Cosine;
  s.arrows.show = true;
  s.arrows.length = 0.037f;
  s.arrows.maxArrows = 777;
  s.arrows.widthPx = 3.3f;
  s.arrows.heads = false;
  s.arrows.color = {0.1f, 0.2f, 0.3f};
  s.camera.automatic = false;
  s.camera.eye = {1.5f, 2.25f, -3.1f};
  s.camera.target = {0.1f, 0.2f, 0.3f};
  s.camera.up = {0.0f, 0.0f, 1.0f};
  s.camera.fovDeg = 33.3f;
  s.output.width = 641;
  s.output.height = 479;
  s.output.msaa = 8;
  s.output.background = {0.2f, 0.3f, 0.4f, 0.5f};
  s.output.srgb = true;
  s.output.pngCompression = 7;
  s.load.textureMB = 2048;
  s.load.vertices = 30000000;
  s.load.triangles = 40000000;
  s.load.drawnTriangles = 50000000;
  return s;
}

// Expects settingsFromJson to throw an Error that starts with the source and mentions `needle`.
void expectError(const std::string& json, const std::string& needle, const Settings& base = {}) {
  const std::string source = "test.json";
  try {
    settingsFromJson(json, source, base);
    FAIL() << "no error for " << json;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(source + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
  }
}

TEST(Settings, RoundTripIsExact) {
  const Settings s = nonDefault();
  ASSERT_NE(s, Settings{});
  EXPECT_NO_THROW(validateSettings(s, "s"));
  const std::string json = settingsToJson(s);
  EXPECT_EQ(settingsFromJson(json, "roundtrip"), s);
  // Over a different base too: every field is written, so nothing of the base survives.
  Settings other = Settings{};
  other.light.diffuseIntensity = 0.5f;
  EXPECT_EQ(settingsFromJson(json, "roundtrip", other), s);
  EXPECT_EQ(settingsFromJson(settingsToJson(Settings{}), "defaults"), Settings{});
}

TEST(Settings, JsonShape) {
  const auto j = nlohmann::json::parse(settingsToJson(nonDefault()));
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("normals").at("mode"), "vertex");
  EXPECT_EQ(j.at("normals").at("weighting"), "max");
  EXPECT_EQ(j.at("shading"), "vertex");
  EXPECT_EQ(j.at("normalMatrix"), "world");
  EXPECT_EQ(j.at("view"), "cosine");
  EXPECT_EQ(j.at("light").at("direction").size(), 3u);
  EXPECT_EQ(j.at("output").at("background").size(), 4u);
  // Shortest digits: a float's decimal form, not its double expansion.
  EXPECT_NE(settingsToJson(Settings{}).find("\"ambientIntensity\": 0.1,"), std::string::npos);
}

TEST(Settings, PartialJsonKeepsBase) {
  const Settings base = nonDefault();
  const Settings s =
      settingsFromJson(R"({"light": {"diffuseIntensity": 0.25}, "view": "normals"})", "p", base);
  Settings expected = base;
  expected.light.diffuseIntensity = 0.25f;
  expected.view = ViewMode::Normals;
  EXPECT_EQ(s, expected);
  EXPECT_EQ(settingsFromJson("{}", "empty", base), base);
}

TEST(Settings, MalformedJson) {
  expectError(R"({"light": )", "invalid JSON");
}
TEST(Settings, NotAnObject) {
  expectError("[1, 2]", "expected a JSON object");
}
TEST(Settings, WrongType) {
  expectError(R"({"light": {"direction": [1, 2]}})", "light.direction: expected 3 numbers");
  expectError(R"({"light": {"direction": "up"}})", "light.direction: expected 3 numbers");
  expectError(R"({"light": {"ambientIntensity": "0.1"}})", "light.ambientIntensity: expected a number");
  expectError(R"({"output": {"width": 640.5}})", "output.width: expected an integer");
  expectError(R"({"normals": {"weld": 1}})", "normals.weld: expected true or false");
  expectError(R"({"camera": 3})", "camera: expected an object");
}
TEST(Settings, UnknownEnumName) {
  expectError(R"({"normals": {"mode": "smooth"}})", "normals.mode: unknown value \"smooth\"");
  expectError(R"({"view": "depth"})", "view: unknown value");
}
TEST(Settings, UnknownKeyIsNamed) {
  expectError(R"({"light": {"colour": [1, 1, 1]}})", "light.colour: unknown key");
  expectError(R"({"lights": {}})", "lights: unknown key");
}
TEST(Settings, UnsupportedVersion) {
  expectError(R"({"version": 2})", "version: unsupported version 2");
}
TEST(Settings, ZeroDirection) {
  expectError(R"({"light": {"direction": [0, 0, 0]}})", "light direction must be a non-zero finite vector");
}
TEST(Settings, OverflowingNumbers) {
  expectError(R"({"light": {"direction": [1e999, 0, 0]}})", "");  // overflows double while parsing
  expectError(R"({"light": {"direction": [1e39, 0, 0]}})", "light.direction[0]");  // overflows float
  expectError(R"({"light": {"ambientIntensity": -1e300}})", "light.ambientIntensity");
}
TEST(Settings, OutOfRangeValues) {
  expectError(R"({"light": {"diffuseIntensity": 11}})", "light.diffuseIntensity");
  expectError(R"({"light": {"ambientIntensity": -0.5}})", "light.ambientIntensity");
  expectError(R"({"light": {"color": [1, -1, 1]}})", "light.color");
  expectError(R"({"output": {"width": 0}})", "output size");
  expectError(R"({"output": {"height": 65537}})", "output size");
  expectError(R"({"output": {"msaa": 3}})", "output.msaa");
  expectError(R"({"output": {"pngCompression": 10}})", "output.pngCompression");
  expectError(R"({"output": {"background": [0, 0, 0, 2]}})", "output.background");
  expectError(R"({"normals": {"creaseDeg": 181}})", "normals.creaseDeg");
  expectError(R"({"arrows": {"length": -1}})", "arrows.length");
  expectError(R"({"arrows": {"widthPx": 0.5}})", "arrows.widthPx");
  expectError(R"({"arrows": {"maxArrows": -1}})", "arrows.maxArrows");
  expectError(R"({"camera": {"fovDeg": 179}})", "camera.fovDeg");
  expectError(R"({"camera": {"fovDeg": 1}})", "camera.fovDeg");
  expectError(R"({"output": {"width": 99999999999}})", "output.width: integer out of range");
}
TEST(Settings, CameraGeometryOnlyCheckedWhenManual) {
  const std::string same = R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})";
  EXPECT_NO_THROW(settingsFromJson(same, "auto"));  // automatic ignores eye and target
  expectError(R"({"camera": {"automatic": false, "eye": [1, 2, 3], "target": [1, 2, 3]}})", "camera.eye");
  expectError(R"({"camera": {"automatic": false, "eye": [0, 5, 0], "target": [0, 0, 0]}})",
              "camera.up must not be parallel");
  expectError(R"({"camera": {"automatic": false, "up": [0, 0, 0]}})", "camera.up");
}

// What LightLab wrote for the defaults before the schema drove the writer: key order, number forms and
// layout are part of every PNG's settings chunk.
TEST(Settings, DefaultJsonTextIsUnchanged) {
  const std::string expected = R"({
  "version": 1,
  "light": {
    "color": [1.0, 1.0, 1.0],
    "ambientIntensity": 0.1,
    "direction": [1.0, 0.0, 0.0],
    "diffuseIntensity": 0.8
  },
  "normals": {
    "mode": "file",
    "weighting": "uniform",
    "weld": false,
    "creaseDeg": 180.0
  },
  "shading": "fragment",
  "normalMatrix": "inverse-transpose",
  "view": "combined",
  "arrows": {
    "show": false,
    "length": 0.0,
    "color": [1.0, 0.85, 0.1]
  },
  "camera": {
    "automatic": true,
    "eye": [0.0, 0.0, 3.0],
    "target": [0.0, 0.0, 0.0],
    "up": [0.0, 1.0, 0.0],
    "fovDeg": 45.0
  },
  "output": {
    "width": 1280,
    "height": 720,
    "msaa": 0,
    "background": [0.0, 0.0, 0.0, 1.0],
    "srgb": false,
    "pngCompression": 1
  }
}
)";
  EXPECT_EQ(settingsToJson(Settings{}), expected);
}

// The golden PNGs were written before the schema; reading their chunks and writing them again must give
// the very same text, so they re-render from their own settings.
TEST(Settings, GoldenPngChunksAreWrittenBackIdentically) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(LIGHTLAB_GOLDEN_DIR)) {
    if (entry.path().extension() != ".png") continue;
    const std::string json = readPngSettings(entry.path().string());
    ASSERT_FALSE(json.empty()) << entry.path();
    EXPECT_EQ(settingsToJson(settingsFromJson(json, entry.path().string())), json) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

// Copying every row from one Settings to another copies all of it: no field is missing from the schema
// and no two rows reach the same member.
TEST(SettingsSchema, CoversEveryField) {
  const Settings from = nonDefault();
  Settings to;
  for (const SettingField& f : settingsSchema()) copyField(f, from, to);
  EXPECT_EQ(to, from);
  for (const SettingField& f : settingsSchema()) {
    Settings one;
    copyField(f, from, one);
    EXPECT_NE(one, Settings{}) << f.path << " copies nothing";
    EXPECT_NE(fieldText(f, one), fieldText(f, Settings{})) << f.path;
  }
}

TEST(SettingsSchema, FlagsAreUniqueAndTextsReadBack) {
  std::vector<std::string> flags;
  for (const SettingField& f : settingsSchema()) {
    if (!f.flag) continue;
    EXPECT_EQ(std::string(f.flag).rfind("--", 0), 0u) << f.path;
    EXPECT_EQ(std::count(flags.begin(), flags.end(), f.flag), 0) << f.flag;
    flags.push_back(f.flag);
  }
  const auto& schema = settingsSchema();
  auto row = [&schema](const std::string& path) {
    return *std::find_if(schema.begin(), schema.end(), [&](const SettingField& f) { return f.path == path; });
  };
  EXPECT_EQ(fieldText(row("light.direction"), Settings{}), "1,0,0");
  EXPECT_EQ(fieldText(row("arrows.color"), Settings{}), "1,0.85,0.1");
  EXPECT_EQ(fieldText(row("light.ambientIntensity"), Settings{}), "0.1");
  EXPECT_EQ(fieldText(row("normalMatrix"), Settings{}), "inverse-transpose");
  EXPECT_EQ(fieldText(row("output.msaa"), nonDefault()), "8");
  EXPECT_EQ(std::string(row("light.ambientIntensity").flag), "--ambient");
}

// The messages as they were before validation was driven by the schema.
TEST(Settings, ValidationMessagesAreUnchanged) {
  auto message = [](const std::string& json) {
    try {
      settingsFromJson(json, "m");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"light": {"ambientIntensity": -0.5}})"),
            "m: light.ambientIntensity must be between 0 and 10 (got -0.5)");
  EXPECT_EQ(message(R"({"light": {"color": [1, -1, 1]}})"), "m: light.color must be finite and not negative");
  EXPECT_EQ(message(R"({"light": {"direction": [0, 0, 0]}})"),
            "m: light direction must be a non-zero finite vector");
  EXPECT_EQ(message(R"({"normals": {"creaseDeg": 181}})"),
            "m: normals.creaseDeg must be between 0 and 180 (got 181)");
  EXPECT_EQ(message(R"({"arrows": {"length": -1}})"), "m: arrows.length must be between 0 and 100 (got -1)");
  EXPECT_EQ(message(R"({"camera": {"fovDeg": 179}})"),
            "m: camera.fovDeg must be between 1 and 179 degrees (got 179)");
  EXPECT_EQ(message(R"({"output": {"width": 0}})"), "m: output size must be 1..16384 per side (got 0x720)");
  EXPECT_EQ(message(R"({"output": {"height": 16385}})"),
            "m: output size must be 1..16384 per side (got 1280x16385)");
  EXPECT_EQ(message(R"({"output": {"msaa": 3}})"), "m: output.msaa must be 0, 1, 2, 4, 8 or 16 (got 3)");
  EXPECT_EQ(message(R"({"output": {"background": [0, 0, 0, 2]}})"),
            "m: output.background must be finite, not negative, with alpha at most 1");
  EXPECT_EQ(message(R"({"output": {"pngCompression": 10}})"),
            "m: output.pngCompression must be 0-9 (got 10)");
  EXPECT_EQ(message(R"({"lights": {}})"),
            "m: lights: unknown key (expected one of version, light, normals, shading, normalMatrix, view, "
            "wireframe, arrows, camera, output, load)");
  EXPECT_EQ(message(R"({"light": {"colour": [1, 1, 1]}})"),
            "m: light.colour: unknown key (expected one of color, ambientIntensity, direction, "
            "diffuseIntensity)");
  EXPECT_EQ(message(R"({"shading": 1})"), "m: shading: expected a string (one of fragment, vertex)");
  EXPECT_EQ(message(R"({"view": "depth"})"),
            "m: view: unknown value \"depth\" (expected one of combined, ambient, diffuse, cosine, normals, bands)");
}

TEST(Settings, EveryTruncationIsAnError) {
  const std::string json = settingsToJson(nonDefault());
  // Stops before dropping only the final newline, which leaves the JSON complete.
  for (std::size_t n = 0; n + 1 < json.size(); ++n) {
    EXPECT_THROW(settingsFromJson(json.substr(0, n), "cut"), Error) << n;
  }
}

TEST(Settings, ValidateRejectsNonFinite) {
  Settings s;
  s.light.direction = {std::numeric_limits<float>::quiet_NaN(), 0.0f, 1.0f};
  EXPECT_THROW(validateSettings(s, "x"), Error);
  s = Settings{};
  s.light.direction = {std::numeric_limits<float>::infinity(), 0.0f, 0.0f};
  EXPECT_THROW(validateSettings(s, "x"), Error);
  s = Settings{};
  s.light.diffuseIntensity = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(validateSettings(s, "x"), Error);
  s = Settings{};
  s.output.background.x = std::numeric_limits<float>::infinity();
  EXPECT_THROW(validateSettings(s, "x"), Error);
}

TEST(Settings, EnumNamesRoundTrip) {
  for (auto v : {NormalMode::File, NormalMode::Face, NormalMode::Vertex}) {
    NormalMode out{};
    ASSERT_TRUE(fromString(toString(v), out));
    EXPECT_EQ(out, v);
  }
  for (auto v : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    Weighting out{};
    ASSERT_TRUE(fromString(toString(v), out));
    EXPECT_EQ(out, v);
  }
  for (auto v : {Shading::Fragment, Shading::Vertex}) {
    Shading out{};
    ASSERT_TRUE(fromString(toString(v), out));
    EXPECT_EQ(out, v);
  }
  for (auto v : {NormalMatrixMode::InverseTranspose, NormalMatrixMode::World}) {
    NormalMatrixMode out{};
    ASSERT_TRUE(fromString(toString(v), out));
    EXPECT_EQ(out, v);
  }
  for (auto v :
       {ViewMode::Combined, ViewMode::Ambient, ViewMode::Diffuse, ViewMode::Cosine, ViewMode::Normals}) {
    ViewMode out{};
    ASSERT_TRUE(fromString(toString(v), out));
    EXPECT_EQ(out, v);
  }
  EXPECT_STREQ(toString(NormalMatrixMode::InverseTranspose), "inverse-transpose");
  ViewMode v = ViewMode::Combined;
  EXPECT_FALSE(fromString("Combined", v));  // names are case-sensitive, like the JSON
  EXPECT_FALSE(fromString("", v));
}

TEST(Settings, LoadJsonFile) {
  const std::string path = outPath("s.json");
  writeText(path, settingsToJson(nonDefault()));
  EXPECT_EQ(loadSettingsFile(path), nonDefault());
}

TEST(Settings, LoadFromLightLabPng) {
  const std::string path = outPath("render.png");
  const Settings s = nonDefault();
  writePng(path, 3, 2, std::vector<std::uint8_t>(3 * 2 * 4, 128), settingsToJson(s), 1);
  EXPECT_EQ(loadSettingsFile(path), s);
}

// Expects loadSettingsFile(path) to fail with a message starting with the path and holding `needle`.
void expectLoadError(const std::string& path, const std::string& needle) {
  try {
    loadSettingsFile(path);
    FAIL() << "no error for " << path;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(Settings, LoadErrors) {
  expectLoadError(outPath("missing.json"), "not found");
  expectLoadError(outPath(""), "not a regular file");  // the directory itself

  const std::string plain = outPath("plain.png");
  writePng(plain, 2, 2, std::vector<std::uint8_t>(16, 0), "", 1);
  expectLoadError(plain, "no LightLab settings in this PNG");

  const std::string bad = outPath("bad.json");
  writeText(bad, R"({"shading": "flat"})");
  expectLoadError(bad, "shading: unknown value");

  const std::string big = outPath("big.json");
  {
    std::ofstream out(big, std::ios::binary | std::ios::trunc);
    out << "{}";
    out.seekp((16 << 20) + 1);
    out << ' ';
  }
  expectLoadError(big, "larger than 16 MiB");
  fs::remove(big);
}

TEST(Settings, DuplicateKeysAreErrorsNamingTheKey) {
  expectError(R"({"light": {"ambientIntensity": 0.1, "ambientIntensity": 0.3}})",
              "light.ambientIntensity: duplicate key");
  expectError(R"({"view": "normals", "shading": "vertex", "view": "combined"})", "view: duplicate key");
  expectError(R"({"version": 1, "version": 1})", "version: duplicate key");
  // Before the unknown-key check: a repeated unknown key is still reported as repeated.
  expectError(R"({"camera": {"eye": [0, 0, 3], "typo": 1, "typo": 2}})", "camera.typo: duplicate key");
  // The same name in two objects is no duplicate.
  const Settings s =
      settingsFromJson(R"({"light": {"color": [1, 0, 0]}, "arrows": {"color": [0, 1, 0]}})", "m");
  EXPECT_EQ(s.light.color, glm::vec3(1, 0, 0));
  EXPECT_EQ(s.arrows.color, glm::vec3(0, 1, 0));
}

TEST(Settings, StringsFromTheFileAreEscapedInMessages) {
  // A key or a value holding a newline, an escape sequence or a NUL stays on the error's one line.
  expectError("{\"light\": {\"ambient\\nIntensity\": 1}}", "light.\"ambient\\nIntensity\": unknown key");
  expectError("{\"view\": \"\\u001b[2Jnormals\"}", "view: unknown value \"\\x1b[2Jnormals\"");
  expectError("{\"shading\": \"a\\u0000b\"}", "shading: unknown value \"a\\x00b\" (expected one of");
  expectError("{\"x\\ny\": 1, \"x\\ny\": 2}", "\"x\\ny\": duplicate key");
  const std::string longValue(100000, 'v');
  try {
    settingsFromJson(R"({"view": ")" + longValue + R"("})", "m");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_LT(what.size(), 400u) << what;
    EXPECT_NE(what.find("(100000 bytes)"), std::string::npos) << what;
  }
}

TEST(Settings, ASizeBeyondWhatRendersIsRefusedNamingTheFile) {
  const std::string path = outPath("huge_size.json");
  writeText(path, R"({"output": {"width": 20000, "height": 100}})");
  expectLoadError(path, "output size must be 1..16384 per side (got 20000x100)");
}

}  // namespace
}  // namespace lightlab
