#pragma once
// The cached per-pixel targets one rasterisation leaves (world normal, surface colour with coverage,
// depth) and the full-screen pass that shades from them: a light-only change redraws no geometry.
#include <glm/glm.hpp>
#include <memory>
#include <unordered_map>

#include "gl_objects.hpp"
#include "settings.hpp"

namespace lightlab {

class ShaderProgram;

/// The renderer's own framebuffer: normal RGBA16F (attachment 0), surface RGBA8 or RGBA16F under
/// sRGB (attachment 1, alpha = coverage), depth 24-bit, all textures so the relight pass reads them.
class RelightTargets {
 public:
  /// (Re)allocates when the size or the surface precision changes; false if nothing was reallocated.
  bool ensure(int width, int height, bool preciseSurface);
  /// Binds the framebuffer for drawing both colour attachments.
  void bind() const;
  int width() const { return m_width; }
  int height() const { return m_height; }
  GLuint normals() const { return m_normals.id(); }
  GLuint surface() const { return m_surface.id(); }
  GLuint depth() const { return m_depth.id(); }

  /// One pixel read back: depth (1 on the background), the stored normal and the coverage.
  struct Texel {
    float depth = 1.0f;
    glm::vec3 normal{0.0f};
    bool covered = false;
  };
  /// Pixel (x, y), rows bottom-up; leaves the read framebuffer binding as it found it.
  Texel read(int x, int y) const;

 private:
  int m_width = 0, m_height = 0;
  bool m_preciseSurface = false;
  gl::Framebuffer m_fbo{gl::NoCreate};
  gl::Texture m_normals{gl::NoCreate}, m_surface{gl::NoCreate}, m_depth{gl::NoCreate};
};

/// The full-screen relight pass, one program per view / output encoding / normal use.
class RelightPass {
 public:
  RelightPass();
  ~RelightPass();
  /// Shades every covered pixel of `targets` into the bound framebuffer at viewport (0, 0, w, h),
  /// writing colour, and depth only when the arrows or the wireframe will test against it; background
  /// pixels are left as they are. Returns true if it compiled a
  /// program on the way.
  bool draw(const RelightTargets& targets, const Settings& settings, const glm::vec3& direction,
            bool noNormals);

 private:
  std::unordered_map<unsigned, std::unique_ptr<ShaderProgram>> m_programs;
  gl::VertexArray m_emptyVao;
};

}  // namespace lightlab
