#include "accuracy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "gl.hpp"
#include "normals.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"

namespace lightlab {
namespace {

using Clock = std::chrono::steady_clock;
using Pixels = std::vector<std::uint8_t>;
using Mask = std::vector<std::uint8_t>;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The angle between two directions, in degrees. atan2 keeps small angles exact where acos of a dot
// product near 1 would round a 1e-4 degree difference up to a hundredth of a degree.
double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

bool usable(const glm::vec3& n) {
  const float len2 = glm::dot(n, n);
  return len2 > 0.0f && std::isfinite(len2);
}

// Everything the measurement changes, put back on destruction (also when a measurement throws).
class GlStateGuard {
 public:
  GlStateGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_draw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_read);
    glGetIntegerv(GL_VIEWPORT, m_viewport);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, m_clear);
    glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vao);
    glGetIntegerv(GL_PACK_ALIGNMENT, &m_pack);
    m_depthTest = glIsEnabled(GL_DEPTH_TEST);
    m_cull = glIsEnabled(GL_CULL_FACE);
  }
  ~GlStateGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(m_draw));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(m_read));
    glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
    glClearColor(m_clear[0], m_clear[1], m_clear[2], m_clear[3]);
    glUseProgram(GLuint(m_program));
    glBindVertexArray(GLuint(m_vao));
    glPixelStorei(GL_PACK_ALIGNMENT, m_pack);
    (m_depthTest ? glEnable : glDisable)(GL_DEPTH_TEST);
    (m_cull ? glEnable : glDisable)(GL_CULL_FACE);
  }
  GlStateGuard(const GlStateGuard&) = delete;
  GlStateGuard& operator=(const GlStateGuard&) = delete;

 private:
  GLint m_draw = 0, m_read = 0, m_viewport[4] = {0, 0, 0, 0}, m_program = 0, m_vao = 0, m_pack = 4;
  GLfloat m_clear[4] = {0, 0, 0, 0};
  GLboolean m_depthTest = GL_FALSE, m_cull = GL_FALSE;
};

// ---- normals --------------------------------------------------------------------------------------

// Angular error of the vertex normals in `shaded` against each mesh's own NORMAL, at the vertices
// triangles use (an unused vertex gets the fallback normal and would count as error it is not).
// Needs shaded[i] in the vertex order of mesh i: Vertex mode without crease keeps it.
ErrorStat normalError(const Scene& scene, const std::vector<ShadedMesh>& shaded) {
  ErrorStat e;
  double sum = 0.0;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    if (mesh.normals.size() != mesh.positions.size() || shaded[m].vertices.size() != mesh.positions.size())
      continue;
    std::vector<bool> used(mesh.positions.size(), false);
    for (std::uint32_t i : mesh.indices) used[i] = true;
    for (std::size_t v = 0; v < used.size(); ++v) {
      if (!used[v] || !usable(mesh.normals[v])) continue;
      const double a = angleDeg(glm::dvec3(shaded[m].vertices[v].m_normal), glm::dvec3(mesh.normals[v]));
      sum += a;
      e.max = std::max(e.max, a);
      ++e.samples;
    }
  }
  e.measured = e.samples > 0;
  e.mean = e.measured ? sum / double(e.samples) : 0.0;
  return e;
}

// Builds every mesh's streams `runs` times (fewer when a build is slow) and keeps the last result.
double timeBuilds(const Scene& scene, const NormalSettings& ns, int runs, std::vector<ShadedMesh>& out) {
  std::vector<double> times;
  out.assign(scene.meshes.size(), ShadedMesh{});
  for (int r = 0; r < std::max(1, runs); ++r) {
    const auto start = Clock::now();
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) out[m] = buildShadedMesh(scene.meshes[m], ns);
    times.push_back(msSince(start));
    // A million-triangle mesh takes a good part of a second per build: a few runs say enough.
    if (r == 0 && times[0] > 200.0) break;
    if (r == 2 && times[0] > 40.0) break;
  }
  return median(times);
}

