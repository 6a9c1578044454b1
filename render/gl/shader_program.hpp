#pragma once
// Shader programs built from the embedded sources with feature #defines prepended.
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "gl_objects.hpp"

namespace lightlab {

/// A linked program with its uniform locations looked up once.
class ShaderProgram {
 public:
  /// Compiles `#version 330 core`, the defines, then each source of each stage in order.
  /// Throws std::logic_error with GL's log: a shader failing to build is a bug, not bad input. Every
  /// GL object made on the way is freed, whichever step fails.
  ShaderProgram(const std::vector<std::string_view>& vertexSources,
                const std::vector<std::string_view>& fragmentSources, const std::string& defines);
  void use() const { glUseProgram(m_program.id()); }
  /// -1 if the uniform is absent (compiled out in this variant).
  GLint uniform(const char* name);

 private:
  gl::Program m_program;
  std::unordered_map<std::string, GLint> m_uniforms;
};

}  // namespace lightlab
