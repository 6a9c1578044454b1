#include "sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "error.hpp"
#include "unit_vector.hpp"

namespace lightlab {

namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;

// One finite number, the whole of `text`.
bool parseNumber(const std::string& text, float& out) {
  char* end = nullptr;
  const float f = std::strtof(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(f)) return false;
  out = f;
  return true;
}

// 3x5 glyphs, a row per entry, the top row first, bit 2 the left column.
struct Glyph {
  char c;
  unsigned char rows[5];
};
constexpr Glyph kGlyphs[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'-', {0, 0, 7, 0, 0}}, {'.', {0, 0, 0, 0, 2}},
    {'o', {7, 5, 7, 0, 0}}, {':', {0, 2, 0, 2, 0}}, {'x', {0, 5, 2, 5, 0}}, {' ', {0, 0, 0, 0, 0}},
};

const Glyph* glyphOf(char c) {
  for (const Glyph& g : kGlyphs)
    if (g.c == c) return &g;
  return nullptr;
}

// "-90o", "22.5o": the angle as the label shows it, to a tenth of a degree.
std::string angleLabel(float deg) {
  char buf[32];
  const float tenths = std::round(deg * 10.0f);
  if (std::fmod(std::fabs(tenths), 10.0f) == 0.0f)
    std::snprintf(buf, sizeof buf, "%.0fo", double(tenths / 10.0f) + 0.0);
  else
    std::snprintf(buf, sizeof buf, "%.1fo", double(tenths / 10.0f));
  return buf;
}

std::string withSuffix(const std::string& output, const std::string& suffix) {
  const std::filesystem::path p(output);
  const std::string ext = p.has_extension() ? p.extension().string() : ".png";
  std::filesystem::path stem = p;
  stem.replace_extension();
  return stem.string() + suffix + ext;
}

}  // namespace

bool parseSweep(const std::string& text, SweepSpec& out, std::string& why) {
  const std::size_t a = text.find(':');
  const std::size_t b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
    why = "expected FROM:TO:N (azimuths in degrees and a frame count), e.g. -90:90:7";
    return false;
  }
  SweepSpec s;
  if (!parseNumber(text.substr(0, a), s.fromDeg) || !parseNumber(text.substr(a + 1, b - a - 1), s.toDeg)) {
    why = "FROM and TO must be finite numbers of degrees, e.g. -90:90:7";
    return false;
  }
  const std::string n = text.substr(b + 1);
  char* end = nullptr;
  const long frames = std::strtol(n.c_str(), &end, 10);
  if (n.empty() || end != n.c_str() + n.size() || frames < 1 || frames > kMaxSweepFrames) {
    why = "N must be a whole number of frames from 1 to " + std::to_string(kMaxSweepFrames);
    return false;
  }
  s.frames = int(frames);
  out = s;
  return true;
}

std::vector<float> sweepAngles(const SweepSpec& spec) {
  std::vector<float> angles;
  if (spec.frames < 1) return angles;
  angles.reserve(std::size_t(spec.frames));
  for (int i = 0; i < spec.frames; ++i) {
    // In double and with exact ends, so TO is TO and not FROM + (N - 1) * step's rounding.
    const double t = spec.frames == 1 ? 0.0 : double(i) / double(spec.frames - 1);
    angles.push_back(i == spec.frames - 1 && spec.frames > 1
                         ? spec.toDeg
                         : float(double(spec.fromDeg) + (double(spec.toDeg) - double(spec.fromDeg)) * t));
  }
  return angles;
}

