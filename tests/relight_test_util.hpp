#pragma once
// What the relight tests share: a viewport (one renderer drawing into one target, as the editor's
// does), a renderer that keeps no targets for the full redraws compared against, and the golden scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "builtin_models.hpp"
#include "gl_test_util.hpp"

namespace lightlab::relight_test {

using Pixels = std::vector<std::uint8_t>;

inline Settings small() {
  Settings s;
  s.output.width = 160;
  s.output.height = 120;
  return s;
}

// One renderer drawing into one target, as the editor's viewport does.
struct Viewport {
  explicit Viewport(const Scene& scene, RendererOptions options = {}, int w = 160, int h = 120, int msaa = 0)
      : renderer((test::ensureContext(), options)), target(w, h, msaa) {
    renderer.setScene(&scene);
  }
  Pixels draw(const Settings& s) {
    renderer.draw(s, target.renderTarget());
    return target.readRgba();
  }
  RenderCounters counters() const { return renderer.stats().counters; }
  Renderer renderer;
  OffscreenTarget target;
};

inline RenderCounters operator-(const RenderCounters& a, const RenderCounters& b) {
  return {a.rasterizations - b.rasterizations,     a.relightPasses - b.relightPasses,
          a.normalRecomputes - b.normalRecomputes, a.uploads - b.uploads,
          a.shaderCompiles - b.shaderCompiles,     a.frames - b.frames};
}

// `d` (counters over some frames) is `passes` relight passes and nothing else: no rasterisation, normal
// recompute, upload or shader compile.
inline void expectOnlyRelit(const RenderCounters& d, std::uint64_t passes) {
  EXPECT_EQ(d.rasterizations, 0u);
  EXPECT_EQ(d.normalRecomputes, 0u);
  EXPECT_EQ(d.uploads, 0u);
  EXPECT_EQ(d.shaderCompiles, 0u);
  EXPECT_EQ(d.relightPasses, passes);
}

inline int maxDifference(const Pixels& a, const Pixels& b) {
  EXPECT_EQ(a.size(), b.size());
  int worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// A full redraw of `s` by a renderer that keeps no targets.
inline Pixels fullRedraw(const Scene& scene, const Settings& s) {
  Viewport v(scene, RendererOptions{true, false}, s.output.width, s.output.height, s.output.msaa);
  return v.draw(s);
}

struct SceneCase {
  const char* golden;
  const char* model;
  glm::vec3 scale{1.0f};
};

// The golden scenes (tests/golden_gl_test.cpp), each with its settings read from its baseline PNG.
inline const SceneCase kGoldenScenes[] = {
    {"pyramid_defaults", "pyramid"},   {"pyramid_face", "pyramid"},
    {"cube_angled", "cube"},           {"sphere_angle_arrows", "sphere"},
    {"torus_gouraud", "torus"},        {"plane_cosine", "plane:32"},
    {"sphere_normals_view", "sphere"}, {"sphere_stretched", "sphere", {3.0f, 1.0f, 1.0f}},
};

inline Scene sceneOf(const SceneCase& c) {
  Scene scene = makeBuiltin(c.model);
  for (MeshInstance& inst : scene.instances) inst.world = glm::scale(glm::mat4(1.0f), c.scale) * inst.world;
  scene.bounds = computeWorldBounds(scene);
  return scene;
}

}  // namespace lightlab::relight_test
