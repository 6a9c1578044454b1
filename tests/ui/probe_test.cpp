#include "probe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "gizmo.hpp"
#include "probe_quad.hpp"

namespace lightlab {
namespace {

using test::ProbeQuad;

TEST(Probe, PixelRayAndProjectionAgree) {
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 1.5f, 0.1f, 100.0f);
  const glm::vec2 size(600, 400);
  glm::vec2 px;
  ASSERT_TRUE(projectToPixel(view, proj, {0.5f, 0.25f, 0.0f}, size, px));
  const Ray r = pixelRay(view, proj, px, size);
  // The ray passes through the projected point.
  const float t = -r.origin.z / r.direction.z;
  const glm::vec3 p = r.origin + t * r.direction;
  EXPECT_NEAR(p.x, 0.5f, 1e-3f);
  EXPECT_NEAR(p.y, 0.25f, 1e-3f);
  EXPECT_FALSE(projectToPixel(view, proj, {0.0f, 0.0f, 10.0f}, size, px));  // behind the eye
}

TEST(Probe, PicksTheQuadAndSplitsTheColourByTheSeedsEquation) {
  ProbeQuad q;
  const Ray ray{{0.2f, 0.3f, 5.0f}, {0.0f, 0.0f, -1.0f}};
  const SurfaceHit hit = pickSurface(ray, q.scene, q.source());
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.distance, 5.0f, 1e-5f);
  EXPECT_NEAR(hit.position.x, 0.2f, 1e-5f);

  Settings s;
  s.light.direction = glm::normalize(glm::vec3(1.0f, 0.0f, -1.0f));  // 45° onto the quad
  s.light.ambientIntensity = 0.2f;
  s.light.diffuseIntensity = 0.8f;
  s.light.color = {1.0f, 0.5f, 0.25f};
  const ProbeSample p = probeSurface(hit, q.scene, q.shaded, s);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.angleDeg, 45.0f, 1e-3f);
  EXPECT_NEAR(p.cosTheta, std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(p.ambient.g, 0.5f * 0.2f, 1e-6f);
  EXPECT_NEAR(p.diffuse.r, 0.8f * std::sqrt(0.5f), 1e-5f);
  EXPECT_NEAR(p.result.r, std::min(1.0f, 0.2f + 0.8f * std::sqrt(0.5f)), 1e-5f);
}

// The quad with u = (x + 1) / 2, v = (y + 1) / 2, textured with `image`, lit by ambient alone so the
// probed pixel is the surface colour.
ProbeSample probeTextured(const Image& image, float x, bool srgb, float ambient = 1.0f) {
  ProbeQuad q;
  Mesh& m = q.scene.meshes[0];
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec2 uv = (glm::vec2(m.positions[v]) + 1.0f) * 0.5f;
    m.texcoords.push_back(uv);
    q.shaded.vertices[v].m_tex = uv;
  }
  m.material = 0;
  Material material;
  material.baseColorTexture = 0;
  q.scene.materials.push_back(material);
  q.scene.images.push_back(image);
  Settings s;
  s.light.ambientIntensity = ambient;
  s.light.diffuseIntensity = 0.0f;
  s.output.srgb = srgb;
  const SurfaceHit hit = pickSurface({{x, 0.1f, 5.0f}, {0.0f, 0.0f, -1.0f}}, q.scene, q.source());
  return probeSurface(hit, q.scene, q.shaded, s);
}