glm::vec3 sweepDirection(const glm::vec3& base, float azimuthDeg) {
  glm::vec3 from(0.0f, 0.0f, 1.0f);
  if (!scaleSafeNormalize(-base, from)) from = {0.0f, 0.0f, 1.0f};
  const float el = std::asin(std::clamp(from.y, -1.0f, 1.0f));
  const float az = azimuthDeg * kDeg;
  return -glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

float sweepAzimuthOf(const glm::vec3& direction, float fallback) {
  glm::vec3 from;
  if (!scaleSafeNormalize(-direction, from)) return fallback;
  if (std::sqrt(from.x * from.x + from.z * from.z) < 1e-6f) return fallback;
  return std::atan2(from.x, from.z) / kDeg + 0.0f;
}

std::string sweepFrameName(const std::string& output, int index, int frames) {
  int digits = 3;
  for (int n = std::max(frames - 1, 0); n >= 1000; n /= 10) ++digits;
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%0*d", digits, index);
  return withSuffix(output, buf);
}

std::string sweepSheetName(const std::string& output) {
  return withSuffix(output, "_sheet");
}

glm::ivec2 SheetLayout::cellOrigin(int index) const {
  const int col = index % columns, row = index / columns;
  return {kSheetGap + col * (thumbWidth + kSheetGap),
          kSheetGap + row * (thumbHeight + labelHeight + kSheetGap)};
}

SheetLayout sheetLayout(int frames, int frameWidth, int frameHeight) {
  SheetLayout l;
  frames = std::max(frames, 1);
  l.columns = int(std::ceil(std::sqrt(double(frames))));
  l.rows = (frames + l.columns - 1) / l.columns;
  const int fit = (kSheetMaxSide - kSheetGap) / l.columns - kSheetGap;
  l.thumbWidth = std::max(1, std::min({frameWidth, kSheetThumbMax, fit}));
  l.thumbHeight = std::max(1, int(std::lround(double(l.thumbWidth) * frameHeight / std::max(frameWidth, 1))));
  // Labels at scale 2 (10 pixels tall) need 14 rows; a thumbnail too small for them gets none.
  l.labelHeight = l.thumbWidth >= 48 ? 14 : 0;
  l.width = kSheetGap + l.columns * (l.thumbWidth + kSheetGap);
  l.height = kSheetGap + l.rows * (l.thumbHeight + l.labelHeight + kSheetGap);
  return l;
}

ContactSheet::ContactSheet(int frames, int frameWidth, int frameHeight)
    : m_layout(sheetLayout(frames, frameWidth, frameHeight)),
      m_frameWidth(frameWidth),
      m_frameHeight(frameHeight) {
  // A dark grey ground, so the black background of each frame reads as its own rectangle.
  m_pixels.resize(std::size_t(m_layout.width) * std::size_t(m_layout.height) * 4);
  for (std::size_t i = 0; i < m_pixels.size(); i += 4) {
    m_pixels[i] = m_pixels[i + 1] = m_pixels[i + 2] = 48;
    m_pixels[i + 3] = 255;
  }
}

void ContactSheet::beginFrame(int index, float angleDeg) {
  m_index = index;
  m_sourceRow = 0;
  m_thumbRow = 0;
  m_sum.assign(std::size_t(m_layout.thumbWidth) * 4, 0);
  m_count.assign(std::size_t(m_layout.thumbWidth), 0);
  if (m_layout.labelHeight > 0) {
    const glm::ivec2 o = m_layout.cellOrigin(index);
    drawPixelText(m_pixels, m_layout.width, m_layout.height, o.x + 2, o.y + m_layout.thumbHeight + 2,
                  angleLabel(angleDeg), 2, {230, 230, 230, 255});
  }
}

void ContactSheet::addRows(const std::uint8_t* rgba, int rows) {
  if (m_index < 0) return;
  const int tw = m_layout.thumbWidth, th = m_layout.thumbHeight;
  for (int r = 0; r < rows && m_sourceRow < m_frameHeight; ++r, ++m_sourceRow) {
    const int ty = int(std::int64_t(m_sourceRow) * th / m_frameHeight);
    if (ty != m_thumbRow) flushRow();
    m_thumbRow = ty;
    const std::uint8_t* row = rgba + std::size_t(r) * std::size_t(m_frameWidth) * 4;
    for (int x = 0; x < m_frameWidth; ++x) {
      const int tx = int(std::int64_t(x) * tw / m_frameWidth);
      for (int c = 0; c < 4; ++c)
        m_sum[std::size_t(tx) * 4 + std::size_t(c)] += row[std::size_t(x) * 4 + std::size_t(c)];
      ++m_count[std::size_t(tx)];
    }
  }
  if (m_sourceRow == m_frameHeight) flushRow();
}

void ContactSheet::flushRow() {
  const glm::ivec2 o = m_layout.cellOrigin(m_index);
  const int y = o.y + m_thumbRow;
  for (int tx = 0; tx < m_layout.thumbWidth; ++tx) {
    const std::uint32_t n = m_count[std::size_t(tx)];
    if (n == 0) continue;
    std::uint8_t* dst = &m_pixels[(std::size_t(y) * std::size_t(m_layout.width) + std::size_t(o.x + tx)) * 4];
    for (int c = 0; c < 3; ++c)
      dst[c] = std::uint8_t((m_sum[std::size_t(tx) * 4 + std::size_t(c)] + n / 2) / n);
    dst[3] = 255;
  }
  std::fill(m_sum.begin(), m_sum.end(), 0u);
  std::fill(m_count.begin(), m_count.end(), 0u);
}

int drawPixelText(std::vector<std::uint8_t>& rgba, int width, int height, int x, int y,
                  const std::string& text, int scale, const glm::u8vec4& color) {
  int pen = x;
  for (char ch : text) {
    const Glyph* g = glyphOf(ch);
    if (!g) continue;
    for (int gy = 0; gy < 5 * scale; ++gy) {
      for (int gx = 0; gx < 3 * scale; ++gx) {
        if (!(g->rows[gy / scale] & (4 >> (gx / scale)))) continue;
        const int px = pen + gx, py = y + gy;
        if (px < 0 || py < 0 || px >= width || py >= height) continue;
        std::uint8_t* d = &rgba[(std::size_t(py) * std::size_t(width) + std::size_t(px)) * 4];
        d[0] = color.r;
        d[1] = color.g;
        d[2] = color.b;
        d[3] = color.a;
      }
    }
    pen += 4 * scale;
  }
  return pen - x;
}

}  // namespace lightlab
