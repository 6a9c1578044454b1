#include "probe_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ui_map.hpp"

namespace lightlab {

namespace {

constexpr float kPi = 3.14159265358979f;

}  // namespace

void cosineLawDrawing(float angleDeg, float signedCos, float width) {
  const float u = ImGui::GetFontSize() / 13.0f;  // the drawing's strokes and gaps follow the UI scale
  const float lineH = ImGui::GetTextLineHeight();
  const float h = width * 0.55f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + h), IM_COL32(28, 30, 36, 255), 4.0f * u);
  const ImVec2 o(p0.x + width * 0.42f, p0.y + h * 0.82f);
  const float len = h * 0.62f - lineH;
  // The surface, and the normal straight up.
  dl->AddLine(ImVec2(p0.x + 8.0f * u, o.y), ImVec2(p0.x + width - 8.0f * u, o.y),
              IM_COL32(170, 170, 170, 255), 2.0f * u);
  dl->AddLine(o, ImVec2(o.x, o.y - len), IM_COL32(110, 200, 255, 255), 2.0f * u);
  dl->AddText(ImVec2(o.x - ImGui::CalcTextSize("N").x * 0.5f, o.y - len - lineH - 2.0f * u),
              IM_COL32(110, 200, 255, 255), "N");
  // The direction toward the light at the angle: always right of N (0..180 degrees).
  const float a = std::clamp(angleDeg, 0.0f, 180.0f) * kPi / 180.0f;
  const ImVec2 l(o.x + std::sin(a) * len, o.y - std::cos(a) * len);
  dl->AddLine(o, l, IM_COL32(255, 200, 40, 255), 2.0f * u);
  dl->AddCircleFilled(l, 4.0f * u, IM_COL32(255, 200, 40, 255));
  dl->AddText(ImVec2(l.x + 5.0f * u, l.y - lineH), IM_COL32(255, 200, 40, 255), "L");
  // The angle θ as an arc, and its label left of N where no line runs.
  const int steps = 16;
  const float r = len * 0.3f;
  for (int i = 0; i < steps; ++i) {
    const float t0 = a * i / steps, t1 = a * (i + 1) / steps;
    dl->AddLine(ImVec2(o.x + std::sin(t0) * r, o.y - std::cos(t0) * r),
                ImVec2(o.x + std::sin(t1) * r, o.y - std::cos(t1) * r), IM_COL32(230, 230, 230, 255),
                1.5f * u);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f deg", angleDeg);
  const ImVec2 labelSize = ImGui::CalcTextSize(buf);
  dl->AddText(ImVec2(o.x - labelSize.x - 6.0f * u, o.y - r - labelSize.y), IM_COL32(230, 230, 230, 255), buf);
  // cos θ: the light's projection on N, and a bar of the diffuse factor.
  if (signedCos > 0.0f) {
    const ImVec2 foot(o.x, l.y);
    dl->AddLine(l, foot, IM_COL32(255, 200, 40, 110), 1.0f * u);
    dl->AddLine(ImVec2(o.x - 3.0f * u, o.y), ImVec2(o.x - 3.0f * u, foot.y), IM_COL32(255, 255, 255, 220),
                3.0f * u);
  }
  const float barX = p0.x + width - 26.0f * u, barTop = o.y - len;
  dl->AddRect(ImVec2(barX, barTop), ImVec2(barX + 12.0f * u, o.y), IM_COL32(120, 120, 120, 255));
  dl->AddRectFilled(ImVec2(barX, o.y - len * std::clamp(signedCos, 0.0f, 1.0f)),
                    ImVec2(barX + 12.0f * u, o.y), IM_COL32(240, 240, 240, 255));
  std::snprintf(buf, sizeof buf, "cos %.3f", signedCos + 0.0f);
  dl->AddText(ImVec2(p0.x + 8.0f * u, p0.y + 4.0f * u), IM_COL32(230, 230, 230, 255), buf);
  if (signedCos < 0.0f)
    dl->AddText(ImVec2(p0.x + 8.0f * u, p0.y + 4.0f * u + lineH), IM_COL32(255, 130, 110, 255),
                "facing away: max(0, cos) = 0");
}

