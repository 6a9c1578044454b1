#include "annotate.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace lightlab {

namespace {

struct Rgb {
  float r, g, b;
};

// One image to draw into: blends a colour at a coverage, clipped to the picture.
class Canvas {
 public:
  Canvas(std::vector<std::uint8_t>& rgba, int w, int h) : m_rgba(rgba), m_w(w), m_h(h) {}

  void blend(int x, int y, Rgb c, float coverage) {
    if (x < 0 || y < 0 || x >= m_w || y >= m_h || coverage <= 0.0f) return;
    std::uint8_t* p = &m_rgba[(std::size_t(y) * std::size_t(m_w) + std::size_t(x)) * 4];
    const float a = std::min(coverage, 1.0f);
    p[0] = std::uint8_t(std::lround(p[0] * (1.0f - a) + c.r * 255.0f * a));
    p[1] = std::uint8_t(std::lround(p[1] * (1.0f - a) + c.g * 255.0f * a));
    p[2] = std::uint8_t(std::lround(p[2] * (1.0f - a) + c.b * 255.0f * a));
    p[3] = std::uint8_t(std::lround(p[3] * (1.0f - a) + 255.0f * a));  // a mark on a transparent shot shows
  }

  void rect(float x0, float y0, float x1, float y1, Rgb c, float alpha) {
    for (int y = int(std::floor(y0)); y < int(std::ceil(y1)); ++y)
      for (int x = int(std::floor(x0)); x < int(std::ceil(x1)); ++x) blend(x, y, c, alpha);
  }

  // A disc of radius `outer`, hollow inside `inner` (0: filled), its edge anti-aliased.
  void ring(float cx, float cy, float inner, float outer, Rgb c, float alpha) {
    for (int y = int(cy - outer - 1); y <= int(cy + outer + 1); ++y) {
      for (int x = int(cx - outer - 1); x <= int(cx + outer + 1); ++x) {
        const float d = std::hypot(float(x) + 0.5f - cx, float(y) + 0.5f - cy);
        const float cover = std::clamp(outer - d + 0.5f, 0.0f, 1.0f) *
                            (inner > 0.0f ? std::clamp(d - inner + 0.5f, 0.0f, 1.0f) : 1.0f);
        blend(x, y, c, cover * alpha);
      }
    }
  }

  // Text in the current ImGui font from its CPU-side atlas, `scale` pixels per font pixel.
  float text(float x, float y, const std::string& s, Rgb c, int scale) {
    ImFont* font = ImGui::GetFont();
    unsigned char* atlas = nullptr;
    int aw = 0, ah = 0;
    ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&atlas, &aw, &ah);
    if (!font || !atlas) return x;
    for (unsigned char ch : s) {
      const ImFontGlyph* g = font->FindGlyph(ImWchar(ch));
      if (!g) continue;
      // The atlas is oversampled (3x across by default): each output pixel averages the texels it covers.
      const int qw = int(std::lround((g->X1 - g->X0) * float(scale)));
      const int qh = int(std::lround((g->Y1 - g->Y0) * float(scale)));
      const float tu0 = g->U0 * float(aw), tu1 = g->U1 * float(aw), tv0 = g->V0 * float(ah),
                  tv1 = g->V1 * float(ah);
      for (int j = 0; j < qh; ++j) {
        const int ty0 = int(tv0 + (tv1 - tv0) * float(j) / float(qh));
        const int ty1 = std::max(ty0 + 1, int(tv0 + (tv1 - tv0) * float(j + 1) / float(qh)));
        for (int i = 0; i < qw; ++i) {
          const int tx0 = int(tu0 + (tu1 - tu0) * float(i) / float(qw));
          const int tx1 = std::max(tx0 + 1, int(tu0 + (tu1 - tu0) * float(i + 1) / float(qw)));
          float sum = 0.0f;
          int n = 0;
          for (int ty = ty0; ty < ty1 && ty < ah; ++ty)
            for (int tx = tx0; tx < tx1 && tx < aw; ++tx, ++n)
              sum += float(atlas[std::size_t(ty) * std::size_t(aw) + std::size_t(tx)]);
          if (n > 0)
            blend(int(std::lround(x + g->X0 * float(scale))) + i,
                  int(std::lround(y + g->Y0 * float(scale))) + j, c, sum / (255.0f * float(n)));
        }
      }
      x += g->AdvanceX * float(scale);
    }
    return x;
  }

  float textWidth(const std::string& s, int scale) const {
    return ImGui::CalcTextSize(s.c_str()).x * float(scale);
  }

 private:
  std::vector<std::uint8_t>& m_rgba;
  int m_w, m_h;
};

constexpr Rgb kMarkGreen{120.0f / 255.0f, 1.0f, 160.0f / 255.0f};
constexpr Rgb kDark{20.0f / 255.0f, 20.0f / 255.0f, 24.0f / 255.0f};
constexpr Rgb kWhite{1.0f, 1.0f, 1.0f};

}  // namespace

std::vector<std::string> pinLegendLines(const ProbePins& pins) {
  std::vector<std::string> lines = {"Pinned probes: cos = N.L at each point"};
  for (const ProbePin& p : pins.pins()) lines.push_back(pinLegend(p));
  return lines;
}

void annotateImage(std::vector<std::uint8_t>& rgba, int width, int height, const std::vector<PinMark>& marks,
                   const std::vector<std::string>& legend, int scale) {
  if (width <= 0 || height <= 0 || rgba.size() < std::size_t(width) * std::size_t(height) * 4) return;
  if (!ImGui::GetCurrentContext()) return;
  Canvas canvas(rgba, width, height);
  const int k = std::max(1, scale);
  const float line = ImGui::GetFontSize() * float(k);
  for (const PinMark& m : marks) {
    const float r = 9.0f * float(k), cx = m.pixel.x, cy = m.pixel.y;
    canvas.ring(cx, cy, 0.0f, r, kDark, 0.8f);
    canvas.ring(cx, cy, r - 2.0f * float(k), r, kMarkGreen, 1.0f);
    const std::string n = std::to_string(m.number);
    canvas.text(cx - canvas.textWidth(n, k) * 0.5f, cy - line * 0.5f, n, kWhite, k);
    const std::string cosText = m.label.substr(std::min(m.label.size(), n.size() + 2));
    const float tx = cx + r + 3.0f * float(k), ty = cy - line * 0.5f;
    canvas.rect(tx - 2.0f * float(k), ty - float(k), tx + canvas.textWidth(cosText, k) + 2.0f * float(k),
                ty + line + float(k), kDark, 0.7f);
    canvas.text(tx, ty, cosText, kMarkGreen, k);
  }
  if (legend.empty()) return;
  float w = 0.0f;
  for (const std::string& s : legend) w = std::max(w, canvas.textWidth(s, k));
  const float pad = 6.0f * float(k);
  canvas.rect(pad, pad, pad * 3.0f + w, pad * 3.0f + line * float(legend.size()), kDark, 0.75f);
  for (std::size_t i = 0; i < legend.size(); ++i)
    canvas.text(pad * 2.0f, pad * 2.0f + line * float(i), legend[i], i == 0 ? kWhite : kMarkGreen, k);
}

}  // namespace lightlab
