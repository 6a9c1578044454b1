#include "relight.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include "lightlab/lightlab_shaders.hpp"
#include "shader_program.hpp"

namespace lightlab {
namespace {

void allocateTexture(gl::Texture& texture, GLenum internalFormat, GLenum format, GLenum type, int w, int h) {
  texture = gl::Texture();
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
}

}  // namespace

bool RelightTargets::ensure(int width, int height, bool preciseSurface) {
  // The textures are made a little larger than asked (to the next multiple of kSlack) and kept while
  // the picture fits them and fills a quarter of them: a window dragged wider, or a first picture a few
  // rows off the size it was prepared at, reallocates nothing (llvmpipe zero-fills new textures: about
  // 65 ms for a 920x781 viewport's four targets).
  constexpr int kSlack = 128;
  m_width = width;
  m_height = height;
  const bool fits = m_fbo.id() != 0 && width <= m_allocWidth && height <= m_allocHeight &&
                    4 * std::int64_t(width) * height >= std::int64_t(m_allocWidth) * m_allocHeight;
  if (fits && preciseSurface == m_preciseSurface) return false;
  m_preciseSurface = preciseSurface;
  m_allocWidth = (width + kSlack - 1) / kSlack * kSlack;
  m_allocHeight = (height + kSlack - 1) / kSlack * kSlack;
  width = m_allocWidth;
  height = m_allocHeight;
  allocateTexture(m_normals, GL_RGBA16F, GL_RGBA, GL_FLOAT, width, height);
  // Under sRGB output 8 bits of linear surface colour would show as steps in the dark (the encode's
  // slope there is 12.92): half floats keep the relit picture within 1/255 of the full draw.
  allocateTexture(m_surface, preciseSurface ? GL_RGBA16F : GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width,
                  height);
  allocateTexture(m_faceNormals, GL_RGBA16F, GL_RGBA, GL_FLOAT, width, height);
  allocateTexture(m_picture, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
  allocateTexture(m_depth, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, width, height);
  glBindTexture(GL_TEXTURE_2D, 0);
  m_fbo = gl::Framebuffer();
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_fbo.id());
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_normals.id(), 0);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, m_surface.id(), 0);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, m_faceNormals.id(), 0);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT3, GL_TEXTURE_2D, m_picture.id(), 0);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, m_depth.id(), 0);
  const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                             GL_COLOR_ATTACHMENT3};
  glDrawBuffers(4, buffers);
  return true;
}

void RelightTargets::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, m_fbo.id());
}

void RelightTargets::clear(const glm::vec4& background) const {
  const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 0.0f}, far = 1.0f;
  for (GLint i = 0; i < 3; ++i) glClearBufferfv(GL_COLOR, i, none);
  glClearBufferfv(GL_COLOR, 3, &background[0]);
  glClearBufferfv(GL_DEPTH, 0, &far);
}

void RelightTargets::copyPictureTo(const RenderTarget& target) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo.id());
  glReadBuffer(GL_COLOR_ATTACHMENT3);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
  glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
}

RelightTargets::Texel RelightTargets::read(int x, int y, bool faceNormal, GLuint readAfter) const {
  Texel t;
  if (m_fbo.id() == 0 || x < 0 || y < 0 || x >= m_width || y >= m_height) return t;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  float surface[4] = {0, 0, 0, 0}, normal[4] = {0, 0, 0, 0};
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, surface);
  glReadBuffer(faceNormal ? GL_COLOR_ATTACHMENT2 : GL_COLOR_ATTACHMENT0);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, normal);
  glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &t.depth);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, readAfter);
  t.covered = surface[3] > 0.5f;
  t.normal = glm::vec3(normal[0], normal[1], normal[2]);
  return t;
}

bool TargetsKey::operator==(const TargetsKey& o) const {
  return view == o.view && proj == o.proj && toWindow == o.toWindow && viewProj == o.viewProj &&
         viewport == o.viewport && width == o.width && height == o.height && normalMatrix == o.normalMatrix &&
         srgb == o.srgb && background == o.background;
}

