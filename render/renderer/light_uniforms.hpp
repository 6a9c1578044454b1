#pragma once
// The directional light's uniforms (gDirectionalLight, lighting_common.glsl): located once when a
// program is built and set by one function, for the lighting pass and the relight pass alike.
#include <glm/glm.hpp>

#include "gl.hpp"
#include "settings.hpp"

namespace lightlab {

class ShaderProgram;

/// Where a program keeps the light; -1 for a uniform its variant compiles out.
struct LightUniforms {
  GLint color = -1, ambient = -1, diffuse = -1, direction = -1;
};

/// Looks the light's uniforms up in `program`, once (not per draw).
LightUniforms lightUniforms(ShaderProgram& program);

/// Sets the light on the program in use: colour and intensities from `light`, and `direction`, the
/// unit direction the light travels this frame (the caller's: normalized, perhaps following the camera).
void setLight(const LightUniforms& uniforms, const DirectionalLight& light, const glm::vec3& direction);

}  // namespace lightlab
