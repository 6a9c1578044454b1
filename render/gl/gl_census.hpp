#pragma once
// A census of the GL objects alive in the current context, taken from GL itself (glIsBuffer, glIsTexture,
// ...): what the tests check at teardown, since LeakSanitizer cannot tell a leaked GL object from the
// driver's own allocations.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "gl.hpp"

namespace lightlab::gl {

/// The kinds of object the owners in gl_objects.hpp make.
enum class Kind { Buffer, VertexArray, Texture, Framebuffer, Renderbuffer, Query, Program, Shader };
inline constexpr std::size_t kKinds = 8;
const char* kindName(Kind kind);

/// Called by the owners with each name GL hands out: the census scans up to the highest one.
void noteName(GLuint name) noexcept;

/// The names of each kind alive in the current context, in ascending order.
struct LiveObjects {
  std::array<std::vector<GLuint>, kKinds> names;
  const std::vector<GLuint>& of(Kind kind) const { return names[std::size_t(kind)]; }
  std::size_t total() const;
  /// "2 textures (3, 7), 1 buffer (4)"; "none" when empty.
  std::string describe() const;
  bool operator==(const LiveObjects&) const = default;
};

/// Asks GL about every name from 1 to 256 past the highest an owner was handed, so names the driver
/// reuses and names it counts up are both covered. An object exists in GL from its first bind (shaders
/// and programs from creation); a name generated and never bound is no object and is not counted. The
/// current program is unbound first: a program deleted while in use stays alive until then.
LiveObjects liveObjects();

}  // namespace lightlab::gl
