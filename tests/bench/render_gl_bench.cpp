// Per-frame cost on llvmpipe at 1280x720 (OSMesa): the Renderer's frame against one raw draw call of
// the same mesh (own VAO, own minimal program, glDrawElements), both clearing and finishing, in the
// same run. Also what each accuracy option costs per frame: MSAA and per-vertex against per-pixel.
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <memory>

#include "builtin_models.hpp"
#include "headless_context.hpp"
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

void BM_RawDraw(benchmark::State& state) {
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
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glViewport(0, 0, kWidth, kHeight);
  for (auto _ : state) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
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

BENCHMARK(BM_RawDraw)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDraw)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDrawVertexShading)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDrawMsaa4)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_RendererDrawArrows)->Arg(100000)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace lightlab

BENCHMARK_MAIN();
