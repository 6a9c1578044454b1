#pragma once
// The error map view's logic: what a pixel measures, the legend's scale, and the colour ramp (how far
// the smoothing methods disagree is render's weightingDisagreementDeg). No GL calls.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene.hpp"

namespace lightlab {

/// What an error map pixel measures.
enum class ErrorMapMeasure {
  Exact,        ///< the angle from exact (analytic) normals: the built-ins, hasExactNormals
  FileNormals,  ///< the angle from the file's NORMAL, which is not exact: a difference, not an error
  Disagreement  ///< no reference: weightingDisagreementDeg (normal_disagreement.hpp)
};

/// The legend's top: the smallest of 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 45, 90, 180 degrees at or above
/// `value` (typically the 99th percentile of the pixels), so maps of similar error share a scale.
float errorMapScale(float value);
/// The 99th percentile of the covered pixels' angles (negative values mark background), 0 if none.
float errorPercentile99(const std::vector<float>& angles);
/// The ramp's colour at t in 0..1 (dark blue, cyan, green, yellow, red), clamped outside.
glm::u8vec3 errorRamp(float t);
/// RGBA8 pixels for `angles` (background, negative, drawn dark grey) on the scale 0..scaleDeg.
std::vector<std::uint8_t> colourErrorMap(const std::vector<float>& angles, float scaleDeg);

/// The legend's title: "angle from the exact normals", "difference from the file's normals", ...
const char* errorMapTitle(ErrorMapMeasure measure);

}  // namespace lightlab
