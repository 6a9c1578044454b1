#pragma once
// The difference of two pictures as the split view shows it: per pixel the largest channel |A - B| in
// 1/255 steps, its max and mean, and the heat map that makes a difference of 1/255 visible.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace lightlab {

/// What |A - B| holds, in 1/255 steps of the largest RGB channel difference.
struct DiffStats {
  int max = 0;
  double mean = 0.0;          ///< over every pixel
  std::size_t differing = 0;  ///< pixels with a difference of at least 1/255
  std::size_t pixels = 0;
};

/// Per pixel the largest of |R_A - R_B|, |G_A - G_B|, |B_A - B_B| (alpha ignored: both are drawn opaque),
/// written to `perPixel` (one byte a pixel) when it is given. `a` and `b` hold `pixels` RGBA8 pixels.
DiffStats diffImages(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels,
                     std::vector<std::uint8_t>* perPixel = nullptr);

/// The heat map's top: the largest difference, at least 1, so the ramp spans what the image holds.
inline int heatScaleMax(const DiffStats& s) {
  return s.max < 1 ? 1 : s.max;
}

/// The colour of a difference of `diff`/255 on a ramp whose top is `scaleMax`/255: 0 is black, and every
/// step from 1 to scaleMax its own colour from dark blue through red and yellow to white (brighter with
/// each step); a value past the top is white.
glm::u8vec3 heatColor(int diff, int scaleMax);

/// The heat map of `perPixel` (diffImages' output), RGBA8, opaque.
std::vector<std::uint8_t> heatMap(const std::vector<std::uint8_t>& perPixel, int scaleMax);

}  // namespace lightlab
