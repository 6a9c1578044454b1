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

/// A PNG written a few rows at a time, so a picture need never be whole in memory. The file appears at
/// `path` only when finish() succeeds (AtomicFile); destroyed before, it leaves the target as it was.
/// The bytes are those writePng would write for the same rows.
class PngStreamWriter {
 public:
  /// Checks the arguments and creates the temporary file. Throws Error(path, reason).
  PngStreamWriter(const std::string& path, int width, int height, const std::string& settingsJson, int level);
  ~PngStreamWriter();
  PngStreamWriter(const PngStreamWriter&) = delete;
  PngStreamWriter& operator=(const PngStreamWriter&) = delete;

  /// Appends `rows` top-down rows of width x 4 bytes each. Throws Error(path, reason).
  void writeRows(const std::uint8_t* rgba, int rows);
  /// Ends the image once every row is written and renames it over the target. Throws Error.
  void finish();

 private:
  struct Impl;
  Impl* m_impl;  // owned; a plain pointer keeps libpng's types out of this header
};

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
