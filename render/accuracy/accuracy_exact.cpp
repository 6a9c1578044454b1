#include "accuracy_exact.hpp"

#include <algorithm>
#include <cmath>

#include "accuracy.hpp"
#include "camera.hpp"
#include "reference_surfaces.hpp"
#include "unit_vector.hpp"

namespace lightlab {
namespace {

// The 8-bit value GL stores for a colour in [0, 1] (round to nearest).
std::uint8_t toUnorm8(double c) {
  return std::uint8_t(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

bool modelled(const Scene& scene, const Settings& s) {
  if (s.output.srgb || s.view == ViewMode::Normals) return false;
  if (scene.meshes.size() != 1 || scene.instances.size() != 1) return false;
  if (scene.instances[0].world != glm::mat4(1.0f)) return false;
  const Mesh& m = scene.meshes[0];
  if (!m.colors.empty()) return false;
  if (m.material >= 0 && scene.materials[std::size_t(m.material)].baseColorTexture >= 0) return false;
  return true;
}

glm::dvec3 lightFactor(const Settings& s, const glm::dvec3& n, const glm::dvec3& toLight) {
  const double cosTheta = std::max(0.0, glm::dot(n, toLight));
  const glm::dvec3 color(s.light.color);
  const glm::dvec3 ambient = color * double(s.light.ambientIntensity);
  const glm::dvec3 diffuse = color * double(s.light.diffuseIntensity) * cosTheta;
  switch (s.view) {
    case ViewMode::Ambient:
      return ambient;
    case ViewMode::Diffuse:
      return diffuse;
    case ViewMode::Cosine:
      return glm::dvec3(cosTheta);
    default:
      return ambient + diffuse;
  }
}

// A grid of a size's pixels: a window of `dilate`d or eroded coverage.
std::vector<std::uint8_t> grow(const std::vector<std::uint8_t>& m, int w, int h, int radius, bool value) {
  std::vector<std::uint8_t> out(m);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (bool(m[std::size_t(y) * w + x]) == value) continue;
      bool near = false;
      for (int dy = -radius; dy <= radius && !near; ++dy)
        for (int dx = -radius; dx <= radius && !near; ++dx) {
          const int xx = x + dx, yy = y + dy;
          near = xx >= 0 && yy >= 0 && xx < w && yy < h && bool(m[std::size_t(yy) * w + xx]) == value;
        }
      if (near) out[std::size_t(y) * w + x] = value;
    }
  return out;
}

}  // namespace

std::optional<ExactImage> exactImage(const Scene& scene, const Settings& s, int width, int height) {
  const std::optional<SurfaceSpec> spec = surfaceForSource(scene.source);
  if (!spec || !modelled(scene, s)) return std::nullopt;
  const Mesh& mesh = scene.meshes[0];
  const Material material = mesh.material >= 0 ? scene.materials[std::size_t(mesh.material)] : Material{};
  const glm::dvec3 surface(material.baseColorFactor);
  glm::vec3 direction(1.0f, 0.0f, 0.0f);
  if (!scaleSafeNormalize(s.light.direction, direction)) direction = glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::dvec3 toLight = -glm::dvec3(direction);
  const CameraMatrices cam =
      cameraMatrices(s.camera, scene.bounds, float(width) / float(std::max(height, 1)));
  const glm::dmat4 inv = glm::inverse(cam.viewProj);
  const bool rawView = s.view == ViewMode::Cosine;

  // The colour seen along the ray through (nx, ny) in normalized device coordinates; covered or not.
  auto shade = [&](double nx, double ny, bool& covered) {
    glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
    const glm::dvec3 origin = glm::dvec3(a) / a.w, far = glm::dvec3(b) / b.w;
    covered = false;
    const auto hit = intersectSurface(spec->kind, origin, far - origin);
    if (!hit) return glm::dvec4(s.output.background);
    glm::dvec3 n = hit->normal;
    if (material.doubleSided && glm::dot(n, far - origin) > 0.0) n = -n;
    const glm::dvec3 light = lightFactor(s, n, toLight);
    covered = true;
    return glm::dvec4(glm::clamp(rawView ? light : surface * light, 0.0, 1.0), 1.0);
  };
  ExactImage img;
  img.width = width;
  img.height = height;
  img.rgba.resize(std::size_t(width) * height * 4);
  img.covered.assign(std::size_t(width) * height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      // Pixel centres, as the rasterizer samples them; row 0 is the top.
      bool hit = false;
      const glm::dvec4 c = shade(2.0 * (x + 0.5) / width - 1.0, 1.0 - 2.0 * (y + 0.5) / height, hit);
      const std::size_t p = std::size_t(y) * width + x;
      img.covered[p] = hit;
      for (int k = 0; k < 4; ++k) img.rgba[p * 4 + k] = toUnorm8(c[k]);
    }
  // At the silhouette a pixel shows the average over its area (what MSAA approximates): 4x4 rays.
  const std::vector<std::uint8_t> edges = edgeMask(img.covered, width, height, 1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t p = std::size_t(y) * width + x;
      if (!edges[p]) continue;
      glm::dvec4 sum(0.0);
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          bool hit = false;
          sum += shade(2.0 * (x + (i + 0.5) / 4.0) / width - 1.0, 1.0 - 2.0 * (y + (j + 0.5) / 4.0) / height,
                       hit);
        }
      for (int k = 0; k < 4; ++k) img.rgba[p * 4 + k] = toUnorm8(sum[k] / 16.0);
    }
  return img;
}

ErrorStat pixelErrorStat(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                         const std::vector<std::uint8_t>& mask) {
  ErrorStat e;
  std::vector<int> hist(256, 0);
  double sum = 0.0;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[p * 4 + c]) - int(b[p * 4 + c])));
    ++hist[std::size_t(d)];
    sum += d;
    e.max = std::max(e.max, double(d));
    ++e.samples;
  }
  e.measured = e.samples > 0;
  if (!e.measured) return e;
  e.mean = sum / double(e.samples);
  // The smallest difference at or below which 99% of the pixels lie.
  const std::size_t target = (e.samples * 99 + 99) / 100;
  std::size_t seen = 0;
  for (int d = 0; d < 256; ++d) {
    seen += std::size_t(hist[std::size_t(d)]);
    if (seen >= target) {
      e.p99 = d;
      break;
    }
  }
  return e;
}

std::vector<std::uint8_t> edgeMask(const std::vector<std::uint8_t>& covered, int w, int h, int radius) {
  const std::vector<std::uint8_t> outer = grow(covered, w, h, radius, true);
  const std::vector<std::uint8_t> inner = grow(covered, w, h, radius, false);
  std::vector<std::uint8_t> out(covered.size());
  for (std::size_t p = 0; p < out.size(); ++p) out[p] = outer[p] && !inner[p];
  return out;
}

std::vector<std::uint8_t> interiorMask(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                                       int w, int h, int radius) {
  std::vector<std::uint8_t> both(a.size());
  for (std::size_t p = 0; p < both.size(); ++p) both[p] = a[p] && b[p];
  return grow(both, w, h, radius, false);
}

}  // namespace lightlab
