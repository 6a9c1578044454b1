#include "accuracy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "accuracy_detail.hpp"
#include "normal_matrix.hpp"
#include "normals.hpp"
#include "renderer.hpp"

namespace lightlab {
namespace {

using namespace accuracy_detail;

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

  measureRenders(scene, settings, options, report);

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
