// The view modes are numbered twice, as lightlab::ViewMode and as the VIEW_* #defines of
// shaders/lighting_common.glsl (which the renderer embeds and compares VIEW_MODE, int(ViewMode), with).
// This checks both lists name the same modes with the same numbers, and that the shaders use no other.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "settings.hpp"

namespace lightlab {
namespace {

std::string readShader(const std::string& name) {
  std::ifstream in(std::string(LIGHTLAB_SOURCE_DIR) + "/shaders/" + name);
  EXPECT_TRUE(in) << name;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// VIEW_<NAME> -> value, from the #define lines.
std::map<std::string, std::string> glslViewModes(const std::string& source) {
  static const std::regex kDefine(R"(^[ \t]*#[ \t]*define[ \t]+VIEW_(\w+)[ \t]+(\S+))");
  std::map<std::string, std::string> modes;
  std::istringstream lines(source);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, kDefine)) {
      EXPECT_TRUE(modes.emplace(m[1], m[2]).second) << "VIEW_" << m[1] << " defined twice";
    }
  }
  return modes;
}

// Every ViewMode by its settings name, in enum order: toString gives "?" past the last one.
std::map<std::string, std::string> cppViewModes() {
  std::map<std::string, std::string> modes;
  for (int i = 0; i < 64; ++i) {
    const std::string name = toString(ViewMode(i));
    if (name == "?") break;
    ViewMode parsed{};
    EXPECT_TRUE(fromString(name, parsed) && parsed == ViewMode(i)) << name;
    modes[upper(name)] = std::to_string(i);
  }
  return modes;
}

TEST(ViewModes, GlslDefinesMatchTheEnum) {
  const std::map<std::string, std::string> cpp = cppViewModes();
  ASSERT_EQ(cpp.size(), 6u);  // combined, ambient, diffuse, cosine, normals, bands
  EXPECT_EQ(glslViewModes(readShader("lighting_common.glsl")), cpp);
}

TEST(ViewModes, ShadersUseOnlyTheDefinedModesAndLeaveTheChoiceToTheRenderer) {
  const std::map<std::string, std::string> defined = glslViewModes(readShader("lighting_common.glsl"));
  static const std::regex kUse(R"(\bVIEW_(\w+))");
  for (const char* file : {"lighting_common.glsl", "lighting.vert", "lighting.frag", "relight.frag"}) {
    const std::string source = readShader(file);
    if (std::string(file) != "lighting_common.glsl") {
      EXPECT_TRUE(glslViewModes(source).empty()) << file << " defines view modes of its own";
    }
    for (auto it = std::sregex_iterator(source.begin(), source.end(), kUse); it != std::sregex_iterator();
         ++it) {
      const std::string name = (*it)[1];
      EXPECT_TRUE(name == "MODE" || defined.count(name)) << file << " uses undefined VIEW_" << name;
    }
  }
  EXPECT_EQ(defined.count("MODE"), 0u) << "VIEW_MODE is the renderer's to define, per variant";
}

}  // namespace
}  // namespace lightlab