bool TargetsContent::serves(const TargetsKey& k, const NormalSettings& normals, bool faces,
                            bool noNormals) const {
  if (!valid || !(key == k)) return false;
  if (noNormals) return true;
  // Face normals come from the positions alone; smooth ones from these exact settings.
  return anyNormals && (faces || (smoothNormals && smooth == normals));
}

TargetsContent TargetsContent::after(const TargetsKey& k, const NormalSettings& normals, bool faces,
                                     bool noNormals) {
  TargetsContent c;
  c.valid = true;
  c.key = k;
  c.anyNormals = !noNormals;
  c.smoothNormals = !noNormals && !faces;
  c.smooth = normals;
  return c;
}

RelightPass::RelightPass() = default;
RelightPass::~RelightPass() = default;

RelightPass::Program& RelightPass::program(const Settings& settings, bool noNormals, bool& compiled) {
  const bool srgb = settings.output.srgb;
  // Only the arrows and the wireframe test against depth: without them the pass neither reads the
  // depth target nor writes gl_FragDepth, which on llvmpipe costs about a quarter of the pass.
  const bool withDepth = overlaysNeedDepth(settings);
  const unsigned key =
      unsigned(settings.view) | unsigned(srgb) << 4 | unsigned(noNormals) << 5 | unsigned(withDepth) << 6;
  Program& entry = m_programs[key];
  std::unique_ptr<ShaderProgram>& slot = entry.program;
  compiled = !slot;
  if (!slot) {
    std::string defines = "#define VIEW_MODE " + std::to_string(int(settings.view)) + "\n";
    if (srgb) defines += "#define SRGB_OUTPUT 1\n";
    if (noNormals) defines += "#define NO_NORMALS 1\n";
    if (withDepth) defines += "#define WRITE_DEPTH 1\n";
    slot = std::make_unique<ShaderProgram>(
        std::vector<std::string_view>{embedded::k_relight_vert},
        std::vector<std::string_view>{embedded::k_lighting_common_glsl, embedded::k_relight_frag}, defines);
    slot->use();
    glUniform1i(slot->uniform("gNormals"), 0);
    glUniform1i(slot->uniform("gSurface"), 1);
    glUniform1i(slot->uniform("gDepth"), 2);
    entry.light = lightUniforms(*slot);
  }
  return entry;
}

bool RelightPass::prepare(const Settings& settings, bool noNormals) {
  bool compiled = false;
  program(settings, noNormals, compiled);
  return compiled;
}

bool RelightPass::draw(const RelightTargets& targets, const RenderTarget& target, const Settings& settings,
                       const glm::vec3& direction, bool noNormals, bool faces, const glm::ivec4& rect) {
  target.bind();
  const bool withDepth = overlaysNeedDepth(settings);
  bool compiled = false;
  const Program& p = program(settings, noNormals, compiled);
  p.program->use();
  setLight(p.light, settings.light, direction);
  const GLuint textures[3] = {faces ? targets.faceNormals() : targets.normals(), targets.surface(),
                              targets.depth()};
  const int textureCount = withDepth ? 3 : 2;
  for (int i = 0; i < textureCount; ++i) {
    glActiveTexture(GLenum(GL_TEXTURE0 + i));
    glBindTexture(GL_TEXTURE_2D, textures[i]);
  }
  glActiveTexture(GL_TEXTURE0);
  // Depth written as stored, whatever was in the target: the cached depth is the one the arrows and
  // the wireframe are tested against.
  if (withDepth) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  glDisable(GL_CULL_FACE);
  // Outside the scene's projected box every pixel is background, which the frame's clear already is.
  GLint scissor[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_SCISSOR_BOX, scissor);
  const GLboolean scissored = glIsEnabled(GL_SCISSOR_TEST);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x, rect.y, rect.z, rect.w);
  glBindVertexArray(m_emptyVao.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
  if (!scissored) glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  for (int i = textureCount - 1; i >= 0; --i) {
    glActiveTexture(GLenum(GL_TEXTURE0 + i));
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  return compiled;
}

}  // namespace lightlab
