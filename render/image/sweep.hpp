#pragma once
// The light sweep: the light's azimuth stepped from FROM to TO degrees in N frames (the seed's demo
// played along an arc), the frames' file names, and the contact sheet that shows them all at once.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "tiled_output.hpp"

namespace lightlab {

/// FROM:TO:N, azimuths in degrees (where the light comes from, as the editor's panel says it).
struct SweepSpec {
  float fromDeg = -90.0f;  ///< the seed's demo: from the left ...
  float toDeg = 90.0f;     ///< ... to the right
  int frames = 1;
};

/// The most frames a sweep may have (a contact sheet of 32 x 32 thumbnails).
inline constexpr int kMaxSweepFrames = 1024;

/// Parses "FROM:TO:N" (finite degrees, 1 <= N <= kMaxSweepFrames). On failure returns false and says
/// why in `why`, one line.
bool parseSweep(const std::string& text, SweepSpec& out, std::string& why);

/// The N azimuths, both ends included; N = 1 gives FROM alone.
std::vector<float> sweepAngles(const SweepSpec& spec);

/// The travel direction of a light coming from `azimuthDeg` (0 = from +Z, -90 = from -X) at the
/// elevation `base` has: the editor's azimuth/elevation convention (ui/arcball.hpp).
glm::vec3 sweepDirection(const glm::vec3& base, float azimuthDeg);

/// The azimuth `direction` comes from, degrees in (-180, 180]; `fallback` straight up or down.
float sweepAzimuthOf(const glm::vec3& direction, float fallback);

/// "out/NAME.png" -> "out/NAME_007.png": at least three digits, more when N - 1 needs them.
std::string sweepFrameName(const std::string& output, int index, int frames);
/// "out/NAME.png" -> "out/NAME_sheet.png".
std::string sweepSheetName(const std::string& output);

/// Where the contact sheet puts its thumbnails: a near-square grid, each cell a thumbnail with a
/// label strip under it, `kSheetGap` pixels between cells and around them.
struct SheetLayout {
  int columns = 1, rows = 1;
  int thumbWidth = 1, thumbHeight = 1;
  int labelHeight = 0;
  int width = 1, height = 1;
  /// Top-left pixel of cell `index` (row-major).
  glm::ivec2 cellOrigin(int index) const;
};

inline constexpr int kSheetGap = 4;
inline constexpr int kSheetThumbMax = 256;  ///< widest thumbnail
inline constexpr int kSheetMaxSide = 4096;  ///< the sheet's width stays within this

SheetLayout sheetLayout(int frames, int frameWidth, int frameHeight);

/// The contact sheet, filled a frame at a time and row by row (so no frame need be whole in memory):
/// each thumbnail is a box-filtered reduction of its frame, labelled with its angle in a built-in
/// pixel font.
class ContactSheet {
 public:
  ContactSheet(int frames, int frameWidth, int frameHeight);
  const SheetLayout& layout() const { return m_layout; }
  /// Starts frame `index`, labelled `angleDeg`.
  void beginFrame(int index, float angleDeg);
  /// The frame's next `rows` top-down rows of RGBA8 (frameWidth x 4 bytes each).
  void addRows(const std::uint8_t* rgba, int rows);
  /// Top-down RGBA8, layout().width x layout().height.
  const std::vector<std::uint8_t>& pixels() const { return m_pixels; }

 private:
  void flushRow();
  SheetLayout m_layout;
  int m_frameWidth, m_frameHeight;
  int m_index = -1, m_sourceRow = 0, m_thumbRow = 0;
  std::vector<std::uint32_t> m_sum;  ///< RGBA sums of the thumbnail row being gathered
  std::vector<std::uint32_t> m_count;
  std::vector<std::uint8_t> m_pixels;
};

/// Draws `text` (digits, '-', '.', ':', 'x', and a degree ring for 'o') at (x, y) in a 3x5 pixel font
/// scaled by `scale`, clipped to the image. Returns the width drawn.
int drawPixelText(std::vector<std::uint8_t>& rgba, int width, int height, int x, int y,
                  const std::string& text, int scale, const glm::u8vec4& color);

/// What a sweep did, for --stats and the tests.
struct SweepResult {
  std::vector<std::string> files;  ///< the frames, then the sheet
  TiledStats last;                 ///< the last frame's costs
  double totalMs = 0.0;
};

/// Renders the sweep: frame i with the light at angles[i] (only the light changes between frames),
/// each through renderer.draw into `tiles`, written to sweepFrameName(output, i) with its settings,
/// then the contact sheet to sweepSheetName(output). Throws Error(path, reason).
SweepResult renderSweep(Renderer& renderer, const Settings& settings, TiledRender& tiles,
                        const SweepSpec& spec, const std::string& output);

}  // namespace lightlab
