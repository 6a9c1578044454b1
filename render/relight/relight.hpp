#pragma once
// The cached per-pixel targets one rasterisation leaves (world normal, surface colour with coverage,
// depth) and the full-screen pass that shades from them: a light-only change redraws no geometry.
#include <glm/glm.hpp>
#include <memory>
#include <unordered_map>

#include "gl_objects.hpp"
#include "light_uniforms.hpp"
#include "render_target.hpp"
#include "settings.hpp"

namespace lightlab {

class ShaderProgram;

/// The renderer's own framebuffer: the current mode's normal RGBA16F (attachment 0), surface RGBA8 or
/// RGBA16F under sRGB (attachment 1, alpha = coverage), the face normal RGBA16F (attachment 2), the
/// rasterisation's own picture RGBA8 (attachment 3), depth 24-bit; textures, so the relight pass reads them.
class RelightTargets {
 public:
  /// Makes the targets hold a width x height picture, (re)allocating when it no longer fits them (or
  /// fills under a quarter of them) or the surface precision changes; false if nothing was reallocated.
  /// A reallocation leaves the new framebuffer bound for drawing.
  bool ensure(int width, int height, bool preciseSurface);
  /// Binds the framebuffer for drawing both colour attachments.
  void bind() const;
  int width() const { return m_width; }
  int height() const { return m_height; }
  GLuint normals() const { return m_normals.id(); }
  GLuint faceNormals() const { return m_faceNormals.id(); }
  /// Copies the picture the last rasterisation shaded beside the targets (attachment 3) into the
  /// bottom-left width x height pixels of `target`; leaves `target` bound for drawing and reading.
  void copyPictureTo(const RenderTarget& target) const;
  /// Clears every target for a rasterisation: nothing covered, the picture `background` (premultiplied).
  void clear(const glm::vec4& background) const;
  GLuint surface() const { return m_surface.id(); }
  GLuint depth() const { return m_depth.id(); }

  /// One pixel read back: depth (1 on the background), the stored normal and the coverage.
  struct Texel {
    float depth = 1.0f;
    glm::vec3 normal{0.0f};
    bool covered = false;
  };
  /// Pixel (x, y), rows bottom-up, with the face normal or the other. When it reads, it binds its own
  /// framebuffer for reading and `readAfter` after.
  Texel read(int x, int y, bool faceNormal, GLuint readAfter) const;

 private:
  int m_width = 0, m_height = 0;            // the picture's
  int m_allocWidth = 0, m_allocHeight = 0;  // the textures', at least the picture's
  bool m_preciseSurface = false;
  gl::Framebuffer m_fbo{gl::NoCreate};
  gl::Texture m_normals{gl::NoCreate}, m_surface{gl::NoCreate}, m_faceNormals{gl::NoCreate},
      m_picture{gl::NoCreate}, m_depth{gl::NoCreate};
};

/// Everything a rasterisation's per-pixel targets depend on apart from the normals; a light-only
/// change alters none of it.
struct TargetsKey {
  glm::mat4 view{1.0f}, proj{1.0f}, toWindow{1.0f};
  glm::dmat4 viewProj{1.0};
  glm::ivec4 viewport{0};
  int width = 0, height = 0;
  NormalMatrixMode normalMatrix = NormalMatrixMode::InverseTranspose;
  bool srgb = false;
  glm::vec4 background{0.0f};
  bool operator==(const TargetsKey& o) const;
};

/// What the targets hold now: valid for `key`, with no normals (the views that read none), with face
/// normals only (rasterised flat), or with face normals and the smooth normals of `smooth`.
struct TargetsContent {
  bool valid = false;
  TargetsKey key;
  bool anyNormals = false;
  bool smoothNormals = false;
  NormalSettings smooth;
  /// True if a frame for `k` with these normal settings (flat from derivatives if `faces`; no normal
  /// read if `noNormals`) shades from the targets as they are.
  bool serves(const TargetsKey& k, const NormalSettings& normals, bool faces, bool noNormals) const;
  /// The content after a rasterisation for `k` with these settings.
  static TargetsContent after(const TargetsKey& k, const NormalSettings& normals, bool faces, bool noNormals);
};

/// The arrows and the wireframe are depth-tested against the scene: with either on, the relight pass
/// reads the cached depth and writes it into the output.
inline bool overlaysNeedDepth(const Settings& settings) {
  return settings.arrows.show || settings.wireframe;
}

/// The full-screen relight pass, one program per view / output encoding / normal use.
class RelightPass {
 public:
  RelightPass();
  ~RelightPass();
  /// Binds `target` and shades every covered pixel of `targets` into it at viewport (0, 0, w, h),
  /// writing colour, and depth only when the arrows or the wireframe will test against it; background
  /// pixels are left as they are. Returns true if it compiled a
  /// program on the way.
  /// `faces` shades with the face normals (flat shading from derivatives), otherwise the smooth ones;
  /// only the pixels in `rect` (x, y, width, height), where the scene can be, are shaded.
  bool draw(const RelightTargets& targets, const RenderTarget& target, const Settings& settings,
            const glm::vec3& direction, bool noNormals, bool faces, const glm::ivec4& rect);
  /// Builds the program draw would use for `settings`, so the light changes after a rasterisation find
  /// it ready; true if it compiled one.
  bool prepare(const Settings& settings, bool noNormals);

 private:
  struct Program {
    std::unique_ptr<ShaderProgram> program;
    LightUniforms light;
  };
  Program& program(const Settings& settings, bool noNormals, bool& compiled);
  std::unordered_map<unsigned, Program> m_programs;
  gl::VertexArray m_emptyVao;
};

}  // namespace lightlab