namespace {

void swatch(const char* label, const glm::vec3& c) {
  const float side = ImGui::GetTextLineHeight();
  ImGui::ColorButton(label, ImVec4(std::min(c.r, 1.0f), std::min(c.g, 1.0f), std::min(c.b, 1.0f), 1.0f),
                     ImGuiColorEditFlags_NoTooltip, ImVec2(side, side));
  ImGui::SameLine();
  ImGui::Text("%-8s %.3f %.3f %.3f", label, c.r, c.g, c.b);
}

ProbeWindowAction pinList(const ProbePins& pins) {
  ProbeWindowAction action;
  ImGui::Separator();
  ImGui::Text("Pinned %d / %d", int(pins.pins().size()), ProbePins::kMaxPins);
  ImGui::SameLine();
  ImGui::TextDisabled(pins.full() ? "(full: remove one to pin more)" : "Shift+click the model to pin");
  for (const ProbePin& p : pins.pins()) {
    const std::string id = "x##pin" + std::to_string(p.number);
    if (ImGui::SmallButton(id.c_str())) action.removePin = p.number;
    UiMap::item(("unpin:" + std::to_string(p.number)).c_str());
    ImGui::SameLine();
    ImGui::TextUnformatted(pinLegend(p).c_str());
  }
  if (!pins.pins().empty() && ImGui::SmallButton("Clear pins")) action.clearPins = true;
  std::string listed;
  for (const ProbePin& p : pins.pins()) listed += pinLegend(p) + "\n";
  UiMap::value("pins", listed);
  return action;
}

}  // namespace

ProbeWindowAction probeContents(const ProbeSample& s, const Settings& settings, const ProbePins& pins) {
  if (!s.valid) {
    ImGui::TextDisabled("Hover the model to probe a pixel.");
  } else {
    ImGui::Text("N  %+.3f %+.3f %+.3f  (surface normal)", s.normal.x + 0.0f, s.normal.y + 0.0f,
                s.normal.z + 0.0f);
    ImGui::Text("L  %+.3f %+.3f %+.3f  (toward the light)", s.toLight.x + 0.0f, s.toLight.y + 0.0f,
                s.toLight.z + 0.0f);
    const std::string cosine = probeCosineText(s, settings.shading);
    ImGui::Text("angle %.1f deg   %s", s.angleDeg, cosine.c_str());
    UiMap::value("probeCos", cosine);
    swatch("surface", s.surface);
    swatch("colour", settings.light.color);
    swatch("ambient", s.ambient);
    swatch("diffuse", s.diffuse);
    swatch("= pixel", s.result);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", probeFormulaText(s, settings.light).c_str());
    ImGui::PopTextWrapPos();
    cosineLawDrawing(s.angleDeg, s.signedCos, ImGui::GetContentRegionAvail().x);
  }
  return pinList(pins);
}

ProbeWindowAction probeWindow(bool* open, const ProbeSample& sample, const Settings& settings,
                              const ProbePins& pins, glm::vec2 pos) {
  ProbeWindowAction action;
  if (!*open) return action;
  const float em = ImGui::GetFontSize();
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  // One size whatever it shows, so the window never jumps under the mouse; within the main window.
  ImGui::SetNextWindowPos(ImVec2(pos.x, pos.y), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(28.0f * em, vp->WorkSize.x - 2.0f * em),
                                  std::min(44.0f * em, vp->WorkSize.y - 2.0f * em)),
                           ImGuiCond_Always);
  if (ImGui::Begin("Pixel probe", open, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse))
    action = probeContents(sample, settings, pins);
  ImGui::End();
  return action;
}

void drawPinMarks(ImDrawList* dl, const std::vector<PinMark>& marks, glm::vec2 offset) {
  if (!dl) return;
  const float u = ImGui::GetFontSize() / 13.0f;
  for (const PinMark& m : marks) {
    const ImVec2 c(m.pixel.x + offset.x, m.pixel.y + offset.y);
    dl->AddCircleFilled(c, 9.0f * u, IM_COL32(20, 20, 24, 200), 20);
    dl->AddCircle(c, 9.0f * u, IM_COL32(120, 255, 160, 255), 20, 2.0f * u);
    const std::string n = std::to_string(m.number);
    const ImVec2 ns = ImGui::CalcTextSize(n.c_str());
    dl->AddText(ImVec2(c.x - ns.x * 0.5f, c.y - ns.y * 0.5f), IM_COL32(255, 255, 255, 255), n.c_str());
    const char* cosText = m.label.c_str() + n.size();  // the label without its number
    const ImVec2 ts = ImGui::CalcTextSize(cosText);
    const ImVec2 t(c.x + 12.0f * u, c.y - ts.y * 0.5f);
    dl->AddRectFilled(ImVec2(t.x - 2.0f * u, t.y - 1.0f * u),
                      ImVec2(t.x + ts.x + 2.0f * u, t.y + ts.y + 1.0f * u), IM_COL32(20, 20, 24, 180),
                      3.0f * u);
    dl->AddText(t, IM_COL32(120, 255, 160, 255), cosText);
  }
}

}  // namespace lightlab
