#include "shader_program.hpp"

#include <stdexcept>

namespace lightlab {
namespace {

GLuint compile(GLenum stage, const std::vector<std::string_view>& sources, const std::string& defines) {
  std::vector<const char*> parts;
  std::vector<GLint> lengths;
  static const std::string_view kHeader = "#version 330 core\n";
  parts.push_back(kHeader.data());
  lengths.push_back(GLint(kHeader.size()));
  parts.push_back(defines.data());
  lengths.push_back(GLint(defines.size()));
  for (std::string_view s : sources) {
    parts.push_back(s.data());
    lengths.push_back(GLint(s.size()));
  }
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, GLsizei(parts.size()), parts.data(), lengths.data());
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::logic_error(std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                           " shader failed to compile:\n" + log + "\ndefines:\n" + defines);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::vector<std::string_view>& vertexSources,
                             const std::vector<std::string_view>& fragmentSources,
                             const std::string& defines) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertexSources, defines);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragmentSources, defines);
  glAttachShader(m_program.id(), vs);
  glAttachShader(m_program.id(), fs);
  glLinkProgram(m_program.id());
  glDeleteShader(vs);  // flagged for deletion; freed with the program
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(m_program.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetProgramInfoLog(m_program.id(), sizeof log, nullptr, log);
    throw std::logic_error(std::string("shader program failed to link:\n") + log);
  }
}

GLint ShaderProgram::uniform(const char* name) {
  auto it = m_uniforms.find(name);
  if (it == m_uniforms.end()) it = m_uniforms.emplace(name, glGetUniformLocation(m_program.id(), name)).first;
  return it->second;
}

}  // namespace lightlab
