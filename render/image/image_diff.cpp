#include "image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lightlab {

namespace {

// An inferno-like ramp, perceptually increasing in brightness, so a larger difference never looks smaller.
struct Stop {
  float t;
  glm::vec3 c;
};
constexpr Stop kRamp[] = {
    {0.0f, {0.10f, 0.05f, 0.45f}}, {0.33f, {0.65f, 0.10f, 0.45f}}, {0.66f, {0.98f, 0.45f, 0.05f}},
    {0.9f, {1.0f, 0.9f, 0.2f}},    {1.0f, {1.0f, 1.0f, 1.0f}},
};

}  // namespace

DiffStats diffImages(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels,
                     std::vector<std::uint8_t>* perPixel) {
  DiffStats s;
  s.pixels = pixels;
  if (perPixel) perPixel->resize(pixels);
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* p = a + i * 4;
    const std::uint8_t* q = b + i * 4;
    const int d = std::max(
        {std::abs(int(p[0]) - int(q[0])), std::abs(int(p[1]) - int(q[1])), std::abs(int(p[2]) - int(q[2]))});
    sum += std::uint64_t(d);
    s.max = std::max(s.max, d);
    if (d > 0) ++s.differing;
    if (perPixel) (*perPixel)[i] = std::uint8_t(d);
  }
  s.mean = pixels ? double(sum) / double(pixels) : 0.0;
  return s;
}

glm::u8vec3 heatColor(int diff, int scaleMax) {
  if (diff <= 0) return {0, 0, 0};
  scaleMax = std::max(scaleMax, 1);
  if (diff > scaleMax) return {255, 255, 255};
  // Step 1 sits at the ramp's start, scaleMax at its end: every step, however small, is visible.
  const float t = scaleMax == 1 ? 1.0f : float(diff - 1) / float(scaleMax - 1);
  std::size_t k = 0;
  while (k + 2 < std::size(kRamp) && t > kRamp[k + 1].t) ++k;
  const float u = std::clamp((t - kRamp[k].t) / (kRamp[k + 1].t - kRamp[k].t), 0.0f, 1.0f);
  const glm::vec3 c = glm::mix(kRamp[k].c, kRamp[k + 1].c, u);
  return glm::u8vec3(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f));
}

std::vector<std::uint8_t> heatMap(const std::vector<std::uint8_t>& perPixel, int scaleMax) {
  // One lookup a value: 256 entries instead of a ramp evaluation a pixel.
  glm::u8vec3 table[256];
  for (int d = 0; d < 256; ++d) table[d] = heatColor(d, scaleMax);
  std::vector<std::uint8_t> rgba(perPixel.size() * 4);
  for (std::size_t i = 0; i < perPixel.size(); ++i) {
    const glm::u8vec3 c = table[perPixel[i]];
    rgba[i * 4] = c.r;
    rgba[i * 4 + 1] = c.g;
    rgba[i * 4 + 2] = c.b;
    rgba[i * 4 + 3] = 255;
  }
  return rgba;
}

}  // namespace lightlab
