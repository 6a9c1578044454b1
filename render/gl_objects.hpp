#pragma once
// Move-only owners of GL object names; the only place glGen*/glDelete* are called.
#include <utility>

#include "gl.hpp"

namespace lightlab::gl {

/// Owns one GL name; `Traits` says how to make and free it.
template <typename Traits>
class Object {
 public:
  Object() : m_id(Traits::create()) {}
  explicit Object(GLuint adopted) : m_id(adopted) {}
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
  GLuint id() const { return m_id; }
  void reset() {
    if (m_id != 0) Traits::destroy(m_id);
    m_id = 0;
  }

 private:
  GLuint m_id = 0;
};

#define LIGHTLAB_GL_TRAITS(Name, gen, del)                  \
  struct Name##Traits {                                     \
    static GLuint create() {                                \
      GLuint id = 0;                                        \
      gen(1, &id);                                          \
      return id;                                            \
    }                                                       \
    static void destroy(GLuint id) { del(1, &id); }         \
  };                                                        \
  using Name = Object<Name##Traits>;

LIGHTLAB_GL_TRAITS(Buffer, glGenBuffers, glDeleteBuffers)
LIGHTLAB_GL_TRAITS(VertexArray, glGenVertexArrays, glDeleteVertexArrays)
LIGHTLAB_GL_TRAITS(Texture, glGenTextures, glDeleteTextures)
LIGHTLAB_GL_TRAITS(Framebuffer, glGenFramebuffers, glDeleteFramebuffers)
LIGHTLAB_GL_TRAITS(Renderbuffer, glGenRenderbuffers, glDeleteRenderbuffers)
LIGHTLAB_GL_TRAITS(Query, glGenQueries, glDeleteQueries)
#undef LIGHTLAB_GL_TRAITS

struct ProgramTraits {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint id) { glDeleteProgram(id); }
};
using Program = Object<ProgramTraits>;

}  // namespace lightlab::gl
