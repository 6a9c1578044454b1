#include "reference_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <glm/gtc/constants.hpp>
#include <unordered_map>

#include "error.hpp"
#include "reference_surfaces_detail.hpp"

namespace lightlab {
namespace {

using namespace surface_detail;

// Irregular vertices move up to this share of a grid cell, along the surface.
constexpr double kJitter = 0.3;
// 20 n^2 triangles with n below 2^16 keeps the icosphere's packed keys exact.
constexpr long kMaxTriangles = 20'000'000;

// splitmix64: the same numbers on every platform (std::uniform_real_distribution is not specified).
struct Rng {
  std::uint64_t state;
  double next() {  // in [-1, 1)
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1p-52 - 1.0;
  }
};

struct Point {
  glm::dvec3 p, n;
};
using ParamFn = std::function<Point(double u, double v)>;  // u, v in [0, 1]

// A (u, v) grid over a parametrized surface. A pole row is one vertex (the sphere's poles, a cap's centre).
struct Grid {
  int nu = 2, nv = 2;
  bool wrapU = false, wrapV = false, poleLow = false, poleHigh = false;
};

void addVertex(Mesh& m, const Point& pt) {
  m.positions.emplace_back(pt.p);
  m.normals.emplace_back(glm::normalize(pt.n));
}

// Appends the grid's vertices and triangles; `rng` jitters interior vertices and flips diagonals.
void addGrid(Mesh& m, const Grid& g, const ParamFn& f, Rng* rng) {
  const auto base = std::uint32_t(m.positions.size());
  const int rows = g.wrapV ? g.nv : g.nv + 1, cols = g.wrapU ? g.nu : g.nu + 1;
  std::vector<std::uint32_t> rowStart(static_cast<std::size_t>(rows));
  std::uint32_t next = base;
  for (int j = 0; j < rows; ++j) {
    rowStart[std::size_t(j)] = next;
    const bool pole = (j == 0 && g.poleLow) || (j == g.nv && g.poleHigh);
    if (pole) {
      addVertex(m, f(0.0, double(j) / g.nv));
      ++next;
      continue;
    }
    const bool edgeRow = !g.wrapV && (j == 0 || j == g.nv);
    for (int i = 0; i < cols; ++i) {
      const bool edgeCol = !g.wrapU && (i == 0 || i == g.nu);
      double du = 0.0, dv = 0.0;
      if (rng && !edgeRow) du = edgeCol ? 0.0 : kJitter * rng->next();
      if (rng && !edgeRow) dv = kJitter * rng->next();
      addVertex(m, f((i + du) / g.nu, (j + dv) / g.nv));
      ++next;
    }
  }
  auto at = [&](int i, int j) {
    j = g.wrapV ? j % g.nv : j;
    const bool pole = (j == 0 && g.poleLow) || (j == g.nv && g.poleHigh);
    return rowStart[std::size_t(j)] + (pole ? 0u : std::uint32_t(g.wrapU ? i % g.nu : i));
  };
  for (int j = 0; j < g.nv; ++j)
    for (int i = 0; i < g.nu; ++i) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (a == b)
        m.indices.insert(m.indices.end(), {a, c, d});
      else if (c == d)
        m.indices.insert(m.indices.end(), {a, b, c});
      else if (rng && rng->next() < 0.0)
        m.indices.insert(m.indices.end(), {a, b, d, b, c, d});
      else
        m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
}

// Counter-clockwise seen from outside, whatever order the grid produced.
void orientOutward(Mesh& m) {
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
        c(m.positions[m.indices[t + 2]]);
    const glm::dvec3 n =
        glm::dvec3(m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]]);
    if (glm::dot(glm::cross(b - a, c - a), n) < 0.0) std::swap(m.indices[t + 1], m.indices[t + 2]);
  }
}

glm::dvec3 sphereDir(double u, double v) {  // v from the +Y pole (0) to the -Y pole (1), as makeUvSphere
  const double theta = kPi * v, phi = 2.0 * kPi * u;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}

int sideFor(long triangles, double perSquare) {
  return std::max(3, int(std::lround(std::sqrt(double(triangles) / perSquare))));
}

