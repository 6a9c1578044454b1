#include "error_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lightlab {

float errorMapScale(float value) {
  static const float steps[] = {0.1f, 0.2f, 0.5f, 1.0f, 2.0f, 5.0f, 10.0f, 20.0f, 45.0f, 90.0f, 180.0f};
  for (float s : steps)
    if (value <= s) return s;
  return 180.0f;
}

float errorPercentile99(const std::vector<float>& angles) {
  std::vector<float> covered;
  for (float a : angles)
    if (a >= 0.0f && std::isfinite(a)) covered.push_back(a);
  if (covered.empty()) return 0.0f;
  const std::size_t k =
      std::min(covered.size() - 1, std::size_t(std::ceil(0.99 * double(covered.size()))) - 1);
  std::nth_element(covered.begin(), covered.begin() + std::ptrdiff_t(k), covered.end());
  return covered[k];
}

glm::u8vec3 errorRamp(float t) {
  static const glm::vec3 stops[] = {
      {20, 30, 110}, {30, 150, 220}, {60, 200, 110}, {245, 225, 60}, {230, 50, 40}};
  t = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 1.0f;
  const float x = t * 4.0f;
  const int i = std::min(3, int(x));
  const glm::vec3 c = glm::mix(stops[i], stops[i + 1], x - float(i));
  return glm::u8vec3(glm::round(c));
}

std::vector<std::uint8_t> colourErrorMap(const std::vector<float>& angles, float scaleDeg) {
  std::vector<std::uint8_t> rgba(angles.size() * 4);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const glm::u8vec3 c = angles[i] < 0.0f ? glm::u8vec3(40, 40, 44) : errorRamp(angles[i] / scaleDeg);
    rgba[4 * i] = c.r;
    rgba[4 * i + 1] = c.g;
    rgba[4 * i + 2] = c.b;
    rgba[4 * i + 3] = 255;
  }
  return rgba;
}

const char* errorMapTitle(ErrorMapMeasure measure) {
  switch (measure) {
    case ErrorMapMeasure::Exact:
      return "angle from the exact normals";
    case ErrorMapMeasure::FileNormals:
      return "difference from the file's normals";
    case ErrorMapMeasure::Disagreement:
      return "how far the smoothing methods disagree";
  }
  return "";
}

}  // namespace lightlab
