// setLight, the one way the light reaches a program (the lighting pass and the relight pass): each of
// the light's values lands in its own uniform (read back from GL), and a variant that compiles some of
// them out still gets the rest.
#include <gtest/gtest.h>

#include "gl_test_util.hpp"
#include "light_uniforms.hpp"
#include "renderer_gpu.hpp"
#include "shader_program.hpp"

namespace lightlab::detail {
namespace {

GLuint currentProgram() {
  GLint id = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &id);
  return GLuint(id);
}

glm::vec3 read3(GLint location) {
  glm::vec3 v(-1.0f);
  glGetUniformfv(currentProgram(), location, &v[0]);
  return v;
}

float read1(GLint location) {
  float v = -1.0f;
  glGetUniformfv(currentProgram(), location, &v);
  return v;
}

TEST(LightUniforms, EachValueLandsInItsOwnUniform) {
  test::ensureContext();
  DirectionalLight light;
  light.color = {0.25f, 0.5f, 0.75f};
  light.ambientIntensity = 0.125f;
  light.diffuseIntensity = 0.875f;
  light.direction = {9.0f, 9.0f, 9.0f};  // not what is set: the caller's normalized direction is
  const glm::vec3 direction(0.0f, 0.6f, -0.8f);
  Variant combined;
  LightingProgram slot;
  buildLightingProgram(slot, combined);
  slot.program->use();
  setLight(slot.light, light, direction);
  for (GLint location : {slot.light.color, slot.light.ambient, slot.light.diffuse, slot.light.direction})
    ASSERT_NE(location, -1);
  EXPECT_EQ(read3(slot.light.color), light.color);
  EXPECT_EQ(read1(slot.light.ambient), light.ambientIntensity);
  EXPECT_EQ(read1(slot.light.diffuse), light.diffuseIntensity);
  EXPECT_EQ(read3(slot.light.direction), direction);

  // The ambient view reads no normal: its program keeps only the colour and the ambient, and setting
  // the absent ones (-1) is no error.
  Variant ambient;
  ambient.view = ViewMode::Ambient;
  ambient.noNormals = true;
  LightingProgram flat;
  buildLightingProgram(flat, ambient);
  flat.program->use();
  setLight(flat.light, light, direction);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  ASSERT_NE(flat.light.color, -1);
  ASSERT_NE(flat.light.ambient, -1);
  EXPECT_EQ(read3(flat.light.color), light.color);
  EXPECT_EQ(read1(flat.light.ambient), light.ambientIntensity);
  glUseProgram(0);
}

}  // namespace
}  // namespace lightlab::detail