bool anyMeshSmoothed(const Scene& scene, NormalMode mode) {
  if (mode == NormalMode::Vertex) return true;
  if (mode == NormalMode::Face) return false;
  for (const Mesh& m : scene.meshes)
    if (m.normals.size() != m.positions.size()) return true;  // File falls back to Vertex here
  return false;
}

bool anyReference(const Scene& scene) {
  for (const Mesh& m : scene.meshes)
    if (!m.normals.empty() && m.normals.size() == m.positions.size()) return true;
  return false;
}

void measureNormals(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                    AccuracyReport& report) {
  const bool inUse = anyMeshSmoothed(scene, settings.normals.mode);
  const std::string reference = anyReference(scene)
                                    ? "the mesh's own NORMAL attribute (analytic on the built-ins)"
                                    : "no reference: the model has no normals of its own";
  const std::string cost = "buildShadedMesh for all meshes (vertex mode, crease off), median of runs";
  std::vector<ShadedMesh> shaded;

  AccuracyOptionReport w{AccuracyOption::Weighting, "deg", reference, cost, inUse, {}};
  for (Weighting wt : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
    // Crease off keeps the vertex order, so normals compare vertex for vertex with the file's.
    const NormalSettings ns{NormalMode::Vertex, wt, settings.normals.weld, 180.0f};
    AccuracyChoice c;
    c.name = toString(wt);
    c.current = wt == settings.normals.weighting;
    c.costMs = timeBuilds(scene, ns, options.runs, shaded);
    c.error = normalError(scene, shaded);
    w.choices.push_back(c);
  }
  report.options.push_back(w);

  AccuracyOptionReport weld{AccuracyOption::Weld, "deg", reference, cost, inUse, {}};
  for (bool on : {false, true}) {
    const NormalSettings ns{NormalMode::Vertex, settings.normals.weighting, on, 180.0f};
    AccuracyChoice c;
    c.name = on ? "on" : "off";
    c.current = on == settings.normals.weld;
    c.costMs = timeBuilds(scene, ns, options.runs, shaded);
    c.error = normalError(scene, shaded);
    weld.choices.push_back(c);
  }
  report.options.push_back(weld);
}

// ---- normal matrix --------------------------------------------------------------------------------

