#pragma once
// PNG output through libpng with the settings that made the picture in a tEXt chunk.
#include <cstdint>
#include <string>
#include <vector>

namespace lightlab {

/// The tEXt keyword under which the settings JSON is stored.
inline constexpr const char* kSettingsPngKey = "lightlab:settings";

/// Writes top-down RGBA8 pixels (alpha kept) with an optional tEXt chunk; level is zlib's 0-9.
/// Throws Error(path, reason) on I/O failure.
void writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
              const std::string& settingsJson, int level);

/// A decoded PNG (for tests and for --settings FILE.png).
struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< top-down RGBA8
  std::string settingsJson;        ///< empty if the file has no LightLab tEXt chunk
};

/// Reads any PNG as RGBA8. Throws Error(path, reason).
PngImage readPng(const std::string& path);

/// Only the settings text of a PNG (empty if none), without keeping the pixels. Throws Error(path, reason).
std::string readPngSettings(const std::string& path);

}  // namespace lightlab
