// The normals measurements: each weighting (and the other weld choice) against the exact normals of a
// built-in (hasExactNormals), the file's normals (a difference, not an error), or, with neither, against each
// other (their disagreement). Builds are timed in alternating rounds.
#include <algorithm>
#include <cmath>

#include "accuracy_detail.hpp"
#include "builtin_models.hpp"
#include "normal_disagreement.hpp"
#include "normals.hpp"

namespace lightlab::accuracy_detail {
namespace {

const std::vector<Weighting> kWeightings = enumValues<Weighting>();  // the table's order

// Vertex mode without crease keeps the mesh's vertex order, so normals compare vertex for vertex.
NormalSettings comparable(Weighting w, bool weld) {
  return NormalSettings{NormalMode::Vertex, w, weld, 180.0f};
}

std::size_t rowOf(Weighting w) {
  return std::size_t(std::find(std::begin(kWeightings), std::end(kWeightings), w) - std::begin(kWeightings));
}

// Per used vertex of every mesh, the angle between `a`'s normal and `b`'s (b = nullptr: the NORMAL).
std::vector<double> anglesOver(const Scene& scene, const std::vector<ShadedMesh>& a,
                               const std::vector<ShadedMesh>* b) {
  std::vector<double> out;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    if (a[m].vertices.size() != mesh.positions.size()) continue;
    if (b ? (*b)[m].vertices.size() != mesh.positions.size() : !mesh.hasNormals()) continue;
    const std::vector<bool> used = usedVertices(mesh);
    for (std::size_t v = 0; v < used.size(); ++v) {
      const glm::vec3 ref = b ? (*b)[m].vertices[v].m_normal : mesh.normals[v];
      if (!used[v] || !usable(ref)) continue;
      out.push_back(angleDeg(glm::dvec3(a[m].vertices[v].m_normal), glm::dvec3(ref)));
    }
  }
  return out;
}

// Per used vertex, the largest of the angles from `rows[i]` to every other row in `others`.
std::vector<double> farthest(const Scene& scene, const std::vector<std::vector<ShadedMesh>>& rows,
                             std::size_t i, const std::vector<std::size_t>& others) {
  std::vector<double> worst;
  for (std::size_t j : others) {
    if (j == i) continue;
    const std::vector<double> a = anglesOver(scene, rows[i], &rows[j]);
    if (worst.empty()) worst.assign(a.size(), 0.0);
    for (std::size_t k = 0; k < a.size() && k < worst.size(); ++k) worst[k] = std::max(worst[k], a[k]);
  }
  return worst;
}

// Per used vertex of every mesh, the weighting rows' disagreement (largestAngleDeg).
std::vector<double> disagreementOver(const Scene& scene, const std::vector<std::vector<ShadedMesh>>& rows) {
  std::vector<double> out;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const Mesh& mesh = scene.meshes[m];
    std::vector<std::vector<glm::vec3>> normals(4);
    for (std::size_t i = 0; i < 4; ++i) {
      if (rows[i][m].vertices.size() != mesh.positions.size()) continue;
      for (const Vertex& v : rows[i][m].vertices) normals[i].push_back(v.m_normal);
    }
    if (std::any_of(normals.begin(), normals.end(), [](const auto& n) { return n.empty(); })) continue;
    const std::vector<bool> used = usedVertices(mesh);
    const std::vector<float> angles = largestAngleDeg(normals, used);
    for (std::size_t v = 0; v < used.size(); ++v)
      if (used[v]) out.push_back(angles[v]);
  }
  return out;
}

}  // namespace