void measureNormalMatrix(const Scene& scene, const Settings& settings, AccuracyReport& report) {
  AccuracyOptionReport r{AccuracyOption::NormalMatrix,
                         "deg",
                         "the inverse transpose: largest angle between the two transformed normals over "
                         "every instance's vertex normals (current normal settings)",
                         "computing the instances' normal matrices for one frame (timed over 1e5 calls)",
                         true,
                         {}};
  std::vector<ShadedMesh> shaded(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    shaded[m] = buildShadedMesh(scene.meshes[m], settings.normals);

  for (NormalMatrixMode mode : {NormalMatrixMode::InverseTranspose, NormalMatrixMode::World}) {
    AccuracyChoice c;
    c.name = toString(mode);
    c.current = mode == settings.normalMatrix;
    c.reference = mode == NormalMatrixMode::InverseTranspose;
    double sum = 0.0;
    for (const MeshInstance& inst : scene.instances) {
      const glm::dmat3 exact(normalMatrix(inst.world, NormalMatrixMode::InverseTranspose));
      const glm::dmat3 chosen(normalMatrix(inst.world, mode));
      for (const Vertex& v : shaded[std::size_t(inst.mesh)].vertices) {
        const glm::dvec3 a = exact * glm::dvec3(v.m_normal), b = chosen * glm::dvec3(v.m_normal);
        if (glm::dot(a, a) == 0.0 || glm::dot(b, b) == 0.0) continue;
        const double angle = angleDeg(a, b);
        sum += angle;
        c.error.max = std::max(c.error.max, angle);
        ++c.error.samples;
      }
    }
    c.error.measured = c.error.samples > 0;
    c.error.mean = c.error.measured ? sum / double(c.error.samples) : 0.0;

    // One call takes nanoseconds: time many and scale to the frame's instance count.
    constexpr int kCalls = 100000;
    const std::size_t count = std::max<std::size_t>(1, scene.instances.size());
    std::vector<glm::mat4> worlds;
    for (const MeshInstance& inst : scene.instances) worlds.push_back(inst.world);
    if (worlds.empty()) worlds.emplace_back(1.0f);
    volatile float sink = 0.0f;  // keeps the calls from being optimized away
    const auto start = Clock::now();
    float acc = 0.0f;
    for (int i = 0; i < kCalls; ++i) acc += normalMatrix(worlds[std::size_t(i) % worlds.size()], mode)[0][0];
    const double total = msSince(start);
    sink = acc;
    (void)sink;
    c.costMs = total / kCalls * double(count);
    r.choices.push_back(c);
  }
  report.options.push_back(r);
}

// ---- renders --------------------------------------------------------------------------------------

// Reads the bound single-sample framebuffer's depth: 1 where something was drawn, rows top to bottom.
Mask coverageMask(int w, int h) {
  std::vector<float> depth(std::size_t(w) * h);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  Mask mask(depth.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      mask[std::size_t(h - 1 - y) * w + x] = depth[std::size_t(y) * w + x] < 1.0f ? 1 : 0;
  return mask;
}

// Grows a mask by one pixel, so the anti-aliased fringe just outside a silhouette counts too.
Mask dilate(const Mask& m, int w, int h) {
  Mask out(m.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool any = false;
      for (int dy = -1; dy <= 1 && !any; ++dy)
        for (int dx = -1; dx <= 1 && !any; ++dx) {
          const int xx = x + dx, yy = y + dy;
          any = xx >= 0 && yy >= 0 && xx < w && yy < h && m[std::size_t(yy) * w + xx];
        }
      out[std::size_t(y) * w + x] = any;
    }
  return out;
}

// Per pixel, the largest channel difference in 0..255, averaged and maximized over the mask.
ErrorStat pixelDifference(const Pixels& a, const Pixels& b, const Mask& mask) {
  ErrorStat e;
  double sum = 0.0;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[p * 4 + c]) - int(b[p * 4 + c])));
    sum += d;
    e.max = std::max(e.max, double(d));
    ++e.samples;
  }
  e.measured = e.samples > 0;
  e.mean = e.measured ? sum / double(e.samples) : 0.0;
  return e;
}

// Samples the bound draw framebuffer really has: drivers round requests (llvmpipe has only 4x).
int boundSamples() {
  GLint s = 0;
  glGetIntegerv(GL_SAMPLES, &s);
  return s;
}

struct Timed {
  Pixels pixels;
  double ms = 0.0;
};

// One warm-up frame (shader compile, upload), then `frames` timed ones; `withReadback` puts the
// resolve and readback inside the timing.
Timed timeFrames(Renderer& renderer, const Settings& s, const OffscreenTarget& target, int frames,
                 bool withReadback) {
  target.bind();
  renderer.draw(s, target.width(), target.height());
  glFinish();
  std::vector<double> times;
  Timed out;
  for (int i = 0; i < std::max(1, frames); ++i) {
    target.bind();
    const auto start = Clock::now();
    renderer.draw(s, target.width(), target.height());
    if (withReadback)
      out.pixels = target.readRgba();
    else
      glFinish();
    times.push_back(msSince(start));
  }
  if (!withReadback) out.pixels = target.readRgba();
  out.ms = median(times);
  return out;
}

void measureShading(Renderer& renderer, const Settings& base, const AccuracyOptions& options,
                    AccuracyReport& report) {
  AccuracyOptionReport r{
      AccuracyOption::Shading,
      "/255",
      "per-fragment shading (the seed's Phong shading): largest channel difference a pixel, "
      "over covered pixels, no MSAA",
      "one frame, glFinish'ed, median after a warm-up frame (no readback)",
      true,
      {}};
  OffscreenTarget target(options.width, options.height, 0);
  Settings s = base;
  s.output.msaa = 0;
  s.shading = Shading::Fragment;
  const Timed fragment = timeFrames(renderer, s, target, options.frames, false);
  // The target still holds the last fragment frame's depth.
  const Mask mask = coverageMask(target.width(), target.height());
  s.shading = Shading::Vertex;
  const Timed vertex = timeFrames(renderer, s, target, options.frames, false);

  AccuracyChoice f{"fragment", base.shading == Shading::Fragment, true, {}, fragment.ms, ""};
  f.error = pixelDifference(fragment.pixels, fragment.pixels, mask);
  AccuracyChoice v{"vertex", base.shading == Shading::Vertex, false, {}, vertex.ms, ""};
  v.error = pixelDifference(vertex.pixels, fragment.pixels, mask);
  r.choices = {f, v};
  report.options.push_back(r);
}

