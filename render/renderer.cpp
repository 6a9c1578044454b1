#include "renderer.hpp"

#include <stb/stb_image_resize.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "lightlab/lightlab_shaders.hpp"
#include "shader_program.hpp"
#include "unit_vector.hpp"

namespace lightlab {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Vertex attribute locations, as in the seed's shaders (colour added after them).
enum Attribute : GLuint { kPosition = 0, kTexCoord = 1, kNormal = 2, kColor = 3 };

// The normal settings that actually decide a mesh's streams: File mode ignores weighting, weld and
// crease (so changing them there recomputes nothing), and a mesh without normals smooths instead.
NormalSettings effectiveNormalSettings(const Mesh& mesh, NormalSettings s) {
  if (s.mode == NormalMode::File && mesh.normals.empty()) s.mode = NormalMode::Vertex;
  if (s.mode == NormalMode::File || s.mode == NormalMode::Face) {
    s.weighting = Weighting::Uniform;
    s.weld = false;
    s.creaseDeg = 180.0f;
  }
  return s;
}

// One bit per shader feature; a scene only pays for the features it uses.
struct Variant {
  bool vertexShading = false;
  bool texture = false;
  bool color = false;
  bool doubleSided = false;
  bool srgb = false;
  ViewMode view = ViewMode::Combined;
  static Variant of(const ShadingNeeds& needs, const Settings& settings) {
    Variant v;
    v.vertexShading = settings.shading == Shading::Vertex;
    // Only the views that show the surface colour sample the texture.
    v.texture = needs.texture && (settings.view == ViewMode::Combined || settings.view == ViewMode::Ambient ||
                                  settings.view == ViewMode::Diffuse);
    v.color = needs.color;
    v.doubleSided = needs.doubleSided;
    v.srgb = settings.output.srgb;
    v.view = settings.view;
    return v;
  }
  unsigned key() const {
    return unsigned(vertexShading) | unsigned(texture) << 1 | unsigned(color) << 2 |
           unsigned(doubleSided) << 3 | unsigned(srgb) << 4 | unsigned(view) << 5;
  }
  std::string defines() const {
    // The VIEW_* values VIEW_MODE is compared with are ViewMode's, defined in lighting_common.glsl.
    std::string d = "#define VIEW_MODE " + std::to_string(int(view)) + "\n";
    if (vertexShading) d += "#define SHADING_VERTEX 1\n";
    if (texture) d += "#define HAS_TEXTURE 1\n";
    if (color) d += "#define HAS_COLOR 1\n";
    if (doubleSided) d += "#define DOUBLE_SIDED 1\n";
    if (srgb) d += "#define SRGB_OUTPUT 1\n";
    return d;
  }
};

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

struct GpuMesh {
  bool built = false;
  NormalSettings key;
  ShadedMesh shaded;  ///< the CPU copy; emptied after upload unless RendererOptions::keepCpuStreams
  GLsizei indexCount = 0;
  std::size_t fallbackNormals = 0;  ///< the shaded mesh's, kept when its CPU copy is released
  ShadingNeeds needs;
  gl::VertexArray vao;
  gl::Buffer vertices, colors, indices;
};

struct GpuTexture {
  bool uploaded = false;
  bool srgb = false;
  gl::Texture texture;
};

// A lighting variant with its uniform locations, looked up once when it is built (not per draw).
struct LightingProgram {
  std::unique_ptr<ShaderProgram> program;
  GLint wvp = -1, normalMatrix = -1, baseColor = -1, lightColor = -1, ambient = -1, diffuse = -1,
        direction = -1;
};

struct ArrowKey {
  bool valid = false;
  float length = 0.0f;  // the setting: 0 is automatic
  int maxArrows = 0;
  NormalMatrixMode normalMatrix = NormalMatrixMode::InverseTranspose;
  bool operator==(const ArrowKey& o) const {
    return valid == o.valid && length == o.length && maxArrows == o.maxArrows &&
           normalMatrix == o.normalMatrix;
  }
};

// What the arrows' screen-facing triangles were last built for.
struct ArrowView {
  glm::mat4 viewProj{0.0f};
  glm::vec4 viewport{0.0f};
  float widthPx = 0.0f;
  bool heads = false, lines = false;
  bool operator==(const ArrowView& o) const {
    return viewProj == o.viewProj && viewport == o.viewport && widthPx == o.widthPx && heads == o.heads &&
           lines == o.lines;
  }
};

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

}  // namespace

