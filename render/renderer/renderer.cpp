#include "renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "lightlab/lightlab_shaders.hpp"
#include "relight.hpp"
#include "renderer_gpu.hpp"
#include "renderer_impl.hpp"
#include "shader_program.hpp"
#include "unit_vector.hpp"

namespace lightlab {

using namespace detail;

Renderer::Renderer(RendererOptions options) : m_impl(std::make_unique<Impl>()), m_options(options) {}
Renderer::~Renderer() = default;

void Renderer::setScene(const Scene* scene) {
  m_scene = scene;
  m_impl->meshes.clear();
  m_impl->textures.clear();
  m_impl->arrowKey = {};
  m_impl->cached = {};
  if (scene == nullptr) return;
  m_impl->meshes.resize(scene->meshes.size());
  m_impl->textures.resize(scene->images.size());
}

void Renderer::setScene(const Scene* scene, PreparedStreams prepared) {
  setScene(scene);
  if (scene == nullptr || prepared.meshes.size() != scene->meshes.size()) return;
  for (std::size_t i = 0; i < prepared.meshes.size(); ++i) {
    GpuMesh& g = m_impl->meshes[i];
    g.shaded = std::move(prepared.meshes[i]);
    g.preparedKey = effectiveNormalSettings(scene->meshes[i], prepared.normals);
    g.prepared = true;
  }
}

std::string Renderer::glRendererName() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? name : "unknown";
}

void Renderer::ensureUploaded(int mesh, const NormalSettings& settings) {
  ensureStreams(mesh, settings, true);
}

void Renderer::ensureStreams(int mesh, const NormalSettings& settings, bool withNormals) {
  GpuMesh& g = m_impl->meshes.at(std::size_t(mesh));
  const Mesh& source = m_scene->meshes[std::size_t(mesh)];
  const NormalSettings key = effectiveNormalSettings(source, settings);
  // A variant that reads no normal draws from whatever streams are there: their positions are the mesh's.
  if (g.built && (!withNormals || (g.withNormals && g.key == key))) return;
  g.needs = shadingNeeds(*m_scene, source);
  if (!withNormals) {
    const auto start = Clock::now();
    m_impl->counters.uploads += std::uint64_t(uploadPositions(g, source));
    m_stats.uploadMs += msSince(start);
    g.built = true;
    g.withNormals = false;
    g.fallbackNormals = 0;
    return;
  }
  // Streams prepareStreams built for these settings are uploaded as they are (their time was the
  // loader's, not this frame's); otherwise they are built here.
  if (!(g.prepared && g.preparedKey == key)) {
    const auto start = Clock::now();
    g.shaded = buildShadedMesh(source, key);
    m_stats.normalsMs += msSince(start);
  }
  g.prepared = false;
  ++m_impl->counters.normalRecomputes;
  m_stats.normalsRecomputed = true;
  const auto start = Clock::now();
  m_impl->counters.uploads += std::uint64_t(uploadShaded(g));
  m_stats.uploadMs += msSince(start);
  g.built = true;
  g.withNormals = true;
  g.key = key;
  g.fallbackNormals = g.shaded.fallbackNormals;
  if (!m_options.keepCpuStreams) g.shaded = ShadedMesh{};
  m_impl->arrowKey.valid = false;
}

const ShadedMesh& Renderer::shadedMesh(int mesh, const NormalSettings& settings) {
  GpuMesh& g = m_impl->meshes.at(std::size_t(mesh));
  const Mesh& source = m_scene->meshes[std::size_t(mesh)];
  const NormalSettings key = effectiveNormalSettings(source, settings);
  // Derivative flat shading needs no face streams on the GPU: build them on the CPU, only when asked.
  if (key.mode == NormalMode::Face && !(g.withNormals && g.key == key)) {
    if (g.cpuFaces.indices.empty() && !source.indices.empty()) {
      const auto start = Clock::now();
      g.cpuFaces = buildShadedMesh(source, key);
      ++m_impl->counters.normalRecomputes;
      m_stats.normalsMs += msSince(start);
    }
    return g.cpuFaces;
  }
  ensureUploaded(mesh, settings);
  if (g.shaded.indices.empty() && g.indexCount > 0) {  // released after upload: rebuild the CPU copy only
    g.shaded = buildShadedMesh(source, g.key);
    ++m_impl->counters.normalRecomputes;
  }
  return g.shaded;
}

