// The relight path: counters for each kind of change (a light drag relights and does nothing else, a
// camera orbit rasterises but recomputes and uploads nothing, the ambient view computes no normals;
// face <-> vertex switches are relight_switch_gl_test's), relit pictures against full redraws on the golden
// scenes, derivative flat shading against the CPU's face normals, sampleSurface against the analytic
// sphere, the bands view against its band colours, and the wireframe.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "band_colors.hpp"
#include "builtin_models.hpp"
#include "gl_test_util.hpp"
#include "relight_test_util.hpp"

namespace lightlab {
namespace {

using namespace relight_test;

TEST(RelightCounters, LightDragOfHundredFramesOnlyRelights) {
  const Scene scene = makeBuiltin("sphere:20000");
  Viewport v(scene);
  Settings s = small();
  s.normals.mode = NormalMode::Vertex;
  v.draw(s);
  const RenderCounters before = v.counters();
  EXPECT_EQ(before.rasterizations, 1u);
  EXPECT_EQ(before.normalRecomputes, 1u);
  for (int i = 0; i < 100; ++i) {
    const float a = 0.06f * float(i);
    s.light.direction = {std::cos(a), -0.3f, std::sin(a)};
    s.light.color = {1.0f, 0.5f + 0.005f * float(i), 0.8f};
    s.light.ambientIntensity = 0.05f + 0.001f * float(i);
    s.light.diffuseIntensity = 0.9f - 0.002f * float(i);
    v.draw(s);
  }
  const RenderCounters d = v.counters() - before;
  expectOnlyRelit(d, 100);
  EXPECT_EQ(d.frames, 100u);
  // The last relit frame is the full redraw of its settings.
  EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1);
}

TEST(RelightCounters, LightViewsRelightFromTheSameTargets) {
  const Scene scene = makeBuiltin("pyramid");
  Viewport v(scene);
  Settings s = small();
  v.draw(s);
  const RenderCounters before = v.counters();
  for (ViewMode view : {ViewMode::Ambient, ViewMode::Diffuse, ViewMode::Cosine, ViewMode::Normals,
                        ViewMode::Bands, ViewMode::Combined}) {
    s.view = view;
    const Pixels relit = v.draw(s);
    if (view != ViewMode::Bands) {
      EXPECT_LE(maxDifference(relit, fullRedraw(scene, s)), 1) << toString(view);
    }
  }
  const RenderCounters d = v.counters() - before;
  EXPECT_EQ(d.rasterizations, 0u);
  EXPECT_EQ(d.uploads, 0u);
  EXPECT_EQ(d.relightPasses, 6u);
}

TEST(RelightCounters, CameraOrbitRasterisesButRecomputesAndUploadsNothing) {
  const Scene scene = makeBuiltin("torus:5000");
  Viewport v(scene);
  Settings s = small();
  s.camera.automatic = false;
  v.draw(s);
  const RenderCounters before = v.counters();
  for (int i = 0; i < 10; ++i) {
    const float a = 0.3f * float(i);
    s.camera.eye = {3.0f * std::sin(a), 1.0f, 3.0f * std::cos(a)};
    v.draw(s);
  }
  const RenderCounters d = v.counters() - before;
  EXPECT_EQ(d.rasterizations, 10u);
  EXPECT_EQ(d.normalRecomputes, 0u);
  EXPECT_EQ(d.uploads, 0u);
}

TEST(RelightCounters, AmbientViewComputesAndUploadsNoNormals) {
  const Scene scene = makeBuiltin("sphere:20000");
  for (int variant = 0; variant < 3; ++variant) {
    Viewport v(scene);
    Settings s = small();
    s.normals.mode = NormalMode::Vertex;  // smoothing would be a recompute
    if (variant == 0) s.view = ViewMode::Ambient;
    if (variant == 1) s.light.diffuseIntensity = 0.0f;
    if (variant == 2) s.light.color = glm::vec3(0.0f);
    const Pixels img = v.draw(s);
    EXPECT_EQ(v.counters().normalRecomputes, 0u) << variant;
    EXPECT_EQ(maxDifference(img, fullRedraw(scene, s)), 0) << variant;
    // A view that needs normals computes them once.
    s = small();
    s.normals.mode = NormalMode::Vertex;
    EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1);
    EXPECT_EQ(v.counters().normalRecomputes, 1u);
  }
}

