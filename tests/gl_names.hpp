#pragma once
// Which shader and program names are alive in the current context, for the leak tests.
#include <set>
#include <utility>

#include "gl.hpp"

namespace lightlab::test {

/// The names for which glIsShader / glIsProgram hold. Scans past the next name GL would hand out, so
/// every object made since an earlier call shows up whether the driver reuses names or counts up.
inline std::pair<std::set<GLuint>, std::set<GLuint>> liveShadersAndPrograms() {
  const GLuint probe = glCreateShader(GL_VERTEX_SHADER);
  glDeleteShader(probe);
  std::set<GLuint> shaders, programs;
  for (GLuint name = 1; name < probe + 256; ++name) {
    if (glIsShader(name)) shaders.insert(name);
    if (glIsProgram(name)) programs.insert(name);
  }
  return {shaders, programs};
}

}  // namespace lightlab::test