struct Renderer::Impl {
  std::vector<GpuMesh> meshes;
  std::vector<GpuTexture> textures;
  std::unordered_map<unsigned, LightingProgram> programs;
  std::unique_ptr<ShaderProgram> lines;
  gl::VertexArray arrowVao;
  gl::Buffer arrowBuffer;
  GLsizei arrowVertices = 0;
  ArrowKey arrowKey;
  std::vector<NormalArrow> arrows;  // world space, rebuilt when arrowKey changes
  ArrowView arrowView;              // the uploaded triangles (or lines) are for this view

  LightingProgram& program(const Variant& v, RenderStats& stats) {
    LightingProgram& slot = programs[v.key()];
    if (!slot.program) {
      ++stats.programsBuilt;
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
      slot.lightColor = p.uniform("gDirectionalLight.Color");
      slot.ambient = p.uniform("gDirectionalLight.AmbientIntensity");
      slot.diffuse = p.uniform("gDirectionalLight.DiffuseIntensity");
      slot.direction = p.uniform("gDirectionalLight.Direction");
    }
    return slot;
  }

  ShaderProgram& linesProgram() {
    if (!lines)
      lines = std::make_unique<ShaderProgram>(std::vector<std::string_view>{embedded::k_lines_vert},
                                              std::vector<std::string_view>{embedded::k_lines_frag}, "");
    return *lines;
  }

  void upload(GpuMesh& g) {
    const ShadedMesh& s = g.shaded;
    glBindVertexArray(g.vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, g.vertices.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.vertices.size() * sizeof(Vertex)), s.vertices.data(),
                 GL_STATIC_DRAW);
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
    if (g.needs.color) {
      glBindBuffer(GL_ARRAY_BUFFER, g.colors.id());
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.colors.size() * sizeof(glm::vec4)), s.colors.data(),
                   GL_STATIC_DRAW);
      glEnableVertexAttribArray(kColor);
      glVertexAttribPointer(kColor, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
    } else {
      glDisableVertexAttribArray(kColor);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(s.indices.size() * sizeof(std::uint32_t)),
                 s.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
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
};

Renderer::Renderer(RendererOptions options) : m_impl(std::make_unique<Impl>()), m_options(options) {}
Renderer::~Renderer() = default;

void Renderer::setScene(const Scene* scene) {
  m_scene = scene;
  m_impl->meshes.clear();
  m_impl->textures.clear();
  m_impl->arrowKey = {};
  if (scene == nullptr) return;
  m_impl->meshes.resize(scene->meshes.size());
  m_impl->textures.resize(scene->images.size());
}

std::string Renderer::glRendererName() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? name : "unknown";
}

void Renderer::ensureUploaded(int mesh, const NormalSettings& settings) {
  GpuMesh& g = m_impl->meshes.at(std::size_t(mesh));
  const NormalSettings key = effectiveNormalSettings(m_scene->meshes[std::size_t(mesh)], settings);
  if (g.built && g.key == key) return;
  auto start = Clock::now();
  g.shaded = buildShadedMesh(m_scene->meshes[std::size_t(mesh)], key);
  m_stats.normalsMs += msSince(start);
  m_stats.normalsRecomputed = true;
  start = Clock::now();
  g.needs = shadingNeeds(*m_scene, m_scene->meshes[std::size_t(mesh)]);
  m_impl->upload(g);
  m_stats.uploadMs += msSince(start);
  g.built = true;
  g.key = key;
  g.indexCount = GLsizei(g.shaded.indices.size());
  g.fallbackNormals = g.shaded.fallbackNormals;
  if (!m_options.keepCpuStreams) g.shaded = ShadedMesh{};
  m_impl->arrowKey.valid = false;
}

const ShadedMesh& Renderer::shadedMesh(int mesh, const NormalSettings& settings) {
  ensureUploaded(mesh, settings);
  GpuMesh& g = m_impl->meshes[std::size_t(mesh)];
  if (g.shaded.indices.empty() && g.indexCount > 0)  // released after upload: rebuild the CPU copy only
    g.shaded = buildShadedMesh(m_scene->meshes[std::size_t(mesh)], g.key);
  return g.shaded;
}