TEST(Probe, TextureIsSampledBilinearlyWithRepeatAsGlLinearDoes) {
  // Two texels, black and white, their centres at u = 0.25 and 0.75.
  const Image image{"ramp", 2, 1, {0, 0, 0, 255, 255, 255, 255, 255}, true};
  EXPECT_NEAR(probeTextured(image, -0.5f, false).result.r, 0.0f, 1e-5f);  // u = 0.25: the black centre
  EXPECT_NEAR(probeTextured(image, 0.5f, false).result.r, 1.0f, 1e-5f);   // u = 0.75: the white centre
  EXPECT_NEAR(probeTextured(image, 0.0f, false).result.r, 0.5f, 1e-5f);   // u = 0.5: halfway
  EXPECT_NEAR(probeTextured(image, -0.25f, false).result.r, 0.25f, 1e-5f);
  // Near u = 0 the texture repeats: halfway between the white texel (at -0.25) and the black one.
  EXPECT_NEAR(probeTextured(image, -0.998f, false).result.r, 0.5f, 0.01f);
}

TEST(Probe, SrgbTexturesAreDecodedAndThePixelEncoded) {
  const auto decode = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const auto encode = [](double c) {
    return c < 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  };
  const Image grey{"grey", 1, 1, {128, 128, 128, 255}, true};
  const double linear = decode(128.0 / 255.0);
  const ProbeSample full = probeTextured(grey, 0.0f, true);
  EXPECT_NEAR(full.surface.r, linear, 1e-5);
  EXPECT_NEAR(full.result.r, 128.0 / 255.0, 1e-5);  // decoded, lit by 1, encoded: the texel again
  const ProbeSample half = probeTextured(grey, 0.0f, true, 0.5f);
  EXPECT_NEAR(half.ambient.r, 0.5 * linear, 1e-5);
  EXPECT_NEAR(half.result.r, encode(0.5 * linear), 1e-5);
  // Without --srgb the texel is used as it is, as the seed does.
  EXPECT_NEAR(probeTextured(grey, 0.0f, false, 0.5f).result.r, 0.5 * 128.0 / 255.0, 1e-5);
}

TEST(Probe, MissesAndBackFacesOfSingleSidedMeshes) {
  ProbeQuad q;
  EXPECT_FALSE(pickSurface({{3.0f, 0.0f, 5.0f}, {0.0f, 0.0f, -1.0f}}, q.scene, q.source()).hit);
  // From behind: culled by the renderer, so not picked.
  EXPECT_FALSE(pickSurface({{0.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 1.0f}}, q.scene, q.source()).hit);
  q.scene.materials.push_back(Material{});
  q.scene.materials[0].doubleSided = true;
  q.scene.meshes[0].material = 0;
  const SurfaceHit back = pickSurface({{0.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 1.0f}}, q.scene, q.source());
  ASSERT_TRUE(back.hit);
  EXPECT_TRUE(back.backFace);
  Settings s;
  s.light.direction = {0.0f, 0.0f, 1.0f};  // lights the back side head-on
  const ProbeSample p = probeSurface(back, q.scene, q.shaded, s);
  EXPECT_NEAR(p.normal.z, -1.0f, 1e-6f);
  EXPECT_NEAR(p.cosTheta, 1.0f, 1e-6f);
}

TEST(Probe, NormalMatrixModesDifferUnderNonUniformScale) {
  const glm::mat4 world = glm::scale(glm::mat4(1.0f), glm::vec3(4.0f, 1.0f, 1.0f));
  const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
  const glm::vec3 it = glm::normalize(normalMatrix(world, NormalMatrixMode::InverseTranspose) * n);
  const glm::vec3 w = glm::normalize(normalMatrix(world, NormalMatrixMode::World) * n);
  // The surface x + y = c becomes x/4 + y = c: its true normal is (1/4, 1, 0) normalized.
  EXPECT_NEAR(glm::dot(it, glm::normalize(glm::vec3(0.25f, 1.0f, 0.0f))), 1.0f, 1e-5f);
  EXPECT_LT(glm::dot(w, it), 0.8f);
}

