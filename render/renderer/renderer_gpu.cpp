#include "renderer_gpu.hpp"

#include <stb/stb_image_resize.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lightlab/lightlab_shaders.hpp"
#include "renderer.hpp"
#include "shader_program.hpp"

namespace lightlab::detail {

Variant Variant::of(const ShadingNeeds& needs, const Settings& settings, bool targets) {
  Variant v;
  v.targets = targets;
  v.vertexShading = settings.shading == Shading::Vertex;
  v.faceDerivative = derivativeFaces(settings) && !readsNoNormals(settings);
  v.noNormals = readsNoNormals(settings);
  // Only the views that show the surface colour sample the texture; the targets keep it for all.
  v.texture = needs.texture && (targets || settings.view == ViewMode::Combined ||
                                settings.view == ViewMode::Ambient || settings.view == ViewMode::Diffuse);
  v.color = needs.color;
  v.doubleSided = needs.doubleSided;
  // The targets hold linear values whatever the output (the relight pass encodes); the picture drawn
  // beside them is this view's, encoded as the output asks.
  v.srgb = settings.output.srgb;
  v.view = settings.view;
  return v;
}

unsigned Variant::key() const {
  return unsigned(vertexShading) | unsigned(texture) << 1 | unsigned(color) << 2 |
         unsigned(doubleSided) << 3 | unsigned(srgb) << 4 | unsigned(view) << 5 |
         unsigned(faceDerivative) << 8 | unsigned(noNormals) << 9 | unsigned(targets) << 10;
}

std::string Variant::defines() const {
  // The VIEW_* values VIEW_MODE is compared with are ViewMode's, defined in lighting_common.glsl.
  std::string d = "#define VIEW_MODE " + std::to_string(int(view)) + "\n";
  if (vertexShading) d += "#define SHADING_VERTEX 1\n";
  if (texture) d += "#define HAS_TEXTURE 1\n";
  if (color) d += "#define HAS_COLOR 1\n";
  if (doubleSided) d += "#define DOUBLE_SIDED 1\n";
  if (srgb) d += "#define SRGB_OUTPUT 1\n";
  if (faceDerivative) d += "#define FACE_DERIVATIVE 1\n";
  if (noNormals) d += "#define NO_NORMALS 1\n";
  if (targets) d += "#define OUTPUT_TARGETS 1\n";
  // Smooth targets keep the face normal beside the smooth one: a face/vertex switch only relights.
  if (targets && !noNormals && !faceDerivative) d += "#define FACE_NORMAL_OUT 1\n";
  return d;
}

const Material& materialOf(const Scene& scene, const Mesh& mesh) {
  static const Material kDefaultMaterial;
  return mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size()
             ? scene.materials[std::size_t(mesh.material)]
             : kDefaultMaterial;
}

ShadingNeeds shadingNeeds(const Scene& scene, const Mesh& mesh) {
  const Material& material = materialOf(scene, mesh);
  ShadingNeeds needs;
  needs.texture = material.baseColorTexture >= 0 &&
                  std::size_t(material.baseColorTexture) < scene.images.size() && !mesh.texcoords.empty();
  needs.color = !mesh.colors.empty();
  needs.doubleSided = material.doubleSided;
  return needs;
}

void buildLightingProgram(LightingProgram& slot, const Variant& v) {
  slot.program = std::make_unique<ShaderProgram>(
      std::vector<std::string_view>{embedded::k_lighting_common_glsl, embedded::k_lighting_vert},
      std::vector<std::string_view>{embedded::k_lighting_common_glsl, embedded::k_lighting_frag},
      v.defines());
  ShaderProgram& p = *slot.program;
  p.use();
  glUniform1i(p.uniform("gSampler"), 0);
  slot.wvp = p.uniform("gWVP");
  slot.normalMatrix = p.uniform("gNormalMatrix");
  slot.baseColor = p.uniform("gBaseColorFactor");
  slot.light = lightUniforms(p);
  slot.mirror = p.uniform("gMirror");
}

namespace {

template <typename T>
void bufferData(GLenum target, const gl::Buffer& buffer, const std::vector<T>& data) {
  glBindBuffer(target, buffer.id());
  glBufferData(target, GLsizeiptr(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
}

// Colours and indices, the same in both kinds of stream.
int uploadColorsAndIndices(GpuMesh& g, const std::vector<glm::vec4>& colors,
                           const std::vector<std::uint32_t>& indices) {
  int uploads = 1;
  if (g.needs.color) {
    bufferData(GL_ARRAY_BUFFER, g.colors, colors);
    glEnableVertexAttribArray(kColor);
    glVertexAttribPointer(kColor, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
    ++uploads;
  } else {
    glDisableVertexAttribArray(kColor);
  }
  bufferData(GL_ELEMENT_ARRAY_BUFFER, g.indices, indices);
  glBindVertexArray(0);
  g.indexCount = GLsizei(indices.size());
  return uploads;
}

}  // namespace

int uploadShaded(GpuMesh& g) {
  const ShadedMesh& s = g.shaded;
  glBindVertexArray(g.vao.id());
  bufferData(GL_ARRAY_BUFFER, g.vertices, s.vertices);
  glEnableVertexAttribArray(kPosition);
  glVertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, m_pos)));
  // Texture coordinates are fetched only for meshes whose material samples a texture (llvmpipe
  // fetches every enabled array, used or not).
  if (g.needs.texture) {
    glEnableVertexAttribArray(kTexCoord);
    glVertexAttribPointer(kTexCoord, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, m_tex)));
  } else {
    glDisableVertexAttribArray(kTexCoord);
  }
  glEnableVertexAttribArray(kNormal);
  glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, m_normal)));
  g.texcoords.reset();
  return 1 + uploadColorsAndIndices(g, s.colors, s.indices);
}