// A render with at least 16 samples a pixel: 16x MSAA where the driver has it, otherwise the largest
// MSAA at 2x2 (or more) the size, box-filtered down.
Pixels referenceRender(Renderer& renderer, const Settings& s, int w, int h, std::string& what) {
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (maxSamples >= 16) {
    OffscreenTarget target(w, h, 16);
    target.bind();
    renderer.draw(s, w, h);
    what = "16x MSAA";
    return target.readRgba();
  }
  const int perPixel = std::max(1, int(maxSamples));
  int f = 1;
  while (f * f * perPixel < 16 && f < 4) ++f;
  const int limit = OffscreenTarget::maxSize();
  while (f > 1 && (w * f > limit || h * f > limit)) --f;
  OffscreenTarget target(w * f, h * f, perPixel);
  target.bind();
  renderer.draw(s, target.width(), target.height());
  const int actual = std::max(1, boundSamples());
  const Pixels big = target.readRgba();
  what = std::to_string(f) + "x" + std::to_string(f) + " supersampled " + std::to_string(actual) +
         "x MSAA (" + std::to_string(f * f * actual) + " samples a pixel)";
  if (f == 1) return big;
  Pixels out(std::size_t(w) * h * 4);
  const int bw = w * f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < f; ++dy)
          for (int dx = 0; dx < f; ++dx) sum += big[(std::size_t(y * f + dy) * bw + (x * f + dx)) * 4 + c];
        out[(std::size_t(y) * w + x) * 4 + c] = std::uint8_t((sum + f * f / 2) / (f * f));
      }
  return out;
}

void measureMsaa(Renderer& renderer, const Settings& base, const AccuracyOptions& options,
                 AccuracyReport& report) {
  Settings s = base;
  const int w = options.width, h = options.height;
  std::string what;
  s.output.msaa = 16;
  const Pixels reference = referenceRender(renderer, s, w, h, what);
  AccuracyOptionReport r{AccuracyOption::Msaa,
                         "/255",
                         what +
                             ": largest channel difference a pixel, over covered pixels and one pixel "
                             "around them",
                         "one frame including the resolve and readback, median after a warm-up frame",
                         true,
                         {}};

  std::vector<int> choices = options.msaaChoices;
  const int current = base.output.msaa <= 1 ? 0 : base.output.msaa;
  if (std::find(choices.begin(), choices.end(), current) == choices.end()) choices.push_back(current);
  Mask mask;
  std::vector<Timed> results;
  std::vector<int> actual;
  for (int samples : choices) {
    OffscreenTarget target(w, h, samples);
    target.bind();
    actual.push_back(boundSamples());
    s.output.msaa = samples;
    results.push_back(timeFrames(renderer, s, target, options.frames, true));
    if (mask.empty() && samples <= 1) {  // the single-sample target still holds its depth
      target.bind();
      mask = dilate(coverageMask(w, h), w, h);
    }
  }
  if (mask.empty()) {  // no 0x choice asked for: take the coverage from a plain render
    OffscreenTarget target(w, h, 0);
    target.bind();
    s.output.msaa = 0;
    renderer.draw(s, w, h);
    mask = dilate(coverageMask(w, h), w, h);
  }
  for (std::size_t i = 0; i < choices.size(); ++i) {
    AccuracyChoice c;
    c.name = std::to_string(choices[i]);
    c.current = choices[i] == current;
    c.costMs = results[i].ms;
    c.error = pixelDifference(results[i].pixels, reference, mask);
    const int requested = choices[i] <= 1 ? 0 : choices[i];
    if (actual[i] != requested)
      c.note = actual[i] > 1 ? "runs as " + std::to_string(actual[i]) + "x" : "runs without MSAA";
    r.choices.push_back(c);
  }
  report.options.push_back(r);
}

}  // namespace

