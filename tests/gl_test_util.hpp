#pragma once
// Helpers for the headless render tests: one OSMesa context per test binary, render-and-read, and the
// ambient floor every covered pixel must reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "gl_census.hpp"
#include "headless_context.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"

namespace lightlab::test {

/// A headless context that takes a census of LightLab's GL objects before it goes: any still alive then
/// outlived its owner (the owners made after the context are destroyed before it), so the process prints
/// them and exits 1, failing a test that passed. LeakSanitizer cannot see these: it suppresses every
/// allocation made inside the GL driver.
class CensusedContext {
 public:
  CensusedContext() = default;
  ~CensusedContext() {
    const gl::LiveObjects live = gl::liveObjects();
    if (live.total() == 0) return;
    std::fprintf(stderr, "GL objects alive at context teardown, their owners gone: %s\n",
                 live.describe().c_str());
    std::fflush(stderr);
    std::_Exit(1);
  }
  CensusedContext(const CensusedContext&) = delete;
  CensusedContext& operator=(const CensusedContext&) = delete;

 private:
  HeadlessContext m_context;
};

/// The process's headless context, made current on first use and censused at exit.
inline void ensureContext() {
  static std::unique_ptr<CensusedContext> context = std::make_unique<CensusedContext>();
}

/// Top-down RGBA8 pixels of `scene` drawn under `settings` at its output size.
inline std::vector<std::uint8_t> render(const Scene& scene, const Settings& settings) {
  ensureContext();
  Renderer renderer;
  renderer.setScene(&scene);
  OffscreenTarget target(settings.output.width, settings.output.height, settings.output.msaa);
  renderer.draw(settings, target.renderTarget());
  return target.readRgba();
}

/// The RGB of pixel (x, y) of a top-down image of width `w`, as 0..255 values.
inline glm::ivec3 pixel(const std::vector<std::uint8_t>& rgba, int w, int x, int y) {
  const std::size_t i = (std::size_t(y) * w + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

inline float srgbDecode(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
inline float srgbEncode(float c) {
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// Per channel (0..1), the darkest value a covered pixel may show under `s`: the ambient term
/// surface * color * ambient, with surface the least baseColorFactor x darkest texel x darkest COLOR_0
/// over the drawn meshes (texture filtering and interpolation only mix values at or above it), and the
/// arrow colour where arrows are drawn (lines are unlit). The diffuse, cosine and normals views have no
/// ambient term: their floor is 0.
inline glm::vec3 ambientFloor(const Scene& scene, const Settings& s) {
  if (s.view != ViewMode::Combined && s.view != ViewMode::Ambient) return glm::vec3(0.0f);
  glm::vec3 surface(1.0f);
  bool any = false;
  for (const MeshInstance& inst : scene.instances) {
    const Mesh& mesh = scene.meshes.at(std::size_t(inst.mesh));
    if (mesh.indices.empty()) continue;
    const Material material = mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size()
                                  ? scene.materials[std::size_t(mesh.material)]
                                  : Material{};
    glm::vec3 darkest = glm::vec3(material.baseColorFactor);
    if (material.baseColorTexture >= 0 && std::size_t(material.baseColorTexture) < scene.images.size()) {
      const Image& image = scene.images[std::size_t(material.baseColorTexture)];
      glm::vec3 texel(1.0f);
      for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c) {
          float v = image.rgba[i + std::size_t(c)] / 255.0f;
          if (s.output.srgb && image.srgb) v = srgbDecode(v);
          texel[c] = std::min(texel[c], v);
        }
      darkest *= texel;
    }
    if (!mesh.colors.empty()) {
      glm::vec3 color(1.0f);
      for (const glm::vec4& c : mesh.colors) color = glm::min(color, glm::vec3(c));
      darkest *= color;
    }
    surface = any ? glm::min(surface, darkest) : darkest;
    any = true;
  }
  glm::vec3 floor = glm::clamp(surface * s.light.color * s.light.ambientIntensity, 0.0f, 1.0f);
  if (s.output.srgb)
    for (int c = 0; c < 3; ++c) floor[c] = srgbEncode(floor[c]);
  if (s.arrows.show) floor = glm::min(floor, glm::clamp(s.arrows.color, 0.0f, 1.0f));
  return floor;
}

/// 1 where a surface covers the whole pixel: alpha 255 once drawn over a transparent background.
/// `image` is `s`'s own render; when its background is opaque the scene is drawn again without it.
inline std::vector<std::uint8_t> coverageMask(const Scene& scene, const Settings& s,
                                              const std::vector<std::uint8_t>& image) {
  const std::vector<std::uint8_t>* source = &image;
  std::vector<std::uint8_t> transparent;
  if (s.output.background.a != 0.0f) {
    Settings clear = s;
    clear.output.background = {0, 0, 0, 0};
    transparent = render(scene, clear);
    source = &transparent;
  }
  std::vector<std::uint8_t> mask(source->size() / 4);
  for (std::size_t p = 0; p < mask.size(); ++p) mask[p] = (*source)[p * 4 + 3] == 255 ? 1 : 0;
  return mask;
}

/// The pixels `mask` covers (coverageMask), and how many of them differ between the RGBA8 images `a` and
/// `b` by more than `tolerance` in some colour channel.
struct CoveredDifference {
  std::size_t covered = 0;
  std::size_t over = 0;
};
inline CoveredDifference coveredDifference(const std::vector<std::uint8_t>& mask,
                                           const std::vector<std::uint8_t>& a,
                                           const std::vector<std::uint8_t>& b, int tolerance) {
  CoveredDifference r;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    ++r.covered;
    int d = 0;
    for (std::size_t ch = 0; ch < 3; ++ch) d = std::max(d, std::abs(int(a[p * 4 + ch]) - int(b[p * 4 + ch])));
    if (d > tolerance) ++r.over;
  }
  return r;
}

/// Rounding slack of the floor check: the framebuffer rounds, and filtering rounds once more.
constexpr int kFloorSlack = 2;

/// Asserts that no covered pixel of `image` (rendered from `scene` under `s`) is darker in any channel
/// than ambientFloor by more than kFloorSlack/255, as a NaN or zero normal that kills the ambient term
/// would be. Returns the number of covered pixels.
inline std::size_t expectAboveAmbientFloor(const Scene& scene, const Settings& s,
                                           const std::vector<std::uint8_t>& image, const std::string& what) {
  const std::vector<std::uint8_t> mask = coverageMask(scene, s, image);
  const glm::ivec3 floor(glm::round(ambientFloor(scene, s) * 255.0f));
  const int w = s.output.width;
  std::size_t covered = 0, darker = 0;
  int worst = 0, worstX = -1, worstY = -1;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    ++covered;
    int deficit = 0;
    for (int c = 0; c < 3; ++c) deficit = std::max(deficit, floor[c] - int(image[p * 4 + std::size_t(c)]));
    if (deficit <= kFloorSlack) continue;
    ++darker;
    if (deficit > worst) {
      worst = deficit;
      worstX = int(p % std::size_t(w));
      worstY = int(p / std::size_t(w));
    }
  }
  EXPECT_EQ(darker, 0u) << what << ": " << darker << " of " << covered << " covered pixels are darker than "
                        << "the ambient floor (" << floor.x << "," << floor.y << "," << floor.z
                        << ") by more "
                        << "than " << kFloorSlack << ", worst by " << worst << " at " << worstX << ","
                        << worstY;
  return covered;
}

}  // namespace lightlab::test
