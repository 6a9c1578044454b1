// Per-frame cost on llvmpipe at 1280x720 (OSMesa), all clearing and finishing, in the same run:
// - BM_RendererDraw against BM_RawDraw (the same shader and streams, one hand-made glDrawElements): the
//   renderer's own per-frame overhead;
// - BM_RawDraw against BM_MinimalShaderDraw (a bare lit shader): what the seed's shader itself costs;
// - what each accuracy option adds per frame: MSAA, per-vertex against per-pixel shading, arrows.
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <memory>

#include "builtin_models.hpp"
#include "headless_context.hpp"
#include "lightlab/lightlab_shaders.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"
#include "shader_program.hpp"

namespace lightlab {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

void ensureContext() {
  static auto context = std::make_unique<HeadlessContext>();
}

const Scene& sphere(long triangles) {
  static std::map<long, std::unique_ptr<Scene>> cache;
  auto& slot = cache[triangles];
  if (!slot) slot = std::make_unique<Scene>(makeBuiltin("sphere:" + std::to_string(triangles)));
  return *slot;
}

constexpr const char* kRawVert = R"(
layout (location = 0) in vec3 Position;
layout (location = 2) in vec3 Normal;
uniform mat4 gWVP;
out vec3 Normal0;
void main() { gl_Position = gWVP * vec4(Position, 1.0); Normal0 = Normal; })";
constexpr const char* kRawFrag = R"(
in vec3 Normal0;
out vec4 FragColor;
void main() { FragColor = vec4(vec3(0.1 + 0.8 * max(0.0, dot(normalize(Normal0), vec3(-1, 0, 0)))), 1.0); })";

// The timed loop of the hand-made draws: clear, one glDrawElements of the bound VAO and program, finish.
void timeRawDraws(benchmark::State& state, GLsizei indexCount) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glViewport(0, 0, kWidth, kHeight);
  for (auto _ : state) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
    glFinish();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// A minimal lit shader on separate position and normal arrays: what drawing this mesh costs at all.
void BM_MinimalShaderDraw(benchmark::State& state) {
  ensureContext();
  const Mesh& mesh = sphere(state.range(0)).meshes[0];
  OffscreenTarget target(kWidth, kHeight, 0);
  ShaderProgram program({kRawVert}, {kRawFrag}, "");
  gl::VertexArray vao;
  gl::Buffer positions, normals, indices;
  glBindVertexArray(vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, positions.id());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.positions.size() * 12), mesh.positions.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  glEnableVertexAttribArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, normals.id());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.normals.size() * 12), mesh.normals.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  glEnableVertexAttribArray(2);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(),
               GL_STATIC_DRAW);
  program.use();
  const float d = 1.0f / std::sin(glm::radians(22.5f));
  const glm::mat4 wvp = glm::perspective(glm::radians(45.0f), float(kWidth) / kHeight, d - 1.5f, d + 1.5f) *
                        glm::lookAt(glm::vec3(0, 0, d), glm::vec3(0), glm::vec3(0, 1, 0));
  glUniformMatrix4fv(program.uniform("gWVP"), 1, GL_FALSE, glm::value_ptr(wvp));
  timeRawDraws(state, GLsizei(mesh.indices.size()));
}

// The renderer's own shader and vertex streams, set up once by hand, then only clear + draw + finish:
// the floor the Renderer's per-frame overhead (state, uniforms, caches) is measured against.
void BM_RawDraw(benchmark::State& state) {
  ensureContext();
  const Mesh& mesh = sphere(state.range(0)).meshes[0];
  const ShadedMesh shaded = buildShadedMesh(mesh, NormalSettings{});
  OffscreenTarget target(kWidth, kHeight, 0);
  const std::string defines = "#define VIEW_MODE VIEW_COMBINED\n";  // the VIEW_* come with lighting_common
  ShaderProgram program({embedded::k_lighting_common_glsl, embedded::k_lighting_vert},
                        {embedded::k_lighting_common_glsl, embedded::k_lighting_frag}, defines);
  gl::VertexArray vao;
  gl::Buffer vertices, indices;
  glBindVertexArray(vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices.id());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(shaded.vertices.size() * sizeof(Vertex)), shaded.vertices.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, m_pos)));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, m_normal)));
  glEnableVertexAttribArray(2);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(shaded.indices.size() * 4), shaded.indices.data(),
               GL_STATIC_DRAW);
  program.use();
  const CameraMatrices cam =
      cameraMatrices(CameraSettings{}, sphere(state.range(0)).bounds, float(kWidth) / kHeight);
  const glm::mat4 wvp = cam.proj * cam.view;
  const glm::mat3 nm(1.0f);
  const DirectionalLight light;
  glUniformMatrix4fv(program.uniform("gWVP"), 1, GL_FALSE, glm::value_ptr(wvp));
  glUniformMatrix3fv(program.uniform("gNormalMatrix"), 1, GL_FALSE, glm::value_ptr(nm));
  glUniform4f(program.uniform("gBaseColorFactor"), 1, 1, 1, 1);
  glUniform3fv(program.uniform("gDirectionalLight.Color"), 1, glm::value_ptr(light.color));
  glUniform1f(program.uniform("gDirectionalLight.AmbientIntensity"), light.ambientIntensity);
  glUniform1f(program.uniform("gDirectionalLight.DiffuseIntensity"), light.diffuseIntensity);
  glUniform3fv(program.uniform("gDirectionalLight.Direction"), 1, glm::value_ptr(light.direction));
  timeRawDraws(state, GLsizei(shaded.indices.size()));
}

// The renderer's steady-state frame: settings unchanged, so only uniforms and the draw.
void rendererFrame(benchmark::State& state, const Settings& settings) {
  ensureContext();
  const Scene& scene = sphere(state.range(0));
  OffscreenTarget target(kWidth, kHeight, settings.output.msaa);
  Renderer renderer;
  renderer.setScene(&scene);
  renderer.draw(settings, kWidth, kHeight);  // first frame builds normals, uploads, compiles
  glFinish();
  for (auto _ : state) {
    renderer.draw(settings, kWidth, kHeight);
    glFinish();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

Settings frameSettings() {
  Settings s;
  s.output.msaa = 0;
  s.normals.mode = NormalMode::File;
  return s;
}

void BM_RendererDraw(benchmark::State& state) {
  rendererFrame(state, frameSettings());
}
void BM_RendererDrawVertexShading(benchmark::State& state) {
  Settings s = frameSettings();
  s.shading = Shading::Vertex;
  rendererFrame(state, s);
}
void BM_RendererDrawMsaa4(benchmark::State& state) {
  Settings s = frameSettings();
  s.output.msaa = 4;
  rendererFrame(state, s);
}
void BM_RendererDrawArrows(benchmark::State& state) {
  Settings s = frameSettings();
  s.arrows.show = true;
  rendererFrame(state, s);
}

BENCHMARK(BM_MinimalShaderDraw)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RawDraw)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDraw)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDrawVertexShading)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDrawMsaa4)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDrawArrows)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace lightlab

BENCHMARK_MAIN();