void measureNormals(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                    Progress& progress, AccuracyReport& report) {
  const bool inUse =
      settings.normals.mode == NormalMode::Vertex ||
      (settings.normals.mode == NormalMode::File &&
       std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return !m.hasNormals(); }));
  const bool anyOwn =
      std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return m.hasNormals(); });
  using Measure = AccuracyOptionReport::Measure;
  const Measure measure = !anyOwn                  ? Measure::Disagreement
                          : hasExactNormals(scene) ? Measure::Error
                                                   : Measure::DifferenceFromFile;
  const std::string reference =
      measure == Measure::Error ? "the model's exact normals (a built-in with analytic normals)"
      : measure == Measure::DifferenceFromFile
          ? "the file's own normals (what its exporter computed, not exact): a difference, not an error"
          : "no reference (the model has no normals of its own): each weighting's largest angle to the "
            "others";
  const std::string cost =
      "building the vertex normals and streams of every mesh, median of rounds alternating between the "
      "choices after a warm-up";

  // The rows: the four weightings at the current weld, then the other weld choice at the current
  // weighting (the current weld choice is the weighting row already: measured once).
  std::vector<NormalSettings> configs;
  for (Weighting w : kWeightings) configs.push_back(comparable(w, settings.normals.weld));
  configs.push_back(comparable(settings.normals.weighting, !settings.normals.weld));
  std::vector<std::vector<ShadedMesh>> shaded(configs.size(), std::vector<ShadedMesh>(scene.meshes.size()));
  const std::vector<Timing> times = timeAlternating(
      configs.size(),
      [&](std::size_t i) {
        for (std::size_t m = 0; m < scene.meshes.size(); ++m)
          shaded[i][m] = buildShadedMesh(scene.meshes[m], configs[i]);
      },
      options.runs, options.budgetMs, progress);

  const std::vector<std::size_t> weightingRows = {0, 1, 2, 3};
  auto row = [&](std::size_t i, const std::string& name, bool current) {
    AccuracyChoice c;
    c.name = name;
    c.current = current;
    c.costMs = times[i].median;
    c.costMinMs = times[i].min;
    c.costMaxMs = times[i].max;
    c.settings = settings;
    c.settings.normals.mode = NormalMode::Vertex;
    c.settings.normals.weighting = configs[i].weighting;
    c.settings.normals.weld = configs[i].weld;
    std::vector<double> angles;
    if (measure != Measure::Disagreement)
      angles = anglesOver(scene, shaded[i], nullptr);
    else if (i < 4)
      angles = farthest(scene, shaded, i, weightingRows);
    else  // the other weld choice against the same weighting welded as now
      angles = anglesOver(scene, shaded[i], &shaded[rowOf(settings.normals.weighting)]);
    c.error = statOf(angles);
    return c;
  };

  AccuracyOptionReport w{AccuracyOption::Weighting, "deg", reference, cost, inUse, {}, measure, {}};
  for (std::size_t i = 0; i < 4; ++i)
    w.choices.push_back(
        row(i, toString(configs[i].weighting), configs[i].weighting == settings.normals.weighting));
  std::vector<double> spread = disagreementOver(scene, shaded);
  w.disagreement = statOf(spread);
  report.options.push_back(w);

  AccuracyOptionReport weld{AccuracyOption::Weld, "deg", reference, cost, inUse, {}, measure, {}};
  AccuracyChoice other = row(4, settings.normals.weld ? "off" : "on", false);
  other.note = std::string(settings.normals.weld ? "on" : "off") + " is the weighting row \"" +
               toString(settings.normals.weighting) + "\"";
  if (measure == Measure::Disagreement) other.note += "; the angle is to that row's normals";
  weld.choices.push_back(other);
  report.options.push_back(weld);
}

}  // namespace lightlab::accuracy_detail

namespace lightlab {

std::vector<float> normalDifferenceDeg(const Mesh& mesh, const NormalSettings& normals) {
  if (!mesh.hasNormals()) return {};
  const ShadedMesh s = buildShadedMesh(mesh, accuracy_detail::comparable(normals.weighting, normals.weld));
  std::vector<float> out(mesh.positions.size(), 0.0f);
  const std::vector<bool> used = usedVertices(mesh);
  for (std::size_t v = 0; v < out.size(); ++v)
    if (used[v] && accuracy_detail::usable(mesh.normals[v]))
      out[v] =
          float(accuracy_detail::angleDeg(glm::dvec3(s.vertices[v].m_normal), glm::dvec3(mesh.normals[v])));
  return out;
}

}  // namespace lightlab
