#include "probe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "arcball.hpp"

namespace lightlab {

Ray pixelRay(const glm::mat4& view, const glm::mat4& proj, glm::vec2 pixel, glm::vec2 viewportSize) {
  const glm::mat4 inv = glm::inverse(proj * view);
  const float x = 2.0f * pixel.x / std::max(viewportSize.x, 1.0f) - 1.0f;
  const float y = 1.0f - 2.0f * pixel.y / std::max(viewportSize.y, 1.0f);
  glm::vec4 a = inv * glm::vec4(x, y, -1.0f, 1.0f);
  glm::vec4 b = inv * glm::vec4(x, y, 1.0f, 1.0f);
  Ray r;
  if (a.w == 0.0f || b.w == 0.0f) return r;
  const glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
  r.origin = pa;
  glm::vec3 d;
  if (normalizedDirection(pb - pa, d)) r.direction = d;
  return r;
}

bool projectToPixel(const glm::mat4& view, const glm::mat4& proj, const glm::vec3& world,
                    glm::vec2 viewportSize, glm::vec2& pixel) {
  const glm::vec4 c = proj * view * glm::vec4(world, 1.0f);
  if (!(c.w > 0.0f)) return false;
  const glm::vec3 ndc = glm::vec3(c) / c.w;
  pixel = {(ndc.x * 0.5f + 0.5f) * viewportSize.x, (0.5f - ndc.y * 0.5f) * viewportSize.y};
  return std::isfinite(pixel.x) && std::isfinite(pixel.y);
}

namespace {

bool rayBox(const Ray& r, const Bounds& b, float maxT) {
  if (b.empty()) return false;
  float t0 = 0.0f, t1 = maxT;
  for (int i = 0; i < 3; ++i) {
    const float inv = 1.0f / r.direction[i];
    float tn = (b.min[i] - r.origin[i]) * inv, tf = (b.max[i] - r.origin[i]) * inv;
    if (tn > tf) std::swap(tn, tf);
    // NaN (0 * inf) fails both comparisons and leaves the interval unchanged, as wanted.
    if (tn > t0) t0 = tn;
    if (tf < t1) t1 = tf;
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

InstanceSides instanceSides(const Scene& scene, const MeshInstance& inst) {
  const Mesh& mesh = scene.meshes[std::size_t(inst.mesh)];
  InstanceSides sides;
  sides.doubleSided = mesh.material >= 0 &&
                      static_cast<std::size_t>(mesh.material) < scene.materials.size() &&
                      scene.materials[std::size_t(mesh.material)].doubleSided;
  sides.mirror = glm::determinant(glm::mat3(inst.world)) < 0.0f ? -1.0f : 1.0f;
  return sides;
}

bool hitTriangle(const ShadedMesh& sm, std::uint32_t t, const Ray& local, const Ray& world,
                 const InstanceSides& sides, int instance, float& bestT, SurfaceHit& best) {
  const std::uint32_t i0 = sm.indices[3 * t], i1 = sm.indices[3 * t + 1], i2 = sm.indices[3 * t + 2];
  const glm::vec3 p0 = sm.vertices[i0].m_pos, e1 = sm.vertices[i1].m_pos - p0,
                  e2 = sm.vertices[i2].m_pos - p0;
  const glm::vec3& o = local.origin;
  const glm::vec3& d = local.direction;
  // Möller–Trumbore.
  const glm::vec3 pv = glm::cross(d, e2);
  const float det = glm::dot(e1, pv);
  if (det == 0.0f || !std::isfinite(det)) return false;
  const float invDet = 1.0f / det;
  const glm::vec3 tv = o - p0;
  const float u = glm::dot(tv, pv) * invDet;
  if (u < 0.0f || u > 1.0f) return false;
  const glm::vec3 qv = glm::cross(tv, e1);
  const float v = glm::dot(d, qv) * invDet;
  if (v < 0.0f || u + v > 1.0f) return false;
  const float dist = glm::dot(e2, qv) * invDet;
  // The nearest hit wins and a tie keeps the first.
  if (!(dist > 0.0f) || dist >= bestT) return false;
  // det > 0: the ray meets the counter-clockwise (front) side in object space.
  const bool back = (det * sides.mirror) < 0.0f;
  if (back && !sides.doubleSided) return false;
  bestT = dist;
  best.hit = true;
  best.distance = dist;
  best.instance = instance;
  best.triangle = static_cast<int>(t);
  best.barycentric = {1.0f - u - v, u, v};
  best.position = world.origin + dist * world.direction;
  best.backFace = back;
  return true;
}

// Intersect in object space: one matrix per instance instead of one per vertex.
bool instanceRay(const Scene& scene, std::size_t instance, const Ray& ray, Ray& local, glm::mat4& toObject) {
  const MeshInstance& inst = scene.instances[instance];
  if (inst.mesh < 0 || static_cast<std::size_t>(inst.mesh) >= scene.meshes.size()) return false;
  toObject = glm::inverse(inst.world);
  local.origin = glm::vec3(toObject * glm::vec4(ray.origin, 1.0f));
  local.direction = glm::vec3(toObject * glm::vec4(ray.direction, 0.0f));
  const glm::vec3 o = local.origin, d = local.direction;
  return std::isfinite(o.x + o.y + o.z + d.x + d.y + d.z);
}

SurfaceHit pickSurface(const Ray& ray, const Scene& scene, const ShadedMeshSource& shaded) {
  SurfaceHit best;
  float bestT = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    Ray local;
    glm::mat4 toObject;
    if (!instanceRay(scene, i, ray, local, toObject)) continue;
    const MeshInstance& inst = scene.instances[i];
    Bounds box;
    for (const glm::vec3& p : scene.meshes[inst.mesh].positions) box.extend(p);
    // Parameter t is shared by the object- and world-space rays (affine map, unnormalized d).
    if (!rayBox(local, box, bestT)) continue;
    const ShadedMesh& sm = shaded(inst.mesh);
    const InstanceSides sides = instanceSides(scene, inst);
    const std::size_t tris = sm.indices.size() / 3;
    for (std::size_t t = 0; t < tris; ++t) {
      const std::uint32_t i0 = sm.indices[3 * t], i1 = sm.indices[3 * t + 1], i2 = sm.indices[3 * t + 2];
      if (i0 >= sm.vertices.size() || i1 >= sm.vertices.size() || i2 >= sm.vertices.size()) continue;
      hitTriangle(sm, std::uint32_t(t), local, ray, sides, int(i), bestT, best);
    }
  }
  return best;
}

namespace {

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback) {
  glm::vec3 out;
  return normalizedDirection(v, out) ? out : fallback;
}

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
  return c < 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// The texture as GL_LINEAR with GL_REPEAT samples its full-size level: bilinear between the four nearest
// texel centres, wrapping at the edges; sRGB texels are decoded before they are blended, as an
// SRGB8_ALPHA8 texture is. (The renderer's minified draws blend mip levels too; at the size a probed
// pixel shows, level 0 is what it reads.)
glm::vec4 sampleImage(const Image& img, glm::vec2 uv, bool decodeSrgb) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() < static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4)
    return glm::vec4(1.0f);
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = glm::vec2(0.0f);
  const auto texel = [&](int x, int y) {
    const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
    glm::vec4 c = glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
    if (decodeSrgb) c = glm::vec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a);
    return c;
  };
  // Texel i's centre is at (i + 0.5) / n; u - floor(u) keeps the position in one period.
  const auto split = [](float f, int n, int& i0, int& i1, float& t) {
    const float x = (f - std::floor(f)) * static_cast<float>(n) - 0.5f;
    const float fl = std::floor(x);
    t = x - fl;
    i0 = (static_cast<int>(fl) % n + n) % n;
    i1 = (i0 + 1) % n;
  };
  int x0, x1, y0, y1;
  float tx, ty;
  split(uv.x, img.width, x0, x1, tx);
  split(uv.y, img.height, y0, y1, ty);
  return glm::mix(glm::mix(texel(x0, y0), texel(x1, y0), tx), glm::mix(texel(x0, y1), texel(x1, y1), tx), ty);
}

}  // namespace

