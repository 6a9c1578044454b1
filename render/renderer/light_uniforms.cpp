#include "light_uniforms.hpp"

#include "shader_program.hpp"

namespace lightlab {

LightUniforms lightUniforms(ShaderProgram& program) {
  LightUniforms u;
  u.color = program.uniform("gDirectionalLight.Color");
  u.ambient = program.uniform("gDirectionalLight.AmbientIntensity");
  u.diffuse = program.uniform("gDirectionalLight.DiffuseIntensity");
  u.direction = program.uniform("gDirectionalLight.Direction");
  return u;
}

void setLight(const LightUniforms& uniforms, const DirectionalLight& light, const glm::vec3& direction) {
  glUniform3fv(uniforms.color, 1, &light.color[0]);
  glUniform1f(uniforms.ambient, light.ambientIntensity);
  glUniform1f(uniforms.diffuse, light.diffuseIntensity);
  glUniform3fv(uniforms.direction, 1, &direction[0]);
}

}  // namespace lightlab
