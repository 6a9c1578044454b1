#include "builtin_models.hpp"

#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/constants.hpp>
#include <string_view>

#include "error.hpp"
#include "lightlab/lightlab_assets.hpp"
#include "reference_surfaces.hpp"

namespace lightlab {
namespace {

// Upper bound for builtin:NAME:TRIANGLES, so a typo cannot ask for gigabytes.
constexpr long kMaxBuiltinTriangles = 20'000'000;

// The built-ins, and whether the normals each carries are its surface's analytic ones: the cube's and
// the plane's flat normals are, like the curved surfaces'; the seed's pyramid carries none.
struct Builtin {
  const char* name;
  bool analyticNormals;
};
constexpr Builtin kBuiltins[] = {
    {"pyramid", false}, {"cube", true},      {"sphere", true},    {"torus", true},       {"plane", true},
    {"uvsphere", true}, {"icosphere", true}, {"ellipsoid", true}, {"heightfield", true}, {"cylinder", true}};

Image pyramidTexture() {
  const std::string_view png = embedded::k_pyramid_texture_png;
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()),
                                          static_cast<int>(png.size()), &w, &h, &channels, 4);
  Image image;
  image.name = "pyramid_texture.png";
  image.srgb = true;
  if (pixels == nullptr) {  // cannot happen with the embedded asset; keep the white fallback anyway
    image.width = image.height = 1;
    image.rgba = {255, 255, 255, 255};
    return image;
  }
  image.width = w;
  image.height = h;
  image.rgba.assign(pixels, pixels + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(pixels);
  return image;
}

// The seed's pyramid (OGLDev tutorial 18): four shared vertices, so vertex normals smooth across
// its edges exactly as in the tutorial; no normals of its own.
Mesh makePyramid() {
  Mesh m;
  m.name = "pyramid";
  m.positions = {
      {-1.0f, -1.0f, 0.5773f}, {0.0f, -1.0f, -1.15475f}, {1.0f, -1.0f, 0.5773f}, {0.0f, 1.0f, 0.0f}};
  m.texcoords = {{0.0f, 0.0f}, {0.5f, 0.0f}, {1.0f, 0.0f}, {0.5f, 1.0f}};
  m.indices = {0, 3, 1, 1, 3, 2, 2, 3, 0, 0, 1, 2};
  m.material = 0;
  return m;
}

// A unit cube with 24 vertices: each face has its own four, so its analytic (file) normals are flat
// and vertex mode shows the difference only once welded.
Mesh makeCube() {
  Mesh m;
  m.name = "cube";
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : axes) {
    // Any unit u perpendicular to n with v = n x u gives u x v = n: counter-clockwise from outside.
    const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(-n.z, 0, n.x);
    const glm::vec3 v = glm::cross(n, u);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const glm::vec2& c : corners) {
      m.positions.push_back(n + c.x * u + c.y * v);
      m.normals.push_back(n);
      m.texcoords.push_back(0.5f * (c + 1.0f));
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

// A square in the XY plane facing +Z (towards the default camera), split into n x n quads.
Mesh makePlane(int n) {
  Mesh m;
  m.name = "plane";
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const glm::vec2 uv(float(i) / n, float(j) / n);
      m.positions.emplace_back(2.0f * uv.x - 1.0f, 2.0f * uv.y - 1.0f, 0.0f);
      m.normals.emplace_back(0.0f, 0.0f, 1.0f);
      m.texcoords.push_back(uv);
    }
  }
  const auto row = static_cast<std::uint32_t>(n + 1);
  for (std::uint32_t j = 0; j < std::uint32_t(n); ++j) {
    for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
      const std::uint32_t a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  m.material = 1;
  return m;
}

// Splits "NAME:COUNT"; COUNT is 0 when absent.
/// The triangle count in `digits`: a whole number from 2 to kMaxBuiltinTriangles, else 0.
long parseCount(const std::string& digits) {
  char* end = nullptr;
  const long count = std::strtol(digits.c_str(), &end, 10);
  if (digits.empty() || *end != '\0' || count < 2 || count > kMaxBuiltinTriangles) return 0;
  return count;
}

void parseSpec(const std::string& spec, std::string& name, long& count) {
  const auto colon = spec.find(':');
  name = spec.substr(0, colon);
  count = 0;
  if (colon == std::string::npos) return;
  count = parseCount(spec.substr(colon + 1));
  if (count == 0) throw Error("builtin:" + spec, "the triangle count must be a whole number from 2 to 20000000");
}

int sideFor(long triangles, int fallback) {
  if (triangles == 0) return fallback;
  return std::max(2, int(std::lround(std::sqrt(double(triangles) / 4.0))));
}

}  // namespace

const std::vector<std::string>& builtinNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const Builtin& b : kBuiltins) all.emplace_back(b.name);
    return all;
  }();
  return names;
}

bool hasExactNormals(const Scene& scene) {
  const std::string prefix = "builtin:";
  if (scene.source.compare(0, prefix.size(), prefix) != 0) return false;
  const std::string name =
      scene.source.substr(prefix.size(), scene.source.find(':', prefix.size()) - prefix.size());
  const auto analytic = std::find_if(std::begin(kBuiltins), std::end(kBuiltins),
                                     [&](const Builtin& b) { return name == b.name && b.analyticNormals; });
  if (analytic == std::end(kBuiltins) || scene.meshes.empty()) return false;
  return std::all_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return m.hasNormals(); });
}

