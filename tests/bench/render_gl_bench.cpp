// Per-frame cost on llvmpipe at 1280x720 (OSMesa), all clearing and finishing, in the same run:
// - BM_RendererDraw against BM_RawDraw (the same shader and streams, one hand-made glDrawElements): the
//   renderer's own per-frame overhead;
// - BM_RawDraw against BM_MinimalShaderDraw (a bare lit shader): what the seed's shader itself costs;
// - what each accuracy option adds per frame: MSAA, per-vertex against per-pixel shading, arrows;
// - BM_RelightVsFullRedraw: a light-only frame (the relight pass) against a full redraw, alternated,
//   and against BM_FullScreenFloor (a constant-colour full-screen triangle), the least any pass costs;
// - BM_VariantVsBranchingShader: the renderer's #define variants against one shader that branches on
//   uniforms (written here only), alternated, per view.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <memory>

#include "bench_util.hpp"
#include "builtin_models.hpp"
#include "gl_objects.hpp"
#include "headless_context.hpp"
#include "lightlab/lightlab_shaders.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"
#include "shader_program.hpp"
#include "timing.hpp"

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

// The renderer's vertex streams of `shaded` uploaded by hand into `vao` (positions at location 0, normals
// at 2, as the lighting shader reads them), `vertices` and `indices`; the VAO is left bound.
void uploadStreams(const ShadedMesh& shaded, const gl::VertexArray& vao, const gl::Buffer& vertices,
                   const gl::Buffer& indices) {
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
}

// The directional light's uniforms of the lighting shaders, set by hand on the bound `program`.
void setLightUniforms(ShaderProgram& program, const DirectionalLight& light) {
  glUniform3fv(program.uniform("gDirectionalLight.Color"), 1, glm::value_ptr(light.color));
  glUniform1f(program.uniform("gDirectionalLight.AmbientIntensity"), light.ambientIntensity);
  glUniform1f(program.uniform("gDirectionalLight.DiffuseIntensity"), light.diffuseIntensity);
  glUniform3fv(program.uniform("gDirectionalLight.Direction"), 1, glm::value_ptr(light.direction));
}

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
  uploadStreams(shaded, vao, vertices, indices);
  program.use();
  const CameraMatrices cam =
      cameraMatrices(CameraSettings{}, sphere(state.range(0)).bounds, float(kWidth) / kHeight);
  const glm::mat4 wvp = cam.proj * cam.view;
  const glm::mat3 nm(1.0f);
  const DirectionalLight light;
  glUniformMatrix4fv(program.uniform("gWVP"), 1, GL_FALSE, glm::value_ptr(wvp));
  glUniformMatrix3fv(program.uniform("gNormalMatrix"), 1, GL_FALSE, glm::value_ptr(nm));
  glUniform4f(program.uniform("gBaseColorFactor"), 1, 1, 1, 1);
  setLightUniforms(program, light);
  timeRawDraws(state, GLsizei(shaded.indices.size()));
}