void Renderer::prepare(const Settings& settings, const std::vector<ShadingNeeds>& needs,
                       const RenderTarget& target) {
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
  // The stand-in has normals, so File stands for every smoothing mode; Face keeps its own variant.
  if (s.normals.mode != NormalMode::Face) s.normals.mode = NormalMode::File;
  s.arrows.show = false;
  s.wireframe = false;
  // The warm-up's draw is no frame of the picture: only its compiles stay counted.
  RenderCounters before = m_impl->counters;
  setScene(&standIn);
  // After drawNextDirect() the straight path is warmed, not the relit one: the first picture needs
  // the first only, and the relit draw that follows it pays for its own programs and targets.
  const bool direct = m_directNext;
  try {
    draw(s, target);
    m_directNext = direct;
  } catch (...) {
    setScene(nullptr);  // never left pointing at the stand-in
    throw;
  }
  setScene(nullptr);
  before.shaderCompiles = m_impl->counters.shaderCompiles;
  m_impl->counters = before;
  m_stats = {};
  m_stats.counters = before;
}

void Renderer::draw(const Settings& settings, const RenderTarget& target, const FrameWindow* window) {
  m_stats = {};
  const auto drawStart = Clock::now();
  Impl& impl = *m_impl;
  ++impl.counters.frames;
  const int width = target.width, height = target.height;
  m_target = target;

  const glm::vec4 bg = settings.output.background;
  target.bind();
  // Premultiplied, so a transparent background leaves anti-aliased edges correct after un-premultiplying.
  glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Nothing to draw: the clear is the picture (no pass, and no relight program to build).
  const bool drawable =
      m_scene != nullptr &&
      std::any_of(m_scene->instances.begin(), m_scene->instances.end(), [&](const MeshInstance& instance) {
        return !m_scene->meshes[std::size_t(instance.mesh)].indices.empty();
      });
  const int fullWidth = window ? window->fullWidth : width, fullHeight = window ? window->fullHeight : height;
  if (m_scene != nullptr)
    m_camera =
        cameraMatrices(settings.camera, m_scene->bounds, float(fullWidth) / float(std::max(fullHeight, 1)));
  if (!drawable) {
    m_stats.counters = impl.counters;
    return;
  }
  // The tile's window of the picture, applied after the camera (a linear map in clip space).
  impl.toWindow = windowToClip(window, width, height);
  impl.viewport = glm::ivec4(0, 0, width, height);
  if (window && viewportReaches(*window, height))
    impl.viewport = glm::ivec4(-window->x, -(fullHeight - window->y - height), fullWidth, fullHeight);

  // validateSettings refuses a zero direction; the fallback only keeps a stray one from the shader.
  glm::vec3 direction(1.0f, 0.0f, 0.0f);
  if (!scaleSafeNormalize(settings.light.direction, direction)) direction = glm::vec3(1.0f, 0.0f, 0.0f);

  // Per-vertex lighting interpolates max(0, N.L) from the corners, which no per-pixel normal can
  // reproduce; multisampled targets would need a per-sample pass: both draw in full (see README).
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  const bool relightable =
      m_options.relight && settings.shading == Shading::Fragment && !multisampled(samples);
  const bool relit = relightable && !m_directNext;
  m_targetsPending = relightable && m_directNext;
  m_directNext = false;
  if (!relit) {
    impl.cached = {};
    rasterize(settings, direction, false);
  } else {
    relight(settings, target, direction);
  }
  for (const MeshInstance& instance : m_scene->instances) {
    const Mesh& mesh = m_scene->meshes[std::size_t(instance.mesh)];
    if (!mesh.indices.empty()) m_stats.triangles += mesh.triangleCount();
  }
  for (const GpuMesh& g : impl.meshes)
    if (g.built) m_stats.fallbackNormals += g.fallbackNormals;

  const glm::ivec4 vp = impl.viewport;
  glViewport(vp.x, vp.y, vp.z, vp.w);
  if (settings.arrows.show) drawArrows(settings, impl.toWindow * clipMatrix(m_camera, glm::mat4(1.0f)));
  if (settings.wireframe) drawWireframe(settings);
  m_stats.drawMs = msSince(drawStart) - m_stats.uploadMs - m_stats.normalsMs;
  m_stats.counters = impl.counters;
}