Mesh makeUvSphere(int rings, int segments) {
  Mesh m;
  m.name = "sphere";
  m.positions.reserve(std::size_t(rings - 1) * segments + 2);
  m.positions.emplace_back(0.0f, 1.0f, 0.0f);
  for (int r = 1; r < rings; ++r) {
    const double theta = glm::pi<double>() * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * glm::pi<double>() * s / segments;
      m.positions.emplace_back(std::sin(theta) * std::sin(phi), std::cos(theta),
                               std::sin(theta) * std::cos(phi));
    }
  }
  m.positions.emplace_back(0.0f, -1.0f, 0.0f);
  m.normals = m.positions;  // the analytic normal of the unit sphere is the position
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  auto ringVertex = [segments](int r, int s) {
    return std::uint32_t(1 + (r - 1) * segments + (s % segments));
  };
  m.indices.reserve(std::size_t(6) * segments * (rings - 1));
  for (int s = 0; s < segments; ++s)
    m.indices.insert(m.indices.end(), {0u, ringVertex(1, s), ringVertex(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = ringVertex(r, s), b = ringVertex(r + 1, s), c = ringVertex(r + 1, s + 1),
                          d = ringVertex(r, s + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  for (int s = 0; s < segments; ++s)
    m.indices.insert(m.indices.end(), {ringVertex(rings - 1, s), south, ringVertex(rings - 1, s + 1)});
  return m;
}

Mesh makeTorus(float R, float r, int major, int minor) {
  Mesh m;
  m.name = "torus";
  m.positions.reserve(std::size_t(major) * minor);
  for (int i = 0; i < major; ++i) {
    const double u = 2.0 * glm::pi<double>() * i / major;
    const glm::dvec3 ringDir(std::cos(u), std::sin(u), 0.0);
    for (int j = 0; j < minor; ++j) {
      const double v = 2.0 * glm::pi<double>() * j / minor;
      const glm::dvec3 n = std::cos(v) * ringDir + glm::dvec3(0.0, 0.0, std::sin(v));
      m.positions.emplace_back(glm::dvec3(R) * ringDir + double(r) * n);
      m.normals.emplace_back(n);
    }
  }
  auto at = [major, minor](int i, int j) { return std::uint32_t((i % major) * minor + (j % minor)); };
  m.indices.reserve(std::size_t(6) * major * minor);
  for (int i = 0; i < major; ++i) {
    for (int j = 0; j < minor; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  return m;
}

MeshCost builtinRequest(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return {};
  const long count = parseCount(spec.substr(colon + 1, spec.find(':', colon + 1) - colon - 1));
  if (count == 0) return {};  // makeBuiltin names what is wrong with it
  MeshCost cost;
  cost.triangles = std::uint64_t(count);
  cost.vertices = cost.triangles / 2;
  cost.drawnTriangles = cost.triangles;
  return cost;
}

Scene makeBuiltin(const std::string& spec) {
  std::string name;
  long triangles = 0;
  // The reference surfaces, and any NAME:N:irregular, are reference_surfaces' own.
  const std::string head = spec.substr(0, spec.find(':'));
  if ((isSurfaceName(head) && head != "torus") || std::count(spec.begin(), spec.end(), ':') == 2) {
    Scene surface = makeSurfaceScene(parseSurfaceSpec(spec));
    surface.source = "builtin:" + spec;
    return surface;
  }
  parseSpec(spec, name, triangles);
  Scene scene;
  scene.source = "builtin:" + spec;
  Material textured;
  textured.baseColorTexture = -1;
  scene.materials.push_back(textured);  // 0: the pyramid's, textured below
  Material twoSided;
  twoSided.doubleSided = true;
  scene.materials.push_back(twoSided);  // 1: for open surfaces
  if (name == "pyramid") {
    if (triangles != 0) throw Error(scene.source, "the pyramid has a fixed size");
    scene.images.push_back(pyramidTexture());
    scene.materials[0].baseColorTexture = 0;
    scene.meshes.push_back(makePyramid());
  } else if (name == "cube") {
    if (triangles != 0) throw Error(scene.source, "the cube has a fixed size");
    scene.meshes.push_back(makeCube());
  } else if (name == "sphere") {
    const int rings = sideFor(triangles, 32);
    scene.meshes.push_back(makeUvSphere(rings, 2 * rings));
  } else if (name == "torus") {
    const int minor = sideFor(triangles, 24);
    scene.meshes.push_back(makeTorus(1.0f, 0.4f, 2 * minor, minor));
  } else if (name == "plane") {
    scene.meshes.push_back(
        makePlane(triangles == 0 ? 1 : std::max(1, int(std::lround(std::sqrt(triangles / 2.0))))));
  } else {
    std::string known;
    for (const std::string& n : builtinNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error(scene.source, "unknown built-in model (known: " + known + ")");
  }
  scene.instances.push_back(MeshInstance{0, glm::mat4(1.0f)});
  scene.bounds = computeWorldBounds(scene);
  return scene;
}

}  // namespace lightlab
