#pragma once
// Move-only owners of GL object names; the only place glGen*/glCreate*/glDelete* are called.
#include <utility>

#include "gl.hpp"
#include "gl_census.hpp"

namespace lightlab::gl {

/// Tag for constructing an Object that owns nothing yet, as Magnum's NoCreate does.
struct NoCreateT {
  struct Init {};
  // Explicit, so `{}` never picks the tag by accident.
  constexpr explicit NoCreateT(Init) {}
};
inline constexpr NoCreateT NoCreate{NoCreateT::Init{}};

/// Owns one GL name; `Traits` says how to make and free it.
template <typename Traits>
class Object {
 public:
  Object() : m_id(Traits::create()) {}
  /// Owns nothing, like a moved-from object: no GL call, so it needs no context. Move a real one in.
  explicit Object(NoCreateT) noexcept {}
  /// Takes ownership of `adopted` (0 means nothing), e.g. a name given up by release().
  explicit Object(GLuint adopted) noexcept : m_id(adopted) {}
  ~Object() { reset(); }
  Object(Object&& o) noexcept : m_id(std::exchange(o.m_id, 0)) {}
  Object& operator=(Object&& o) noexcept {
    if (this != &o) {
      reset();
      m_id = std::exchange(o.m_id, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  /// 0 when it owns nothing.
  GLuint id() const { return m_id; }
  /// Gives up ownership without freeing: the caller now owns the returned name (0 if none).
  [[nodiscard]] GLuint release() noexcept { return std::exchange(m_id, 0); }
  void reset() {
    if (m_id != 0) Traits::destroy(m_id);
    m_id = 0;
  }

 private:
  GLuint m_id = 0;
};

#define LIGHTLAB_GL_TRAITS(Name, gen, del)          \
  struct Name##Traits {                             \
    static GLuint create() {                        \
      GLuint id = 0;                                \
      gen(1, &id);                                  \
      noteName(id);                                 \
      return id;                                    \
    }                                               \
    static void destroy(GLuint id) { del(1, &id); } \
  };                                                \
  using Name = Object<Name##Traits>;

LIGHTLAB_GL_TRAITS(Buffer, glGenBuffers, glDeleteBuffers)
LIGHTLAB_GL_TRAITS(VertexArray, glGenVertexArrays, glDeleteVertexArrays)
LIGHTLAB_GL_TRAITS(Texture, glGenTextures, glDeleteTextures)
LIGHTLAB_GL_TRAITS(Framebuffer, glGenFramebuffers, glDeleteFramebuffers)
LIGHTLAB_GL_TRAITS(Renderbuffer, glGenRenderbuffers, glDeleteRenderbuffers)
LIGHTLAB_GL_TRAITS(Query, glGenQueries, glDeleteQueries)
#undef LIGHTLAB_GL_TRAITS

struct ProgramTraits {
  static GLuint create() {
    const GLuint id = glCreateProgram();
    noteName(id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteProgram(id); }
};
using Program = Object<ProgramTraits>;

/// The stage is part of the type, so a shader name can never be mistaken for a stage enum.
template <GLenum kStage>
struct ShaderTraits {
  static GLuint create() {
    const GLuint id = glCreateShader(kStage);
    noteName(id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteShader(id); }
};
template <GLenum kStage>
using Shader = Object<ShaderTraits<kStage>>;
using VertexShader = Shader<GL_VERTEX_SHADER>;
using FragmentShader = Shader<GL_FRAGMENT_SHADER>;

}  // namespace lightlab::gl