void Renderer::prepare(const Settings& settings, const std::vector<ShadingNeeds>& needs, int width,
                       int height) {
  setScene(nullptr);
  if (needs.empty()) return;
  // llvmpipe turns a program into machine code at its first draw under a given state (vertex layout,
  // culling, texture format), not at link time. A small triangle per need, drawn through the same path
  // as the real frame, pays that here instead.
  Scene standIn;
  // 2x2, so it has a mip chain like a real texture (llvmpipe compiles a separate variant for one level).
  standIn.images.push_back(Image{"stand-in", 2, 2, std::vector<std::uint8_t>(16, 255), true});
  for (const ShadingNeeds& n : needs) {
    Mesh mesh;
    mesh.positions = {{-1.0f, -1.0f, 0.0f}, {1.0f, -1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    mesh.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    if (n.texture) mesh.texcoords = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.5f, 1.0f}};
    if (n.color) mesh.colors.assign(3, glm::vec4(1.0f));
    mesh.indices = {0, 1, 2};
    mesh.material = int(standIn.materials.size());
    Material material;
    material.baseColorTexture = n.texture ? 0 : -1;
    material.doubleSided = n.doubleSided;
    standIn.materials.push_back(material);
    standIn.instances.push_back({int(standIn.meshes.size()), glm::mat4(1.0f)});
    standIn.meshes.push_back(std::move(mesh));
  }
  standIn.bounds = computeWorldBounds(standIn);
  Settings s = settings;
  s.camera.automatic = true;
  s.normals.mode = NormalMode::File;
  s.arrows.show = false;
  setScene(&standIn);
  try {
    draw(s, width, height);
  } catch (...) {
    setScene(nullptr);  // never left pointing at the stand-in
    throw;
  }
  setScene(nullptr);
  m_stats = {};
}

void Renderer::draw(const Settings& settings, int width, int height, const FrameWindow* window) {
  m_stats = {};
  const auto drawStart = Clock::now();

  const glm::vec4 bg = settings.output.background;
  glViewport(0, 0, width, height);
  // Premultiplied, so a transparent background leaves anti-aliased edges correct after un-premultiplying.
  glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (m_scene == nullptr) return;

  const Bounds& bounds = m_scene->bounds;
  const int fullWidth = window ? window->fullWidth : width, fullHeight = window ? window->fullHeight : height;
  m_camera = cameraMatrices(settings.camera, bounds, float(fullWidth) / float(std::max(fullHeight, 1)));
  // The tile's window of the picture, applied after the camera (a linear map in clip space).
  const glm::mat4 toWindow = windowToClip(window, width, height);
  if (window && viewportReaches(*window, height))
    glViewport(-window->x, -(fullHeight - window->y - height), fullWidth, fullHeight);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const DirectionalLight& light = settings.light;
  // validateSettings refuses a zero direction; the fallback only keeps a stray one from the shader.
  glm::vec3 direction(1.0f, 0.0f, 0.0f);
  if (!scaleSafeNormalize(light.direction, direction)) direction = glm::vec3(1.0f, 0.0f, 0.0f);

  for (const MeshInstance& instance : m_scene->instances) {
    const Mesh& mesh = m_scene->meshes[std::size_t(instance.mesh)];
    if (mesh.indices.empty()) continue;
    ensureUploaded(instance.mesh, settings.normals);
    const GpuMesh& g = m_impl->meshes[std::size_t(instance.mesh)];
    const Material& material = materialOf(*m_scene, mesh);
    const Variant v = Variant::of(g.needs, settings);
    const LightingProgram& p = m_impl->program(v, m_stats);
    p.program->use();

    if (v.texture) {
      GpuTexture& t = m_impl->textures[std::size_t(material.baseColorTexture)];
      if (!t.uploaded || t.srgb != settings.output.srgb) {
        const auto start = Clock::now();
        m_impl->uploadTexture(t, m_scene->images[std::size_t(material.baseColorTexture)],
                              settings.output.srgb);
        m_stats.uploadMs += msSince(start);
      }
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, t.texture.id());
    }

    // Composed in double and scaled for float (see clipMatrix): any finite float scene draws.
    const glm::mat4 wvp = toWindow * clipMatrix(m_camera, instance.world);
    const glm::mat3 nm = normalMatrix(instance.world, settings.normalMatrix);
    glUniformMatrix4fv(p.wvp, 1, GL_FALSE, glm::value_ptr(wvp));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(nm));
    glUniform4fv(p.baseColor, 1, glm::value_ptr(material.baseColorFactor));
    glUniform3fv(p.lightColor, 1, glm::value_ptr(light.color));
    glUniform1f(p.ambient, light.ambientIntensity);
    glUniform1f(p.diffuse, light.diffuseIntensity);
    glUniform3fv(p.direction, 1, glm::value_ptr(direction));

    // A mirroring transform reverses the screen-space winding of every triangle.
    // In double: a node scale of 1e-20 makes a float determinant underflow to zero.
    glFrontFace(glm::determinant(glm::dmat3(glm::mat3(instance.world))) < 0.0 ? GL_CW : GL_CCW);
    if (material.doubleSided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);

    glBindVertexArray(g.vao.id());
    glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
    m_stats.triangles += std::size_t(g.indexCount) / 3;
  }
  glBindVertexArray(0);
  glFrontFace(GL_CCW);
  for (const GpuMesh& g : m_impl->meshes)
    if (g.built) m_stats.fallbackNormals += g.fallbackNormals;

  if (settings.arrows.show) drawArrows(settings, toWindow * clipMatrix(m_camera, glm::mat4(1.0f)));
  m_stats.drawMs = msSince(drawStart) - m_stats.uploadMs - m_stats.normalsMs;
}

