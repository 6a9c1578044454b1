#include "shader_program.hpp"

#include <stdexcept>

namespace lightlab {
namespace {

// Owned from its creation, so a failed compile frees it, and a failure later (the other stage, the
// link) frees it too as the exception unwinds.
template <GLenum kStage>
gl::Shader<kStage> compile(const std::vector<std::string_view>& sources, const std::string& defines) {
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
  gl::Shader<kStage> shader;
  glShaderSource(shader.id(), GLsizei(parts.size()), parts.data(), lengths.data());
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    glGetShaderInfoLog(shader.id(), sizeof log, nullptr, log);
    throw std::logic_error(std::string(kStage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                           " shader failed to compile:\n" + log + "\ndefines:\n" + defines);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::vector<std::string_view>& vertexSources,
                             const std::vector<std::string_view>& fragmentSources, const std::string& defines)
    : m_program(gl::NoCreate) {
  const gl::VertexShader vs = compile<GL_VERTEX_SHADER>(vertexSources, defines);
  const gl::FragmentShader fs = compile<GL_FRAGMENT_SHADER>(fragmentSources, defines);
  m_program = gl::Program();  // only once both stages compiled: a failed compile creates no program
  glAttachShader(m_program.id(), vs.id());
  glAttachShader(m_program.id(), fs.id());
  glLinkProgram(m_program.id());
  // The linked program no longer needs them; detached, they are freed with vs and fs below instead of
  // living as long as the program.
  glDetachShader(m_program.id(), vs.id());
  glDetachShader(m_program.id(), fs.id());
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