// The renderer's steady-state full frame: settings unchanged, relighting off, so every frame
// rasterises (uniforms and the draw).
void rendererFrame(benchmark::State& state, const Settings& settings) {
  ensureContext();
  const Scene& scene = sphere(state.range(0));
  OffscreenTarget target(kWidth, kHeight, settings.output.msaa);
  Renderer renderer(RendererOptions{true, false});
  renderer.setScene(&scene);
  renderer.draw(settings, target.renderTarget());  // first frame builds normals, uploads, compiles
  glFinish();
  for (auto _ : state) {
    renderer.draw(settings, target.renderTarget());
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

BENCHMARK(BM_MinimalShaderDraw)->Arg(100000)->Arg(1000000)->Apply(bench::millisecondsFor<1000>);
BENCHMARK(BM_RawDraw)->Arg(100000)->Arg(1000000)->Apply(bench::millisecondsFor<1000>);
BENCHMARK(BM_RendererDraw)->Arg(100000)->Arg(1000000)->Apply(bench::millisecondsFor<1000>);
BENCHMARK(BM_RendererDrawVertexShading)->Arg(100000)->Apply(bench::millisecondsFor<1000>);
BENCHMARK(BM_RendererDrawMsaa4)->Arg(100000)->Apply(bench::millisecondsFor<1000>);
BENCHMARK(BM_RendererDrawArrows)->Arg(100000)->Apply(bench::millisecondsFor<1000>);

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double timedMs(const std::function<void()>& f) {
  const auto start = Clock::now();
  f();
  glFinish();
  return msSince(start);
}

constexpr const char* kFloorFrag = R"(
out vec4 FragColor;
void main() { FragColor = vec4(0.2, 0.4, 0.6, 1.0); })";

// The floor any full-screen pass stands on: one triangle over the viewport, a constant colour, no
// depth, no textures.
class FloorPass {
 public:
  FloorPass() : m_program({embedded::k_relight_vert}, {std::string_view(kFloorFrag)}, "") {}
  void draw() {
    glViewport(0, 0, kWidth, kHeight);
    glDisable(GL_DEPTH_TEST);
    m_program.use();
    glBindVertexArray(m_vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
  }

 private:
  ShaderProgram m_program;
  gl::VertexArray m_vao;
};

void BM_FullScreenFloor(benchmark::State& state) {
  ensureContext();
  OffscreenTarget target(kWidth, kHeight, 0);
  FloorPass floor;
  for (auto _ : state) {
    floor.draw();
    glFinish();
  }
}

// The light moves every frame: one renderer relights, the other (relighting off) redraws in full;
// timed back to back each iteration, so the machine's drift hits both.
void BM_RelightVsFullRedraw(benchmark::State& state) {
  ensureContext();
  const Scene& scene = sphere(state.range(0));
  OffscreenTarget target(kWidth, kHeight, 0);
  Renderer relit, full(RendererOptions{true, false});
  relit.setScene(&scene);
  full.setScene(&scene);
  Settings s = frameSettings();
  relit.draw(s, target.renderTarget());
  full.draw(s, target.renderTarget());
  glFinish();
  FloorPass floor;
  std::vector<double> relightMs, fullMs, ratios, floorRatios;
  int frame = 0;
  for (auto _ : state) {
    const float a = 0.05f * float(++frame);
    s.light.direction = {std::cos(a), -0.3f, std::sin(a)};
    const double r = timedMs([&] { relit.draw(s, target.renderTarget()); });
    const double f = timedMs([&] { full.draw(s, target.renderTarget()); });
    relightMs.push_back(r);
    fullMs.push_back(f);
    ratios.push_back(r / f);
    floorRatios.push_back(r / timedMs([&] { floor.draw(); }));
  }
  if (relit.stats().counters.rasterizations != 1) state.SkipWithError("the light drag rasterised");
  state.counters["relight_ms"] = median(relightMs);
  state.counters["full_ms"] = median(fullMs);
  state.counters["relight_over_full"] = median(ratios);
  state.counters["relight_over_floor"] = median(floorRatios);
}

// Face <-> vertex every iteration, against a steady full redraw, alternated: the switch is one
// rasterisation (derivative flat shading), no recompute and no upload.
void BM_FaceVertexSwitch(benchmark::State& state) {
  ensureContext();
  const Scene& scene = sphere(state.range(0));
  OffscreenTarget target(kWidth, kHeight, 0);
  Renderer switching, steady(RendererOptions{true, false});
  switching.setScene(&scene);
  steady.setScene(&scene);
  Settings s = frameSettings();
  s.normals.mode = NormalMode::Vertex;
  switching.draw(s, target.renderTarget());
  steady.draw(s, target.renderTarget());
  s.normals.mode = NormalMode::Face;
  switching.draw(s, target.renderTarget());  // compiles the face variant
  glFinish();
  const std::uint64_t recomputes = switching.stats().counters.normalRecomputes;
  std::vector<double> switchMs, fullMs, ratios;
  Settings v = frameSettings();
  v.normals.mode = NormalMode::Vertex;
  for (auto _ : state) {
    s.normals.mode = s.normals.mode == NormalMode::Face ? NormalMode::Vertex : NormalMode::Face;
    const double sw = timedMs([&] { switching.draw(s, target.renderTarget()); });
    const double f = timedMs([&] { steady.draw(v, target.renderTarget()); });
    switchMs.push_back(sw);
    fullMs.push_back(f);
    ratios.push_back(sw / f);
  }
  if (switching.stats().counters.normalRecomputes != recomputes) state.SkipWithError("a switch recomputed");
  state.counters["switch_ms"] = median(switchMs);
  state.counters["full_ms"] = median(fullMs);
  state.counters["switch_over_full"] = median(ratios);
}

// The camera orbits every frame: the relit renderer rasterises into its targets (two normals, the
// surface, the picture it copies out), the other draws the picture alone; what keeping the targets costs
// the frames that cannot relight.
void BM_OrbitRelitVsDirect(benchmark::State& state) {
  ensureContext();
  const Scene& scene = sphere(state.range(0));
  OffscreenTarget target(kWidth, kHeight, 0);
  Renderer relit, direct(RendererOptions{true, false});
  relit.setScene(&scene);
  direct.setScene(&scene);
  Settings s = frameSettings();
  s.camera.automatic = false;
  relit.draw(s, target.renderTarget());
  direct.draw(s, target.renderTarget());
  glFinish();
  std::vector<double> relitMs, directMs, ratios;
  int frame = 0;
  for (auto _ : state) {
    const float a = 0.02f * float(++frame);
    s.camera.eye = {3.0f * std::sin(a), 0.5f, 3.0f * std::cos(a)};
    relitMs.push_back(timedMs([&] { relit.draw(s, target.renderTarget()); }));
    directMs.push_back(timedMs([&] { direct.draw(s, target.renderTarget()); }));
    ratios.push_back(relitMs.back() / directMs.back());
  }
  if (relit.stats().counters.rasterizations < std::uint64_t(frame))
    state.SkipWithError("the relit renderer did not rasterise every orbit frame");
  if (!relit.sampleSurface(kWidth / 2, kHeight / 2).hit) state.SkipWithError("no targets were kept");
  state.counters["relit_ms"] = median(relitMs);
  state.counters["direct_ms"] = median(directMs);
  state.counters["relit_over_direct"] = median(ratios);
}

// A model's first picture: a new renderer's first draw (normals, upload, rasterisation), into the
// relight targets or (as lightlab-render's one shot) straight into the picture; alternated.
void BM_FirstDraw(benchmark::State& state) {
  ensureContext();
  const Scene& scene = sphere(state.range(0));
  OffscreenTarget target(kWidth, kHeight, 0);
  const Settings s = frameSettings();
  {  // compiles and JIT-compiles both paths' programs first, as prepare() does before a load ends
    Renderer warm, warmFull(RendererOptions{false, false});
    warm.prepare(s, {ShadingNeeds{}}, target.renderTarget());
    warmFull.prepare(s, {ShadingNeeds{}}, target.renderTarget());
  }
  std::vector<double> relitMs, fullMs, ratios;
  for (auto _ : state) {
    const double r = timedMs([&] {
      Renderer renderer;
      renderer.setScene(&scene);
      renderer.draw(s, target.renderTarget());
      glFinish();
    });
    const double f = timedMs([&] {
      Renderer renderer(RendererOptions{false, false});
      renderer.setScene(&scene);
      renderer.draw(s, target.renderTarget());
      glFinish();
    });
    relitMs.push_back(r);
    fullMs.push_back(f);
    ratios.push_back(r / f);
  }
  state.counters["relit_ms"] = median(relitMs);
  state.counters["one_shot_ms"] = median(fullMs);
  state.counters["relit_over_one_shot"] = median(ratios);
}

// One program for every view, choosing by uniforms at run time: what the #define variants replace.
constexpr const char* kBranchingVert = R"(
layout (location = 0) in vec3 Position;
layout (location = 2) in vec3 Normal;
uniform mat4 gWVP;
uniform mat3 gNormalMatrix;
out vec3 Normal0;
void main() { gl_Position = gWVP * vec4(Position, 1.0); Normal0 = gNormalMatrix * Normal; })";
constexpr const char* kBranchingFrag = R"(
in vec3 Normal0;
uniform vec4 gBaseColorFactor;
uniform int gView;
uniform bool gDoubleSided;
out vec4 FragColor;
void main() {
    vec3 n = Normal0 * inversesqrt(max(dot(Normal0, Normal0), 1e-30));
    if (gDoubleSided && !gl_FrontFacing) n = -n;
    float cosTheta = max(0.0, dot(n, -gDirectionalLight.Direction));
    vec3 ambient = gDirectionalLight.Color * gDirectionalLight.AmbientIntensity;
    vec3 diffuse = gDirectionalLight.Color * gDirectionalLight.DiffuseIntensity * cosTheta;
    vec3 light = gView == VIEW_AMBIENT ? ambient : gView == VIEW_DIFFUSE ? diffuse
               : gView == VIEW_COSINE ? vec3(cosTheta) : gView == VIEW_NORMALS ? n * 0.5 + 0.5
               : ambient + diffuse;
    vec3 color = (gView == VIEW_COSINE || gView == VIEW_NORMALS) ? light : gBaseColorFactor.rgb * light;
    FragColor = vec4(clamp(color, 0.0, 1.0), 1.0); })";

