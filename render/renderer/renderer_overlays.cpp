// The overlays drawn over the scene: the normal arrows and the wireframe, depth-tested against it.
#include <glm/gtc/type_ptr.hpp>

#include "renderer_impl.hpp"

namespace lightlab {

using namespace detail;

// Two caches: the world-space arrows (per mesh and arrow settings) and their screen-facing triangles
// (per view).
void Renderer::drawArrows(const Settings& settings, const glm::mat4& viewProj) {
  Impl& impl = *m_impl;
  const ArrowSettings& as = settings.arrows;
  const ArrowKey key{true, as.length, as.maxArrows, settings.normalMatrix, settings.normals};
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
  // triangles facing the screen, rebuilt when the view or the scene pass's viewport (draw() sets it
  // for the overlays) changes.
  const glm::ivec4 vp = impl.viewport;
  const bool lines = as.widthPx <= 1.0f && !as.heads;
  const ArrowView view{lines ? glm::mat4(0.0f) : viewProj, lines ? glm::vec4(0.0f) : glm::vec4(vp),
                       as.widthPx, as.heads, lines};
  if (!(impl.arrowView == view)) {
    const std::vector<glm::vec3> points =
        lines ? arrowLinePoints(impl.arrows)
              : arrowTriangles(impl.arrows, viewProj, glm::vec2(float(vp.z), float(vp.w)), as.widthPx,
                               as.heads);
    glBindVertexArray(impl.arrowVao.id());
    glBindBuffer(GL_ARRAY_BUFFER, impl.arrowBuffer.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * sizeof(glm::vec3)), points.data(),
                 GL_STREAM_DRAW);
    ++impl.counters.uploads;
    glEnableVertexAttribArray(kPosition);
    glVertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    impl.arrowVertices = GLsizei(points.size());
    impl.arrowView = view;
  }
  ShaderProgram& p = impl.linesProgram();
  p.use();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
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

void Renderer::drawWireframe(const Settings& settings) {
  (void)settings;
  Impl& impl = *m_impl;
  ++impl.counters.rasterizations;  // a pass over the geometry, if only its edges
  ShaderProgram& p = impl.linesProgram();
  p.use();
  glUniform4f(p.uniform("gColor"), kWireframeColor.r, kWireframeColor.g, kWireframeColor.b, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  // Pulled towards the eye a little, so edges are not lost in the depth of their own faces.
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -1.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  for (const MeshInstance& instance : m_scene->instances) {
    const GpuMesh& g = impl.meshes[std::size_t(instance.mesh)];
    if (!g.built || g.indexCount == 0) continue;
    const glm::mat4 wvp = impl.toWindow * clipMatrix(m_camera, instance.world);
    glUniformMatrix4fv(p.uniform("gViewProj"), 1, GL_FALSE, glm::value_ptr(wvp));
    setFaceState(instance.world,
                 materialOf(*m_scene, m_scene->meshes[std::size_t(instance.mesh)]).doubleSided);
    glBindVertexArray(g.vao.id());
    glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glFrontFace(GL_CCW);
  glDepthFunc(GL_LESS);
}

}  // namespace lightlab
