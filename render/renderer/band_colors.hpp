#pragma once
// The bands view's colours (ViewMode::Bands), for a legend beside the picture: the same numbers as
// BandShade in shaders/lighting_common.glsl.
#include <glm/glm.hpp>

namespace lightlab {

/// N.L is shown in kBandCount bands of 1 / kBandCount each.
inline constexpr int kBandCount = 10;
/// Where N.L <= 0: no diffuse light reaches the surface.
inline constexpr glm::vec3 kUnlitBandColor{0.0f, 0.0f, 0.0f};
/// The terminator line, where N.L = 0.
inline constexpr glm::vec3 kTerminatorColor{1.0f, 0.15f, 0.1f};

/// The grey of band `band` (0 .. kBandCount - 1), N.L in [band / kBandCount, (band + 1) / kBandCount):
/// the cosine at the band's middle, so it reads as the cosine view does there.
inline glm::vec3 bandColor(int band) {
  const int b = band < 0 ? 0 : band >= kBandCount ? kBandCount - 1 : band;
  return glm::vec3((float(b) + 0.5f) / float(kBandCount));
}

/// The band a cosine falls in (clamped to the bands), -1 where it is unlit.
inline int bandOf(float cosTheta) {
  if (!(cosTheta > 0.0f)) return -1;
  const int b = int(cosTheta * float(kBandCount));
  return b >= kBandCount ? kBandCount - 1 : b;
}

}  // namespace lightlab