ProbeSample probeSurface(const SurfaceHit& hit, const Scene& scene, const ShadedMesh& shaded,
                         const Settings& settings) {
  ProbeSample s;
  if (!hit.hit || hit.instance < 0 || static_cast<std::size_t>(hit.instance) >= scene.instances.size())
    return s;
  const std::size_t t = static_cast<std::size_t>(hit.triangle);
  if (3 * t + 2 >= shaded.indices.size()) return s;
  const MeshInstance& inst = scene.instances[hit.instance];
  const Mesh& mesh = scene.meshes[inst.mesh];
  const std::uint32_t idx[3] = {shaded.indices[3 * t], shaded.indices[3 * t + 1], shaded.indices[3 * t + 2]};
  for (std::uint32_t i : idx)
    if (i >= shaded.vertices.size()) return s;
  const glm::vec3 w = hit.barycentric;
  const glm::mat3 nm = normalMatrix(inst.world, settings.normalMatrix);
  const float flip = hit.backFace ? -1.0f : 1.0f;

  glm::vec3 light;
  const DirectionalLight& L = settings.light;
  s.toLight = unitOr(-L.direction, glm::vec3(0.0f, 0.0f, 1.0f));
  auto cosine = [&](const glm::vec3& n) { return std::max(0.0f, glm::dot(n, s.toLight)); };

  glm::vec3 n[3];
  for (int k = 0; k < 3; ++k) n[k] = unitOr(flip * (nm * shaded.vertices[idx[k]].m_normal), kFallbackNormal);
  s.normal =
      unitOr(w.x * nm * shaded.vertices[idx[0]].m_normal + w.y * nm * shaded.vertices[idx[1]].m_normal +
                 w.z * nm * shaded.vertices[idx[2]].m_normal,
             kFallbackNormal) *
      flip;
  if (settings.shading == Shading::Vertex) {
    // Gouraud: the cosine is evaluated at the corners and interpolated, as the vertex shader does.
    s.cosTheta = w.x * cosine(n[0]) + w.y * cosine(n[1]) + w.z * cosine(n[2]);
  } else {
    s.cosTheta = cosine(s.normal);
  }
  s.signedCos = std::clamp(glm::dot(s.normal, s.toLight), -1.0f, 1.0f);
  s.angleDeg = std::acos(s.signedCos) * 180.0f / 3.14159265358979f;

  glm::vec4 surface(1.0f);
  if (mesh.material >= 0 && static_cast<std::size_t>(mesh.material) < scene.materials.size()) {
    const Material& m = scene.materials[mesh.material];
    surface *= m.baseColorFactor;
    if (m.baseColorTexture >= 0 && static_cast<std::size_t>(m.baseColorTexture) < scene.images.size()) {
      const glm::vec2 uv = w.x * shaded.vertices[idx[0]].m_tex + w.y * shaded.vertices[idx[1]].m_tex +
                           w.z * shaded.vertices[idx[2]].m_tex;
      const Image& image = scene.images[m.baseColorTexture];
      surface *= sampleImage(image, uv, settings.output.srgb && image.srgb);
    }
  }
  if (shaded.colors.size() == shaded.vertices.size()) {
    surface *= w.x * shaded.colors[idx[0]] + w.y * shaded.colors[idx[1]] + w.z * shaded.colors[idx[2]];
  }
  s.surface = glm::vec3(surface);
  light = L.color;
  s.ambient = s.surface * light * L.ambientIntensity;
  s.diffuse = s.surface * light * L.diffuseIntensity * s.cosTheta;
  s.result = glm::clamp(s.ambient + s.diffuse, 0.0f, 1.0f);
  if (settings.output.srgb)
    s.result = glm::vec3(linearToSrgb(s.result.r), linearToSrgb(s.result.g), linearToSrgb(s.result.b));
  s.position = hit.position;
  s.valid = true;
  return s;
}

std::string probeCosineText(const ProbeSample& s, Shading shading) {
  char text[96];
  // + 0.0f: a -0 prints as 0.
  if (shading == Shading::Vertex) {
    std::snprintf(text, sizeof text, "cos = %.3f (interpolated; here N.L = %.3f)", s.cosTheta + 0.0f,
                  s.signedCos + 0.0f);
  } else if (s.signedCos < 0.0f) {
    std::snprintf(text, sizeof text, "cos = %.3f (clamped to 0)", s.signedCos);
  } else {
    std::snprintf(text, sizeof text, "cos = %.3f", s.cosTheta + 0.0f);
  }
  return text;
}

std::string probeFormulaText(const ProbeSample& s, const DirectionalLight& light) {
  char text[160];
  std::snprintf(text, sizeof text,
                "pixel = surface x colour x (ambient + diffuse x cos)\n"
                "      = surface x (%.2f, %.2f, %.2f) x (%.3f + %.3f x %.3f)",
                light.color.r, light.color.g, light.color.b, light.ambientIntensity, light.diffuseIntensity,
                s.cosTheta + 0.0f);
  return text;
}

}  // namespace lightlab