TEST(RelightCounters, PerVertexShadingAndMsaaDrawInFull) {
  const Scene scene = makeBuiltin("pyramid");
  Settings s = small();
  s.shading = Shading::Vertex;
  Viewport gouraud(scene);
  gouraud.draw(s);
  gouraud.draw(s);
  EXPECT_EQ(gouraud.counters().relightPasses, 0u);
  EXPECT_EQ(gouraud.counters().rasterizations, 2u);
  EXPECT_FALSE(gouraud.renderer.sampleSurface(80, 60).hit);
  s.shading = Shading::Fragment;
  s.output.msaa = 4;
  Viewport msaa(scene, {}, 160, 120, 4);
  msaa.draw(s);
  EXPECT_EQ(msaa.counters().relightPasses, 0u);
  EXPECT_EQ(msaa.counters().rasterizations, 1u);
}

TEST(RelightPictures, RelitEqualsFullRedrawOnEveryGoldenScene) {
  for (const SceneCase& c : kGoldenScenes) {
    const Scene scene = sceneOf(c);
    const Settings s = loadSettingsFile(
        (std::filesystem::path(LIGHTLAB_GOLDEN_DIR) / (std::string(c.golden) + ".png")).string());
    // First lit otherwise, then relit to the golden's light: only the relight pass draws it.
    Settings other = s;
    other.light.direction = {-0.3f, 0.8f, -0.5f};
    other.light.color = {0.2f, 1.0f, 0.4f};
    other.light.ambientIntensity = 0.3f;
    Viewport v(scene, {}, s.output.width, s.output.height);
    // The rasterising frame shades its own picture beside the targets: the full redraw's, copied out.
    EXPECT_LE(maxDifference(v.draw(other), fullRedraw(scene, other)), 1) << c.golden << " (rasterised)";
    const RenderCounters before = v.counters();
    const Pixels relit = v.draw(s);
    const RenderCounters d = v.counters() - before;
    const Pixels full = fullRedraw(scene, s);
    int worst = 0;
    std::size_t over = 0;
    for (std::size_t i = 0; i < full.size(); i += 4)
      for (int ch = 0; ch < 4; ++ch) {
        const int diff = std::abs(relit[i + ch] - full[i + ch]);
        worst = std::max(worst, diff);
        over += diff > 1;
      }
    EXPECT_LE(worst, 1) << c.golden << ": " << over << " channels more than 1/255 off";
    if (s.shading == Shading::Fragment) {
      EXPECT_EQ(d.rasterizations, 0u) << c.golden;
      EXPECT_EQ(d.relightPasses, 1u) << c.golden;
    }
  }
}

// sRGB output (textures decoded, output encoded: the dark end magnifies any rounding of the cached
// surface colour) and tiles (each a window of the picture, its own targets) relight as they redraw.
TEST(RelightPictures, SrgbAndTiledWindowsRelightAsTheyRedraw) {
  const Scene scene = makeBuiltin("pyramid");
  Settings s = small();
  s.output.srgb = true;
  s.light.ambientIntensity = 0.02f;  // dark, where sRGB's slope is steepest
  Viewport v(scene);
  v.draw(s);
  s.light.direction = {0.3f, -0.2f, -1.0f};
  const RenderCounters before = v.counters();
  EXPECT_LE(maxDifference(v.draw(s), fullRedraw(scene, s)), 1);
  EXPECT_EQ((v.counters() - before).rasterizations, 0u);

  Settings t = small();
  Viewport relit(scene, {}, 80, 120), full(scene, RendererOptions{true, false}, 80, 120);
  for (int x : {0, 80}) {
    const FrameWindow window{160, 120, x, 0, x == 80};  // the right half through the off-axis frustum
    for (Viewport* vp : {&relit, &full}) vp->renderer.draw(t, vp->target.renderTarget(), &window);
    t.light.direction = {1.0f, -1.0f, -0.5f};
    relit.renderer.draw(t, relit.target.renderTarget(), &window);  // relit to the new light
    full.renderer.draw(t, full.target.renderTarget(), &window);
    EXPECT_LE(maxDifference(relit.target.readRgba(), full.target.readRgba()), 1) << x;
    t.light.direction = {1.0f, 0.0f, 0.0f};
  }
  EXPECT_EQ(relit.counters().rasterizations, 2u);  // once per window, shading it too
  EXPECT_EQ(relit.counters().relightPasses, 2u);   // the new light, in each window
}

