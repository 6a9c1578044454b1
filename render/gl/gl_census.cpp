#include "gl_census.hpp"

#include <atomic>

namespace lightlab::gl {
namespace {

std::atomic<GLuint> g_highest{0};

// The GL question for each kind, in Kind order.
using IsFn = GLboolean (*)(GLuint);
const std::array<IsFn, kKinds> kIs = {
    [](GLuint n) { return glIsBuffer(n); },       [](GLuint n) { return glIsVertexArray(n); },
    [](GLuint n) { return glIsTexture(n); },      [](GLuint n) { return glIsFramebuffer(n); },
    [](GLuint n) { return glIsRenderbuffer(n); }, [](GLuint n) { return glIsQuery(n); },
    [](GLuint n) { return glIsProgram(n); },      [](GLuint n) { return glIsShader(n); }};

}  // namespace

const char* kindName(Kind kind) {
  static constexpr std::array<const char*, kKinds> kNames = {
      "buffer", "vertex array", "texture", "framebuffer", "renderbuffer", "query", "program", "shader"};
  return kNames[std::size_t(kind)];
}

void noteName(GLuint name) noexcept {
  GLuint seen = g_highest.load(std::memory_order_relaxed);
  while (name > seen && !g_highest.compare_exchange_weak(seen, name, std::memory_order_relaxed)) {
  }
}

std::size_t LiveObjects::total() const {
  std::size_t n = 0;
  for (const auto& kind : names) n += kind.size();
  return n;
}

std::string LiveObjects::describe() const {
  std::string out;
  for (std::size_t k = 0; k < kKinds; ++k) {
    const std::vector<GLuint>& list = names[k];
    if (list.empty()) continue;
    if (!out.empty()) out += ", ";
    out += std::to_string(list.size()) + " " + kindName(Kind(k)) + (list.size() == 1 ? "" : "s") + " (";
    for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + std::to_string(list[i]);
    out += ")";
  }
  return out.empty() ? "none" : out;
}

LiveObjects liveObjects() {
  glUseProgram(0);
  const GLuint last = g_highest.load(std::memory_order_relaxed) + 256;
  LiveObjects live;
  for (GLuint name = 1; name <= last; ++name)
    for (std::size_t k = 0; k < kKinds; ++k)
      if (kIs[k](name)) live.names[k].push_back(name);
  return live;
}

}  // namespace lightlab::gl