const char* toString(AccuracyOption option) {
  switch (option) {
    case AccuracyOption::Weighting:
      return "weighting";
    case AccuracyOption::Weld:
      return "weld";
    case AccuracyOption::Shading:
      return "shading";
    case AccuracyOption::Msaa:
      return "msaa";
    case AccuracyOption::NormalMatrix:
      return "normal-matrix";
  }
  return "?";
}

const AccuracyOptionReport* AccuracyReport::find(AccuracyOption option) const {
  for (const AccuracyOptionReport& o : options)
    if (o.option == option) return &o;
  return nullptr;
}

glm::ivec2 accuracyRenderSize(int width, int height) {
  width = std::max(1, width);
  height = std::max(1, height);
  const double scale = std::min({1.0, 1280.0 / width, 720.0 / height});
  return {std::max(1, int(std::lround(width * scale))), std::max(1, int(std::lround(height * scale)))};
}

AccuracyReport measureAccuracy(const Scene& scene, const Settings& settings, const AccuracyOptions& options) {
  const auto start = Clock::now();
  AccuracyReport report;
  report.scene = scene.source;
  report.width = options.width;
  report.height = options.height;
  report.glRenderer = Renderer::glRendererName();

  measureNormals(scene, settings, options, report);

  {
    const GlStateGuard guard;
    // A renderer of its own: the caller's caches and uploads stay as they were.
    Renderer renderer(RendererOptions{false});
    renderer.setScene(&scene);
    Settings s = settings;
    s.arrows.show = false;  // the arrows are lines over the surface, not part of its shading
    s.output.background.a = 1.0f;
    measureShading(renderer, s, options, report);
    measureMsaa(renderer, s, options, report);
  }

  measureNormalMatrix(scene, settings, report);
  // Present the options in the order the UI lists them.
  const AccuracyOption order[] = {AccuracyOption::Weighting, AccuracyOption::Weld, AccuracyOption::Shading,
                                  AccuracyOption::Msaa, AccuracyOption::NormalMatrix};
  std::stable_sort(report.options.begin(), report.options.end(),
                   [&](const AccuracyOptionReport& a, const AccuracyOptionReport& b) {
                     return std::find(std::begin(order), std::end(order), a.option) <
                            std::find(std::begin(order), std::end(order), b.option);
                   });
  report.measureMs = msSince(start);
  return report;
}

std::string accuracyToJson(const AccuracyReport& report) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["scene"] = report.scene;
  j["size"] = {report.width, report.height};
  j["renderer"] = report.glRenderer;
  j["measure_ms"] = report.measureMs;
  Json options = Json::array();
  for (const AccuracyOptionReport& o : report.options) {
    Json oj;
    oj["option"] = toString(o.option);
    oj["in_use"] = o.inUse;
    oj["error_unit"] = o.errorUnit;
    oj["reference"] = o.reference;
    oj["cost"] = o.cost;
    Json choices = Json::array();
    for (const AccuracyChoice& c : o.choices) {
      Json cj;
      cj["choice"] = c.name;
      cj["current"] = c.current;
      cj["reference"] = c.reference;
      if (c.error.measured)
        cj["error"] = {{"mean", c.error.mean}, {"max", c.error.max}, {"samples", c.error.samples}};
      else
        cj["error"] = nullptr;  // no reference to measure against
      cj["cost_ms"] = c.costMs;
      if (!c.note.empty()) cj["note"] = c.note;
      choices.push_back(cj);
    }
    oj["choices"] = choices;
    options.push_back(oj);
  }
  j["options"] = options;
  return j.dump(2) + "\n";
}

}  // namespace lightlab