// The relit frame: when what the targets depend on changed, one rasterisation into them that shades the
// picture too; otherwise one relight pass from them.
void Renderer::relight(const Settings& settings, const RenderTarget& target, const glm::vec3& direction) {
  Impl& impl = *m_impl;
  const int width = target.width, height = target.height;
  TargetsKey key{
      m_camera.view, m_camera.proj, impl.toWindow,         m_camera.viewProj,    impl.viewport,
      width,         height,        settings.normalMatrix, settings.output.srgb, settings.output.background};
  const bool noNormals = readsNoNormals(settings);
  const bool faces = derivativeFaces(settings);
  impl.relitFaces = faces;
  const auto countCompile = [&] {
    ++impl.counters.shaderCompiles;
    ++m_stats.programsBuilt;
  };
  if (!impl.cached.serves(key, settings.normals, faces, noNormals)) {
    impl.targets.ensure(width, height, settings.output.srgb);
    impl.targets.bind();
    glViewport(0, 0, width, height);
    const glm::vec4 bg = settings.output.background;
    impl.targets.clear(glm::vec4(glm::vec3(bg) * bg.a, bg.a));
    rasterize(settings, direction, true);
    target.bind();
    impl.cached = TargetsContent::after(key, settings.normals, faces, noNormals);
    // The rasterisation shaded this frame's picture beside the targets: copied out, no relight pass
    // (whose program is built now, for the light changes to come). With the arrows or the wireframe
    // the relight pass draws it instead, since it also writes the depth they are tested against.
    if (!overlaysNeedDepth(settings)) {
      impl.targets.copyPictureTo(target);
      if (impl.relightPass().prepare(settings, noNormals)) countCompile();
      return;
    }
  }
  const glm::ivec4 rect = coveredRect(m_scene->bounds, glm::dmat4(impl.toWindow) * m_camera.viewProj,
                                      impl.viewport, width, height);
  if (impl.relightPass().draw(impl.targets, target, settings, direction, noNormals, faces, rect))
    countCompile();
  ++impl.counters.relightPasses;
}

// Over 80 lines with its comments: one pass over every instance, each step of a draw in order.
void Renderer::rasterize(const Settings& settings, const glm::vec3& direction, bool targets) {
  Impl& impl = *m_impl;
  ++impl.counters.rasterizations;
  const glm::ivec4 vp = impl.viewport;
  glViewport(vp.x, vp.y, vp.z, vp.w);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Normals are read only by variants that need them; flat faces come from the position's derivatives.
  const bool withNormals = !readsNoNormals(settings) && !derivativeFaces(settings);
  for (const MeshInstance& instance : m_scene->instances) {
    const Mesh& mesh = m_scene->meshes[std::size_t(instance.mesh)];
    if (mesh.indices.empty()) continue;
    ensureStreams(instance.mesh, settings.normals, withNormals);
    const GpuMesh& g = impl.meshes[std::size_t(instance.mesh)];
    const Material& material = materialOf(*m_scene, mesh);
    const Variant v = Variant::of(g.needs, settings, targets);
    const LightingProgram& p = impl.program(v, m_stats);
    p.program->use();

    if (v.texture) {
      GpuTexture& t = impl.textures[std::size_t(material.baseColorTexture)];
      if (!t.uploaded || t.srgb != settings.output.srgb) {
        const auto start = Clock::now();
        uploadTexture(t, m_scene->images[std::size_t(material.baseColorTexture)], settings.output.srgb);
        ++impl.counters.uploads;
        m_stats.uploadMs += msSince(start);
      }
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, t.texture.id());
    }

    // Composed in double and scaled for float (see clipMatrix): any finite float scene draws.
    const glm::mat4 wvp = impl.toWindow * clipMatrix(m_camera, instance.world);
    const glm::mat3 nm = normalMatrix(instance.world, settings.normalMatrix);
    glUniformMatrix4fv(p.wvp, 1, GL_FALSE, glm::value_ptr(wvp));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(nm));
    glUniform4fv(p.baseColor, 1, glm::value_ptr(material.baseColorFactor));
    setLight(p.light, settings.light, direction);

    const bool mirrored = setFaceState(instance.world, material.doubleSided);
    glUniform1f(p.mirror, mirrored ? -1.0f : 1.0f);

    glBindVertexArray(g.vao.id());
    glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glFrontFace(GL_CCW);
}

SurfaceSample Renderer::sampleSurface(int x, int y) const {
  const Impl& impl = *m_impl;
  SurfaceSample sample;
  if (!impl.cached.valid) return sample;  // the last draw drew in full and kept no targets
  const RelightTargets::Texel t = impl.targets.read(x, y, impl.relitFaces, m_target.framebuffer);
  if (!t.covered) return sample;
  // The pixel's centre and depth through the inverse of the scene pass's viewport and clip map.
  const glm::ivec4 vp = impl.viewport;
  const glm::dvec4 ndc((x + 0.5 - vp.x) / vp.z * 2.0 - 1.0, (y + 0.5 - vp.y) / vp.w * 2.0 - 1.0,
                       double(t.depth) * 2.0 - 1.0, 1.0);
  const glm::dvec4 p = glm::inverse(glm::dmat4(impl.toWindow) * m_camera.viewProj) * ndc;
  sample.hit = true;
  sample.position = glm::vec3(glm::dvec3(p) / p.w);
  const float len = glm::length(t.normal);
  sample.normal = len > 0.0f ? t.normal / len : glm::vec3(0.0f);
  return sample;
}

}  // namespace lightlab
