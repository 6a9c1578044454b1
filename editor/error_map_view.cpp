#include "error_map_view.hpp"

#include <lightlab/lightlab_shaders.hpp>

#include "builtin_models.hpp"
#include "gl.hpp"
#include "gl_objects.hpp"
#include "normal_disagreement.hpp"
#include "normal_matrix.hpp"
#include "render_target.hpp"
#include "shader_program.hpp"

namespace lightlab {

namespace {

struct Corner {
  glm::vec3 pos, shade;
  glm::vec4 ref;
};

}  // namespace

struct ErrorMapView::Gl {
  ShaderProgram program{{embedded::k_error_map_vert}, {embedded::k_error_map_frag}, ""};
  struct MeshGl {
    gl::VertexArray vao;
    gl::Buffer vbo;
    GLsizei corners = 0;
    bool disagreement = false;
  };
  std::vector<MeshGl> meshes;
  gl::Framebuffer fbo{gl::NoCreate};
  gl::Texture angles{gl::NoCreate}, colours;
  gl::Renderbuffer depth{gl::NoCreate};
};

ErrorMapView::ErrorMapView() : m_gl(std::make_unique<Gl>()) {}
ErrorMapView::~ErrorMapView() = default;

unsigned ErrorMapView::texture() const {
  return m_gl->colours.id();
}

void ErrorMapView::update(const Scene& scene, std::uint64_t generation, Renderer& renderer,
                          const Settings& settings, const CameraMatrices& camera, glm::ivec2 size) {
  const bool meshesChanged = !m_valid || m_generation != generation || m_normals != settings.normals;
  if (meshesChanged) buildMeshes(scene, renderer, settings.normals);
  if (meshesChanged || m_size != size || !(m_camera == settings.camera) ||
      m_normalMatrix != settings.normalMatrix)
    render(scene, settings, camera, size);
  m_generation = generation;
  m_normals = settings.normals;
  m_normalMatrix = settings.normalMatrix;
  m_camera = settings.camera;
  m_size = size;
  m_valid = true;
}

// One vertex per corner: the shaded mesh's normal beside the original vertex's reference, which the
// corners share (ShadedMesh keeps the mesh's triangle order).
void ErrorMapView::buildMeshes(const Scene& scene, Renderer& renderer, const NormalSettings& normals) {
  m_gl->meshes.clear();
  bool anyFile = false, anyDisagreement = false;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    const ShadedMesh& shaded = renderer.shadedMesh(int(m), normals);
    Gl::MeshGl g;
    g.disagreement = !mesh.hasNormals();
    const std::vector<float> dis =
        g.disagreement ? weightingDisagreementDeg(mesh, normals.weld) : std::vector<float>{};
    std::vector<Corner> corners;
    if (shaded.indices.size() == mesh.indices.size()) {
      corners.resize(mesh.indices.size());
      for (std::size_t c = 0; c < corners.size(); ++c) {
        const std::uint32_t v = mesh.indices[c];
        corners[c].pos = mesh.positions[v];
        corners[c].shade = shaded.vertices[shaded.indices[c]].m_normal;
        corners[c].ref =
            g.disagreement ? glm::vec4(0.0f, 0.0f, 1.0f, dis[v]) : glm::vec4(mesh.normals[v], 0.0f);
      }
    }
    anyDisagreement |= g.disagreement;
    anyFile |= !g.disagreement;
    g.corners = GLsizei(corners.size());
    glBindVertexArray(g.vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(corners.size() * sizeof(Corner)), corners.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Corner),
                          reinterpret_cast<void*>(offsetof(Corner, pos)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Corner),
                          reinterpret_cast<void*>(offsetof(Corner, shade)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Corner),
                          reinterpret_cast<void*>(offsetof(Corner, ref)));
    m_gl->meshes.push_back(std::move(g));
  }
  glBindVertexArray(0);
  // The same answer as the accuracy report's: a built-in's analytic normals are exact, a file's are only
  // what its exporter computed.
  m_measure = anyDisagreement && !anyFile ? ErrorMapMeasure::Disagreement
              : hasExactNormals(scene)    ? ErrorMapMeasure::Exact
                                          : ErrorMapMeasure::FileNormals;
}

void ErrorMapView::render(const Scene& scene, const Settings& settings, const CameraMatrices& camera,
                          glm::ivec2 size) {
  Gl& g = *m_gl;
  if (m_size != size || !g.fbo.id()) {
    g.fbo = gl::Framebuffer();
    g.angles = gl::Texture();
    g.depth = gl::Renderbuffer();
    glBindTexture(GL_TEXTURE_2D, g.angles.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, size.x, size.y, 0, GL_RED, GL_FLOAT, nullptr);
    glBindRenderbuffer(GL_RENDERBUFFER, g.depth.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.x, size.y);
    glBindFramebuffer(GL_FRAMEBUFFER, g.fbo.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.angles.id(), 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth.id());
  }
  // The window is bound again when this returns, also by an exception.
  const gl::ScopedTarget bound({g.fbo.id(), size.x, size.y}, RenderTarget::window(size.x, size.y));
  const float background[4] = {-1.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferfv(GL_COLOR, 0, background);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  g.program.use();
  const glm::mat4 viewProj = camera.proj * camera.view;
  for (const MeshInstance& inst : scene.instances) {
    if (inst.mesh < 0 || std::size_t(inst.mesh) >= g.meshes.size()) continue;
    const Gl::MeshGl& mesh = g.meshes[std::size_t(inst.mesh)];
    const glm::mat4 mvp = viewProj * inst.world;
    const glm::mat3 shade = normalMatrix(inst.world, settings.normalMatrix);
    const glm::mat3 ref = normalMatrix(inst.world, NormalMatrixMode::InverseTranspose);
    glUniformMatrix4fv(g.program.uniform("uMvp"), 1, GL_FALSE, &mvp[0][0]);
    glUniformMatrix3fv(g.program.uniform("uShadeMatrix"), 1, GL_FALSE, &shade[0][0]);
    glUniformMatrix3fv(g.program.uniform("uRefMatrix"), 1, GL_FALSE, &ref[0][0]);
    glUniform1i(g.program.uniform("uDisagreement"), mesh.disagreement ? 1 : 0);
    glBindVertexArray(mesh.vao.id());
    glDrawArrays(GL_TRIANGLES, 0, mesh.corners);
  }
  glBindVertexArray(0);
  std::vector<float> angles(std::size_t(size.x) * std::size_t(size.y));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, size.x, size.y, GL_RED, GL_FLOAT, angles.data());
  m_p99 = errorPercentile99(angles);
  m_scale = errorMapScale(m_p99);
  const std::vector<std::uint8_t> rgba = colourErrorMap(angles, m_scale);
  glBindTexture(GL_TEXTURE_2D, g.colours.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace lightlab