int uploadPositions(GpuMesh& g, const Mesh& mesh) {
  glBindVertexArray(g.vao.id());
  bufferData(GL_ARRAY_BUFFER, g.vertices, mesh.positions);
  glEnableVertexAttribArray(kPosition);
  glVertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  int uploads = 1;
  if (g.needs.texture) {
    if (g.texcoords.id() == 0) g.texcoords = gl::Buffer();
    bufferData(GL_ARRAY_BUFFER, g.texcoords, mesh.texcoords);
    glEnableVertexAttribArray(kTexCoord);
    glVertexAttribPointer(kTexCoord, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    ++uploads;
  } else {
    glDisableVertexAttribArray(kTexCoord);
  }
  glDisableVertexAttribArray(kNormal);
  return uploads + uploadColorsAndIndices(g, mesh.colors, mesh.indices);
}

// Mipmaps are made on the CPU with stb_image_resize: llvmpipe's glGenerateMipmap compiles a blit
// shader first, which costs a one-shot render about 100 ms; a 1024x1024 pyramid of levels costs ~5 ms.
void uploadTexture(GpuTexture& t, const Image& image, bool srgb) {
  glBindTexture(GL_TEXTURE_2D, t.texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum format = srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
  glTexImage2D(GL_TEXTURE_2D, 0, format, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               image.rgba.data());
  std::vector<std::uint8_t> level = image.rgba, next;
  int w = image.width, h = image.height, mip = 0;
  while (w > 1 || h > 1) {
    const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    next.resize(std::size_t(nw) * nh * 4);
    if (srgb)
      stbir_resize_uint8_srgb(level.data(), w, h, 0, next.data(), nw, nh, 0, 4, 3, 0);
    else
      stbir_resize_uint8(level.data(), w, h, 0, next.data(), nw, nh, 0, 4);
    glTexImage2D(GL_TEXTURE_2D, ++mip, format, nw, nh, 0, GL_RGBA, GL_UNSIGNED_BYTE, next.data());
    level.swap(next);
    w = nw;
    h = nh;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, mip);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  t.uploaded = true;
  t.srgb = srgb;
}

// True if GL can place the whole picture's viewport over the window: the viewport is then the full
// picture's, offset so the window falls on the framebuffer, and every vertex lands where it lands in
// the untiled frame up to an integer shift (the off-axis frustum below rounds differently, and a
// normal arrow's line can gain or lose a pixel).
bool viewportReaches(const FrameWindow& window, int height) {
  GLint dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  GLfloat bounds[2] = {0.0f, 0.0f};
  glGetFloatv(GL_VIEWPORT_BOUNDS_RANGE, bounds);
  return !window.forceFrustum && window.fullWidth <= dims[0] && window.fullHeight <= dims[1] &&
         -float(window.x) >= bounds[0] && -float(window.fullHeight - window.y - height) >= bounds[0];
}

// Maps the window's part of the full picture's clip space onto the whole viewport: a scale and an
// offset in NDC, applied in clip space (times w) so it is the off-axis frustum of that window.
glm::mat4 windowToClip(const FrameWindow* window, int width, int height) {
  glm::mat4 m(1.0f);
  if (!window || (window->fullWidth == width && window->fullHeight == height) ||
      viewportReaches(*window, height))
    return m;
  const double fw = window->fullWidth, fh = window->fullHeight, w = width, h = height;
  const double bottom = fh - window->y - h;  // GL's rows run bottom to top
  m[0][0] = float(fw / w);
  m[1][1] = float(fh / h);
  m[3][0] = float((fw - 2.0 * window->x - w) / w);
  m[3][1] = float((fh - 2.0 * bottom - h) / h);
  return m;
}

bool setFaceState(const glm::mat4& world, bool doubleSided) {
  // In double: a node scale of 1e-20 makes a float determinant underflow to zero.
  const bool mirrored = glm::determinant(glm::dmat3(glm::mat3(world))) < 0.0;
  glFrontFace(mirrored ? GL_CW : GL_CCW);
  if (doubleSided)
    glDisable(GL_CULL_FACE);
  else
    glEnable(GL_CULL_FACE);
  return mirrored;
}

glm::ivec4 coveredRect(const Bounds& worldBounds, const glm::dmat4& clipFromWorld, const glm::ivec4& viewport,
                       int width, int height) {
  const glm::ivec4 whole(0, 0, width, height);
  if (worldBounds.empty()) return glm::ivec4(0);
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p(corner & 1 ? worldBounds.max.x : worldBounds.min.x,
                       corner & 2 ? worldBounds.max.y : worldBounds.min.y,
                       corner & 4 ? worldBounds.max.z : worldBounds.min.z);
    const glm::dvec4 clip = clipFromWorld * glm::dvec4(p, 1.0);
    // A corner at or behind the eye projects nowhere useful: the box may cover anything.
    if (!(clip.w > 0.0)) return whole;
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    const glm::dvec2 pixel =
        glm::dvec2(viewport.x, viewport.y) + (ndc * 0.5 + 0.5) * glm::dvec2(viewport.z, viewport.w);
    lo = glm::min(lo, pixel);
    hi = glm::max(hi, pixel);
  }
  const double x0 = std::clamp(std::floor(lo.x) - 1.0, 0.0, double(width));
  const double y0 = std::clamp(std::floor(lo.y) - 1.0, 0.0, double(height));
  const double x1 = std::clamp(std::ceil(hi.x) + 1.0, 0.0, double(width));
  const double y1 = std::clamp(std::ceil(hi.y) + 1.0, 0.0, double(height));
  return glm::ivec4(int(x0), int(y0), int(x1 - x0), int(y1 - y0));
}

}  // namespace lightlab::detail