// The CPU's face normals, flat per triangle, are what per-vertex shading of face streams draws: the
// derivative normals must give the same picture under mirroring, double-sided back faces and the
// seed's world normal matrix under non-uniform scale.
TEST(RelightPictures, DerivativeFaceNormalsMatchTheCpuFaceNormals) {
  struct Case {
    const char* model;
    glm::mat4 world;
    glm::vec3 eye;
    bool doubleSided;
    NormalMatrixMode normalMatrix;
  };
  const Case cases[] = {
      {"cube", glm::mat4(1.0f), {2.6f, 2.0f, 3.4f}, false, NormalMatrixMode::InverseTranspose},
      {"cube",
       glm::scale(glm::mat4(1.0f), {-1.0f, 1.0f, 1.0f}),
       {2.6f, 2.0f, 3.4f},
       false,
       NormalMatrixMode::InverseTranspose},
      {"sphere:2000",
       glm::scale(glm::mat4(1.0f), {3.0f, 1.0f, -1.0f}),
       {0.5f, 1.0f, 6.0f},
       false,
       NormalMatrixMode::World},
      {"plane:4",
       glm::rotate(glm::mat4(1.0f), 0.5f, {1.0f, 0.2f, 0.0f}),
       {0.3f, 0.2f, -3.0f},
       true,
       NormalMatrixMode::InverseTranspose},
  };
  for (const Case& c : cases) {
    Scene scene = makeBuiltin(c.model);
    for (MeshInstance& inst : scene.instances) inst.world = c.world;
    for (Material& m : scene.materials) m.doubleSided = c.doubleSided;
    if (scene.materials.empty() && c.doubleSided) {
      Material m;
      m.doubleSided = true;
      scene.materials.push_back(m);
      for (Mesh& mesh : scene.meshes) mesh.material = 0;
    }
    scene.bounds = computeWorldBounds(scene);
    Settings s = small();
    s.camera.automatic = false;
    s.camera.eye = c.eye;
    s.normals.mode = NormalMode::Face;
    s.normalMatrix = c.normalMatrix;
    s.light.direction = {0.4f, -0.7f, -0.6f};
    const Pixels derivative = fullRedraw(scene, s);
    s.shading = Shading::Vertex;  // face streams from the CPU, constant over each triangle
    const Pixels cpu = fullRedraw(scene, s);
    const std::vector<std::uint8_t> mask = test::coverageMask(scene, s, cpu);
    const auto [covered, off] = test::coveredDifference(mask, derivative, cpu, 2);
    EXPECT_GT(covered, mask.size() / 20) << c.model;
    // Per-vertex shading interpolates the same constant: only rounding may differ, nowhere more.
    EXPECT_LE(off, covered / 1000) << c.model << ": " << off << " of " << covered << " pixels";
  }
}