Mesh makeIcosphere(long triangles, Rng* rng) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const glm::dvec3 v[12] = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  const int n = std::max(1, int(std::lround(std::sqrt(double(triangles) / 20.0))));
  Mesh m;
  m.name = "icosphere";
  // A point is its weights on the icosahedron's corners, sorted by corner: shared edge points are
  // computed from the same terms in the same order on both faces, so they weld exactly. The key packs
  // up to three (corner, weight) pairs of 4 + 16 bits.
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  index.reserve(std::size_t(10) * n * n + 2);
  auto vertex = [&](const int c[3], int wa, int wb) {
    std::pair<int, int> terms[3];
    int count = 0;
    const int w[3] = {wa, wb, n - wa - wb};
    for (int k = 0; k < 3; ++k)
      if (w[k] > 0) terms[count++] = {c[k], w[k]};
    for (int a = 0; a < count; ++a)  // at most three: sorted in place (std::sort trips GCC 12's bounds check)
      for (int b = a + 1; b < count; ++b)
        if (terms[b] < terms[a]) std::swap(terms[a], terms[b]);
    std::uint64_t key = 0;
    for (int k = 0; k < count; ++k)
      key = (key << 20) | (std::uint64_t(terms[k].first) << 16) | std::uint64_t(terms[k].second);
    const auto found = index.find(key);
    if (found != index.end()) return found->second;
    glm::dvec3 p(0.0);
    for (int k = 0; k < count; ++k) p += double(terms[k].second) * v[terms[k].first];
    p = glm::normalize(p);
    const auto id = std::uint32_t(m.positions.size());
    m.positions.emplace_back(p);
    m.normals.emplace_back(p);
    index.emplace(key, id);
    return id;
  };
  for (const auto& f : faces)
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        m.indices.insert(m.indices.end(), {vertex(f, i, j), vertex(f, i + 1, j), vertex(f, i, j + 1)});
        if (i + j + 1 < n)
          m.indices.insert(m.indices.end(),
                           {vertex(f, i + 1, j), vertex(f, i + 1, j + 1), vertex(f, i, j + 1)});
      }
  if (rng) {  // along the sphere: a tangent step, then back onto it
    const double step = kJitter * 1.1 / n;
    for (std::size_t k = 0; k < m.positions.size(); ++k) {
      const glm::dvec3 p(m.positions[k]);
      const glm::dvec3 e1 =
          glm::normalize(glm::cross(p, std::abs(p.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
      const glm::dvec3 e2 = glm::cross(p, e1);
      const glm::dvec3 q = glm::normalize(p + step * (rng->next() * e1 + rng->next() * e2));
      m.positions[k] = glm::vec3(q);
      m.normals[k] = glm::vec3(q);
    }
  }
  orientOutward(m);
  return m;
}

Mesh makeCylinder(long triangles, Rng* rng) {
  const glm::dmat3 frame = cylinderFrame();
  const int nu = sideFor(triangles, 5.0 / 3.0), nv = std::max(1, nu / 3), nc = std::max(1, nu / 4);
  Mesh m;
  m.name = "cylinder";
  auto ring = [](double u) { return glm::dvec2(std::cos(2.0 * kPi * u), std::sin(2.0 * kPi * u)); };
  addGrid(
      m, Grid{nu, nv, true, false, false, false},
      [&](double u, double v) {
        const glm::dvec2 r = ring(u);
        return Point{frame * glm::dvec3(kCylinderRadius * r, kCylinderHalfHeight * (2.0 * v - 1.0)),
                     frame * glm::dvec3(r, 0.0)};
      },
      rng);
  for (double side : {-1.0, 1.0})
    addGrid(
        m, Grid{nu, nc, true, false, true, false},
        [&](double u, double v) {
          return Point{frame * glm::dvec3(kCylinderRadius * v * ring(u), side * kCylinderHalfHeight),
                       frame * glm::dvec3(0.0, 0.0, side)};
        },
        rng);
  orientOutward(m);
  return m;
}

Mesh makeGridSurface(const SurfaceSpec& spec, Rng* rng) {
  Mesh m;
  m.name = toString(spec.kind);
  const long n = spec.triangles;
  switch (spec.kind) {
    case SurfaceKind::UvSphere: {
      const int rings = sideFor(n, 4.0);
      addGrid(
          m, Grid{2 * rings, rings, true, false, true, true},
          [](double u, double v) {
            return Point{sphereDir(u, v), sphereDir(u, v)};
          },
          rng);
      break;
    }
    case SurfaceKind::Ellipsoid: {
      const int rings = sideFor(n, 4.0);
      addGrid(
          m, Grid{2 * rings, rings, true, false, true, true},
          [](double u, double v) {
            const glm::dvec3 s = sphereDir(u, v);
            return Point{kEllipsoidAxes * s, s / kEllipsoidAxes};
          },
          rng);
      break;
    }
    case SurfaceKind::Torus: {
      const int minor = sideFor(n, 4.0);
      addGrid(
          m, Grid{2 * minor, minor, true, true, false, false},
          [](double u, double v) {
            const glm::dvec3 d(std::cos(2 * kPi * u), std::sin(2 * kPi * u), 0.0);
            const glm::dvec3 nrm = std::cos(2 * kPi * v) * d + glm::dvec3(0, 0, std::sin(2 * kPi * v));
            return Point{kTorusR * d + kTorusTube * nrm, nrm};
          },
          rng);
      break;
    }
    case SurfaceKind::HeightField: {
      const int side = sideFor(n, 2.0);
      addGrid(
          m, Grid{side, side, false, false, false, false},
          [](double u, double v) {
            const double x = 2.0 * u - 1.0, y = 2.0 * v - 1.0;
            return Point{{x, y, heightF(x, y)}, heightNormal(x, y)};
          },
          rng);
      m.material = 1;  // open: both sides lit
      break;
    }
    default:
      break;
  }
  orientOutward(m);
  return m;
}

}  // namespace

EnumTable<SurfaceKind> enumNames(SurfaceKind) {
  static constexpr EnumName<SurfaceKind> kKinds[] = {{SurfaceKind::UvSphere, "uvsphere", "uvsphere"},
                                                     {SurfaceKind::Icosphere, "icosphere", "icosphere"},
                                                     {SurfaceKind::Torus, "torus", "torus"},
                                                     {SurfaceKind::Ellipsoid, "ellipsoid", "ellipsoid"},
                                                     {SurfaceKind::HeightField, "heightfield", "heightfield"},
                                                     {SurfaceKind::Cylinder, "cylinder", "cylinder"}};
  return enumTable(kKinds);
}

const std::vector<SurfaceKind>& surfaceKinds() {
  static const std::vector<SurfaceKind> kinds = enumValues<SurfaceKind>();
  return kinds;
}

const char* toString(SurfaceKind kind) {
  return enumName(kind);
}

Mesh makeSurfaceMesh(const SurfaceSpec& spec) {
  Rng rng{spec.seed * 0x2545F4914F6CDD1Dull + std::uint64_t(spec.kind)};
  Rng* jitter = spec.irregular ? &rng : nullptr;
  Mesh m;
  if (spec.kind == SurfaceKind::Icosphere)
    m = makeIcosphere(spec.triangles, jitter);
  else if (spec.kind == SurfaceKind::Cylinder)
    m = makeCylinder(spec.triangles, jitter);
  else
    m = makeGridSurface(spec, jitter);
  return m;
}

Scene makeSurfaceScene(const SurfaceSpec& spec) {
  Scene scene;
  scene.source = std::string("builtin:") + toString(spec.kind) + ":" + std::to_string(spec.triangles) +
                 (spec.irregular ? ":irregular" : "");
  scene.materials.push_back(Material{});
  Material twoSided;
  twoSided.doubleSided = true;
  scene.materials.push_back(twoSided);
  scene.meshes.push_back(makeSurfaceMesh(spec));
  scene.instances.push_back(MeshInstance{0, glm::mat4(1.0f)});
  scene.bounds = computeWorldBounds(scene);
  return scene;
}

bool isSurfaceName(const std::string& name) {
  SurfaceKind kind{};
  return enumFromName(name, kind);
}

SurfaceSpec parseSurfaceSpec(const std::string& spec) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  SurfaceSpec s;
  const std::string where = "builtin:" + spec;
  if (parts[0] == "sphere") parts[0] = "uvsphere";
  if (!enumFromName(parts[0], s.kind)) throw Error(where, "not a reference surface");
  if (parts.size() > 3) throw Error(where, "expected NAME[:TRIANGLES][:irregular]");
  if (parts.size() >= 2) {
    char* end = nullptr;
    const long n = std::strtol(parts[1].c_str(), &end, 10);
    if (parts[1].empty() || *end != '\0' || n < 2 || n > kMaxTriangles)
      throw Error(where, "the triangle count must be a whole number from 2 to 20000000");
    s.triangles = n;
  }
  if (parts.size() == 3) {
    if (parts[2] != "irregular" && parts[2] != "regular")
      throw Error(where, "expected :irregular or :regular");
    s.irregular = parts[2] == "irregular";
  }
  return s;
}

std::optional<SurfaceSpec> surfaceForSource(const std::string& source) {
  const std::string prefix = "builtin:";
  if (source.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string spec = source.substr(prefix.size());
  const std::string name = spec.substr(0, spec.find(':'));
  if (name != "sphere" && !isSurfaceName(name)) return std::nullopt;
  try {
    SurfaceSpec s = parseSurfaceSpec(spec);
    // builtin:sphere and builtin:torus without a count are makeBuiltin's own default sizes; the spec's
    // count only matters for building, and the kind is all the references need.
    return s;
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace lightlab
