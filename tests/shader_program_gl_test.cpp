// ShaderProgram frees every GL object it makes, on success and on each way of failing, and says why it
// failed. Counted by name (glIsShader / glIsProgram) before and after.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "gl_names.hpp"
#include "gl_test_util.hpp"
#include "shader_program.hpp"

namespace lightlab {
namespace {

constexpr std::string_view kGoodVert = R"(
layout (location = 0) in vec3 Position;
void main() { gl_Position = vec4(Position, 1.0); }
)";
constexpr std::string_view kGoodFrag = R"(
out vec4 FragColor;
void main() { FragColor = vec4(1.0); }
)";
// Compiles alone, fails only at link time (no main).
constexpr std::string_view kVertWithoutMain = R"(
void notMain() {}
)";
constexpr std::string_view kBrokenFrag = R"(
out vec4 FragColor;
void main() { FragColor = vec4(undeclaredThing); }
)";
constexpr std::string_view kBrokenVert = R"(
void main() { gl_Position = vec4(undeclaredThing); }
)";

// The message of the std::logic_error the constructor throws, or "" if it does not throw.
std::string buildError(std::string_view vert, std::string_view frag, const std::string& defines) {
  try {
    ShaderProgram program({vert}, {frag}, defines);
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

class ShaderProgramGl : public ::testing::Test {
 protected:
  void SetUp() override {
    test::ensureContext();
    m_before = test::liveShadersAndPrograms();
  }
  void expectNothingLeft() {
    const auto after = test::liveShadersAndPrograms();
    EXPECT_EQ(after.first, m_before.first) << "shader objects left behind";
    EXPECT_EQ(after.second, m_before.second) << "program objects left behind";
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  std::pair<std::set<GLuint>, std::set<GLuint>> m_before;
};

TEST_F(ShaderProgramGl, BrokenFragmentShaderLeaksNeitherStage) {
  const std::string error = buildError(kGoodVert, kBrokenFrag, "#define SOME_FEATURE 1\n");
  EXPECT_EQ(error.rfind("fragment shader failed to compile:\n", 0), 0u) << error;
  EXPECT_NE(error.find("undeclaredThing"), std::string::npos) << "GL's log is missing: " << error;
  EXPECT_NE(error.find("defines:\n#define SOME_FEATURE 1\n"), std::string::npos) << error;
  expectNothingLeft();
}

TEST_F(ShaderProgramGl, BrokenVertexShaderLeaksNothing) {
  const std::string error = buildError(kBrokenVert, kGoodFrag, "");
  EXPECT_EQ(error.rfind("vertex shader failed to compile:\n", 0), 0u) << error;
  EXPECT_NE(error.find("undeclaredThing"), std::string::npos) << error;
  expectNothingLeft();
}

TEST_F(ShaderProgramGl, FailedLinkLeaksNeitherShadersNorProgram) {
  const std::string error = buildError(kVertWithoutMain, kGoodFrag, "");
  EXPECT_EQ(error.rfind("shader program failed to link:\n", 0), 0u) << error;
  EXPECT_NE(error.find("main"), std::string::npos) << error;
  expectNothingLeft();
}

TEST_F(ShaderProgramGl, LinkedProgramKeepsNoShaderObjectsAndFreesItself) {
  {
    ShaderProgram program({kGoodVert}, {kGoodFrag}, "");
    const auto during = test::liveShadersAndPrograms();
    EXPECT_EQ(during.first, m_before.first) << "shader objects outlive the link";
    EXPECT_EQ(during.second.size(), m_before.second.size() + 1);
  }
  expectNothingLeft();
}

}  // namespace
}  // namespace lightlab