TEST(RelightSurface, SampleSurfaceGivesTheSpherePointAndItsNormal) {
  const Scene scene = makeBuiltin("sphere:80000");
  Viewport v(scene, {}, 200, 200);
  Settings s = small();
  s.normals.mode = NormalMode::File;  // analytic
  v.draw(s);
  int hits = 0;
  for (int y = 10; y < 200; y += 23)
    for (int x = 10; x < 200; x += 23) {
      const SurfaceSample p = v.renderer.sampleSurface(x, y);
      if (!p.hit) continue;
      ++hits;
      // The built-in sphere is the unit sphere at the origin; its analytic normal is the position.
      const glm::vec3 onSphere = glm::normalize(p.position);
      EXPECT_NEAR(glm::length(p.position), 1.0f, 0.01f) << x << "," << y;
      EXPECT_GT(glm::dot(p.normal, onSphere), 0.9995f) << x << "," << y;
      EXPECT_NEAR(glm::length(p.normal), 1.0f, 1e-4f);
      // The pixel the point projects to is the pixel sampled.
      const glm::dvec4 clip = v.renderer.camera().viewProj * glm::dvec4(glm::dvec3(p.position), 1.0);
      EXPECT_NEAR((clip.x / clip.w * 0.5 + 0.5) * 200.0, x + 0.5, 0.6);
      EXPECT_NEAR((clip.y / clip.w * 0.5 + 0.5) * 200.0, y + 0.5, 0.6);
    }
  EXPECT_GT(hits, 20);
  EXPECT_FALSE(v.renderer.sampleSurface(0, 0).hit);  // the corner is background
  const SurfaceSample centre = v.renderer.sampleSurface(100, 100);
  ASSERT_TRUE(centre.hit);
  EXPECT_NEAR(centre.position.z, 1.0f, 0.01f);  // the camera looks from +Z
}

TEST(RelightBands, FlatPlaneShowsItsBandGreyAndTheSphereItsTerminator) {
  const Scene plane = makeBuiltin("plane");
  for (float cosine : {0.05f, 0.45f, 0.72f, 0.99f}) {
    Settings s = small();
    s.view = ViewMode::Bands;
    // The plane faces +Z; the light travels against it at angle acos(cosine).
    s.light.direction = {-std::sqrt(1.0f - cosine * cosine), 0.0f, -cosine};
    Viewport v(plane);
    const Pixels img = v.draw(s);
    const glm::vec3 grey = bandColor(bandOf(cosine));
    EXPECT_NEAR(test::pixel(img, 160, 80, 60).r, grey.r * 255.0f, 1.0f) << cosine;
    EXPECT_LE(maxDifference(img, fullRedraw(plane, s)), 1) << cosine;
  }
  const Scene sphere = makeBuiltin("sphere:20000");
  Settings s = small();
  s.view = ViewMode::Bands;
  s.light.direction = {1.0f, 0.0f, 0.0f};  // the terminator runs down the middle of the sphere
  Viewport v(sphere);
  const Pixels img = v.draw(s);
  const glm::ivec3 line = glm::ivec3(glm::round(kTerminatorColor * 255.0f));
  int onLine = 0, elsewhere = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      if (test::pixel(img, 160, x, y) == line) (std::abs(x - 80) <= 2 ? onLine : elsewhere)++;
  EXPECT_GT(onLine, 30);    // a line down the sphere's middle
  EXPECT_LT(elsewhere, 5);  // and not along its silhouette
}

TEST(RelightWireframe, DrawsEdgesOverThePictureOnlyWhileOn) {
  const Scene scene = makeBuiltin("cube");
  Settings s = small();
  s.camera.automatic = false;
  s.camera.eye = {2.6f, 2.0f, 3.4f};
  Viewport v(scene);
  const Pixels plain = v.draw(s);
  s.wireframe = true;
  const RenderCounters before = v.counters();
  const Pixels wired = v.draw(s);
  EXPECT_EQ((v.counters() - before).rasterizations, 1u);  // the edges' pass, not the surface's
  int changed = 0;
  for (std::size_t i = 0; i < plain.size(); i += 4)
    changed += plain[i] != wired[i] || plain[i + 2] != wired[i + 2];
  // The cube's 7 visible edges and the front faces' diagonals, a pixel wide over ~100 px each.
  EXPECT_GT(changed, 300);
  EXPECT_LT(changed, 3000);
  s.wireframe = false;
  EXPECT_EQ(maxDifference(v.draw(s), plain), 0);
}

}  // namespace
}  // namespace lightlab