// Two caches: the world-space arrows (per mesh and arrow settings) and their screen-facing triangles
// (per view).
void Renderer::drawArrows(const Settings& settings, const glm::mat4& viewProj) {
  Impl& impl = *m_impl;
  const ArrowSettings& as = settings.arrows;
  const ArrowKey key{true, as.length, as.maxArrows, settings.normalMatrix};
  if (!(impl.arrowKey == key)) {
    const auto start = Clock::now();
    impl.arrows = sceneArrows(*m_scene, as, settings.normalMatrix, [&](int mesh) -> const ShadedMesh& {
      return shadedMesh(mesh, settings.normals);
    });
    impl.arrowKey = key;
    impl.arrowView = {};
    m_stats.uploadMs += msSince(start);
  }
  // Width 1 without heads keeps the plain GL lines (world space, uploaded once); anything else is
  // triangles facing the screen, rebuilt when the view changes.
  GLint vp[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, vp);
  const bool lines = as.widthPx <= 1.0f && !as.heads;
  const ArrowView view{lines ? glm::mat4(0.0f) : viewProj,
                       lines ? glm::vec4(0.0f) : glm::vec4(vp[0], vp[1], vp[2], vp[3]), as.widthPx, as.heads,
                       lines};
  if (!(impl.arrowView == view)) {
    const std::vector<glm::vec3> points =
        lines ? arrowLinePoints(impl.arrows)
              : arrowTriangles(impl.arrows, viewProj, glm::vec2(float(vp[2]), float(vp[3])), as.widthPx,
                               as.heads);
    glBindVertexArray(impl.arrowVao.id());
    glBindBuffer(GL_ARRAY_BUFFER, impl.arrowBuffer.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * sizeof(glm::vec3)), points.data(),
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(kPosition);
    glVertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    impl.arrowVertices = GLsizei(points.size());
    impl.arrowView = view;
  }
  ShaderProgram& p = impl.linesProgram();
  p.use();
  const glm::mat4 toClip = lines ? viewProj : glm::mat4(1.0f);  // the triangles are in NDC already
  glUniformMatrix4fv(p.uniform("gViewProj"), 1, GL_FALSE, glm::value_ptr(toClip));
  glUniform4f(p.uniform("gColor"), as.color.r, as.color.g, as.color.b, 1.0f);
  const GLboolean culled = glIsEnabled(GL_CULL_FACE);
  glDisable(GL_CULL_FACE);  // a quad's winding follows the arrow's screen direction
  glBindVertexArray(impl.arrowVao.id());
  glDrawArrays(lines ? GL_LINES : GL_TRIANGLES, 0, impl.arrowVertices);
  glBindVertexArray(0);
  if (culled) glEnable(GL_CULL_FACE);
}

SurfaceSample Renderer::sampleSurface(int, int) const {
  return {};  // no per-pixel targets are kept yet
}

}  // namespace lightlab
