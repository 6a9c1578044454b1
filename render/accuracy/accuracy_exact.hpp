#pragma once
// The exact picture of a reference surface, computed on the CPU, and the per-pixel statistics the
// accuracy figures take of a render against it.
#include <cstdint>
#include <optional>
#include <vector>

#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

struct ErrorStat;

/// An RGBA picture (rows top to bottom) and, per pixel, whether the surface covers its centre.
struct ExactImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  std::vector<std::uint8_t> covered;
};

/// The picture `settings` would give of `scene` were it drawn from its analytic surface: per pixel, the
/// ray through the pixel's centre (the renderer's camera) against the surface, its exact normal, the
/// seed's lighting equation in double, rounded to 8 bits as GL does. Nothing when the scene is not a
/// reference surface at the origin, or the settings call for what it does not model (sRGB, the normals
/// view, a texture).
std::optional<ExactImage> exactImage(const Scene& scene, const Settings& settings, int width, int height);

/// Per pixel the largest channel difference in 1/255 steps, over the pixels `mask` marks: mean, 99th
/// percentile and max. Pixels are RGBA, rows top to bottom.
ErrorStat pixelErrorStat(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                         const std::vector<std::uint8_t>& mask);

/// Pixels within `radius` of the boundary of `covered` (on either side): where edges are drawn.
std::vector<std::uint8_t> edgeMask(const std::vector<std::uint8_t>& covered, int width, int height,
                                   int radius);

/// Covered and at least `radius` pixels from the boundary in both masks: where shading, not the
/// silhouette, decides the colour.
std::vector<std::uint8_t> interiorMask(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                                       int width, int height, int radius);

}  // namespace lightlab