// Long function: the hand-made branching draw's set-up reads best next to its timed loop.
// The view's variant as the renderer builds it (the ambient one reads no normal and is drawn from a
// position-only stream) against the branching shader on the full vertex streams, full redraws each.
void BM_VariantVsBranchingShader(benchmark::State& state) {
  ensureContext();
  const Scene& scene = sphere(state.range(0));
  const ViewMode view = ViewMode(state.range(1));
  OffscreenTarget target(kWidth, kHeight, 0);
  Renderer renderer(RendererOptions{true, false});
  renderer.setScene(&scene);
  Settings s = frameSettings();
  s.view = view;
  renderer.draw(s, target.renderTarget());

  const Mesh& mesh = scene.meshes[0];
  const ShadedMesh shaded = buildShadedMesh(mesh, NormalSettings{});
  ShaderProgram program(
      {embedded::k_lighting_common_glsl, kBranchingVert},
      {"#define VIEW_MODE VIEW_COMBINED\n", embedded::k_lighting_common_glsl, kBranchingFrag}, "");
  gl::VertexArray vao;
  gl::Buffer vertices, indices;
  uploadStreams(shaded, vao, vertices, indices);
  glBindVertexArray(0);
  const glm::mat4 wvp = clipMatrix(renderer.camera(), glm::mat4(1.0f));
  const glm::mat3 nm(1.0f);
  program.use();
  glUniformMatrix4fv(program.uniform("gWVP"), 1, GL_FALSE, glm::value_ptr(wvp));
  glUniformMatrix3fv(program.uniform("gNormalMatrix"), 1, GL_FALSE, glm::value_ptr(nm));
  glUniform4f(program.uniform("gBaseColorFactor"), 1, 1, 1, 1);
  setLightUniforms(program, s.light);
  glUniform1i(program.uniform("gView"), int(view));
  glUniform1i(program.uniform("gDoubleSided"), 0);
  std::vector<double> variantMs, branchingMs, ratios;
  for (auto _ : state) {
    const double v = timedMs([&] { renderer.draw(s, target.renderTarget()); });
    const double b = timedMs([&] {
      glViewport(0, 0, kWidth, kHeight);
      glEnable(GL_DEPTH_TEST);
      glEnable(GL_CULL_FACE);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      program.use();
      glBindVertexArray(vao.id());
      glDrawElements(GL_TRIANGLES, GLsizei(shaded.indices.size()), GL_UNSIGNED_INT, nullptr);
      glBindVertexArray(0);
    });
    variantMs.push_back(v);
    branchingMs.push_back(b);
    ratios.push_back(v / b);
  }
  state.counters["variant_ms"] = median(variantMs);
  state.counters["branching_ms"] = median(branchingMs);
  state.counters["variant_over_branching"] = median(ratios);
}

BENCHMARK(BM_FullScreenFloor)->Apply(bench::millisecondsFor<1000>);
BENCHMARK(BM_RelightVsFullRedraw)->Arg(100000)->Arg(1000000)->Apply(bench::millisecondsFor<2000>);
BENCHMARK(BM_OrbitRelitVsDirect)->Arg(100000)->Arg(1000000)->Apply(bench::millisecondsFor<2000>);
BENCHMARK(BM_FirstDraw)->Arg(1000000)->Unit(benchmark::kMillisecond)->Apply(bench::iterations<5>);
BENCHMARK(BM_FaceVertexSwitch)->Arg(1000000)->Apply(bench::millisecondsFor<2000>);
BENCHMARK(BM_VariantVsBranchingShader)
    ->Args({1000000, int(ViewMode::Combined)})
    ->Args({1000000, int(ViewMode::Ambient)})
    ->Args({1000000, int(ViewMode::Cosine)})
    ->Unit(benchmark::kMillisecond)
    ->Apply(bench::minTime<2000>);

}  // namespace
}  // namespace lightlab

BENCHMARK_MAIN();
