#include "ui_scale.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "atomic_file.hpp"

namespace lightlab {

float stepUiScale(float current, int step) {
  if (step == 0) return 1.0f;
  const std::size_t n = std::size(kUiScaleSteps);
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (std::abs(kUiScaleSteps[i] - current) < std::abs(kUiScaleSteps[nearest] - current)) nearest = i;
  // Off the table (an edited file): the first step goes to the nearest entry in that direction.
  if (step > 0 && kUiScaleSteps[nearest] > current + 1e-4f) return kUiScaleSteps[nearest];
  if (step < 0 && kUiScaleSteps[nearest] < current - 1e-4f) return kUiScaleSteps[nearest];
  const long i = std::clamp(long(nearest) + (step > 0 ? 1 : -1), 0L, long(n) - 1);
  return kUiScaleSteps[i];
}

float uiFontPixels(float monitorScale, float userScale) {
  const float m = std::isfinite(monitorScale) && monitorScale > 0.0f ? monitorScale : 1.0f;
  const float u = std::isfinite(userScale) && userScale > 0.0f ? userScale : 1.0f;
  return std::clamp(std::round(kBaseFontPixels * m * u), 8.0f, 96.0f);
}

float loadUiScale(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return 1.0f;
  const nlohmann::json j = nlohmann::json::parse(std::istreambuf_iterator<char>(in), {}, nullptr, false);
  if (!j.is_object() || !j.contains("uiScale") || !j["uiScale"].is_number()) return 1.0f;
  const float s = j["uiScale"].get<float>();
  return std::isfinite(s) && s >= kUiScaleSteps[0] && s <= kUiScaleSteps[std::size(kUiScaleSteps) - 1] ? s
                                                                                                       : 1.0f;
}

bool saveUiScale(const std::filesystem::path& file, float scale) {
  try {
    writeFileAtomically(file.string(), nlohmann::json{{"uiScale", scale}}.dump() + "\n");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace lightlab