// The probe's normal at the centre of the quad's first triangle when every vertex carries `normal` and
// the instance sits under `world` (the hit is given, not picked: a singular world flattens the quad).
glm::vec3 probedNormal(const glm::mat4& world, const glm::vec3& normal) {
  ProbeQuad q;
  q.scene.instances[0].world = world;
  for (auto& v : q.shaded.vertices) v.m_normal = normal;
  SurfaceHit hit;
  hit.hit = true;
  hit.instance = 0;
  hit.triangle = 0;
  hit.barycentric = glm::vec3(1.0f / 3.0f);
  return probeSurface(hit, q.scene, q.shaded, Settings{}).normal;
}

TEST(Probe, NormalMatrixOfDiagonalScaleIsTheHandComputedInverseTranspose) {
  const glm::mat4 world = glm::scale(glm::mat4(1.0f), glm::vec3(3.0f, 1.0f, 1.0f));
  // inverse(diag(3,1,1))^T = diag(1/3,1,1); its largest entry is already 1, so no rescale.
  const glm::mat3 expected(glm::vec3(1.0f / 3.0f, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
  const glm::mat3 n = normalMatrix(world, NormalMatrixMode::InverseTranspose);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(n[c][r], expected[c][r], 1e-6f) << c << "," << r;
  // The probe agrees: (1,0,1) goes to (1/3,0,1), i.e. (1,0,3)/sqrt(10).
  const glm::vec3 p = probedNormal(world, glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f)));
  const glm::vec3 want = glm::vec3(1.0f, 0.0f, 3.0f) / std::sqrt(10.0f);
  EXPECT_NEAR(glm::distance(p, want), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(p, glm::normalize(n * glm::normalize(glm::vec3(1, 0, 1)))), 0.0f, 1e-6f);
}

TEST(Probe, AgreesWithTheRendererOnASingularMatrix) {
  // diag(0,1,1) collapses X. The renderer's cofactor matrix is diag(1,0,0): the limit of the inverse
  // transpose's direction for diag(e,1,1) as e -> 0, which sends (1,0,1) to +X.
  const glm::mat4 world = glm::scale(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 1.0f));
  const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
  const glm::mat3 nm = normalMatrix(world, NormalMatrixMode::InverseTranspose);
  EXPECT_NEAR(glm::distance(glm::normalize(nm * n), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
  const glm::vec3 p = probedNormal(world, n);
  EXPECT_NEAR(glm::distance(p, glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
}

TEST(Gizmo, HandleSitsOnTheSphereWhereTheLightComesFrom) {
  ProbeQuad q;
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 6), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f);
  // Light travelling to -X comes from +X: the handle is right of the centre.
  const GizmoLayout g = layoutGizmo(view, proj, {0, 0}, {800, 800}, q.scene.bounds, {-1.0f, 0.0f, 0.0f});
  EXPECT_NEAR(g.center.x, 400.0f, 0.5f);
  EXPECT_NEAR(g.handle.x - g.center.x, g.radius, 1e-3f);
  EXPECT_NEAR(g.handle.y, g.center.y, 1e-3f);

  LightGizmo gizmo;
  ASSERT_TRUE(gizmo.overHandle(g, g.handle + glm::vec2(3.0f, -2.0f)));
  gizmo.begin(g, g.handle, {-1.0f, 0.0f, 0.0f}, true);
  // No jump at the press, then dragging the sun up moves the light above: it travels downward.
  EXPECT_NEAR(glm::length(gizmo.drag(g.handle, false) - glm::vec3(-1.0f, 0.0f, 0.0f)), 0.0f, 1e-4f);
  const glm::vec3 up = gizmo.drag(g.handle + glm::vec2(-0.3f * g.radius, -0.5f * g.radius), false);
  EXPECT_LT(up.y, -0.3f);
  const glm::vec3 snapped = gizmo.drag(g.handle + glm::vec2(-0.3f * g.radius, -0.5f * g.radius), true);
  const AzimuthElevation a = toAzimuthElevation(snapped);
  EXPECT_NEAR(std::fmod(std::abs(a.elevationDeg) + 1e-3f, 15.0f), 0.0f, 1e-2f);
}

}  // namespace
}  // namespace lightlab
