#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "arcball.hpp"
#include "setting_controls.hpp"
#include "ui_map.hpp"

namespace lightlab {

namespace {

constexpr float kPi = 3.14159265358979f;

ImU32 toColor(const glm::vec3& c, float alpha = 1.0f) {
  const glm::vec3 k = glm::clamp(c, 0.0f, 1.0f);
  return ImGui::GetColorU32(ImVec4(k.r, k.g, k.b, alpha));
}

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace

float panelLabelWidth() {
  // The widest label with its help marker, in the current font: nothing is cut at any UI scale.
  return ImGui::CalcTextSize("From elevation (?)").x + 2.0f * ImGui::GetStyle().ItemInnerSpacing.x;
}

// The near half of the light sphere, lit by the current light as the seed's equation would light a
// white sphere: a polar mesh with a colour per vertex, for smooth shading and a round outline at any size.
void drawLitHemisphere(ImDrawList* dl, ImVec2 c, float R, const glm::mat3& viewToWorld,
                       const DirectionalLight& L, const glm::vec3& toLight) {
  constexpr int kRings = 12, kSegments = 48;
  auto shade = [&](float x, float y) {
    const float z = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y));
    const float cosT = std::max(0.0f, glm::dot(viewToWorld * glm::vec3(x, y, z), toLight));
    return toColor(L.color * (L.ambientIntensity + L.diffuseIntensity * cosT));
  };
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  const int vertexCount = 1 + kRings * kSegments;
  dl->PrimReserve(3 * kSegments * (2 * kRings - 1), vertexCount);
  const auto base = static_cast<ImDrawIdx>(dl->_VtxCurrentIdx);
  dl->PrimWriteVtx(c, uv, shade(0.0f, 0.0f));
  for (int i = 1; i <= kRings; ++i) {
    const float r = std::sin(0.5f * kPi * static_cast<float>(i) / kRings);  // denser toward the rim
    for (int j = 0; j < kSegments; ++j) {
      const float phi = 2.0f * kPi * static_cast<float>(j) / kSegments;
      const float x = r * std::cos(phi), y = r * std::sin(phi);
      dl->PrimWriteVtx(ImVec2(c.x + x * R, c.y - y * R), uv, shade(x, y));
    }
  }
  auto vtx = [&](int ring, int seg) {
    return static_cast<ImDrawIdx>(base + (ring == 0 ? 0 : 1 + (ring - 1) * kSegments + (seg % kSegments)));
  };
  for (int j = 0; j < kSegments; ++j) {
    dl->PrimWriteIdx(vtx(0, 0));
    dl->PrimWriteIdx(vtx(1, j));
    dl->PrimWriteIdx(vtx(1, j + 1));
  }
  for (int i = 1; i < kRings; ++i) {
    for (int j = 0; j < kSegments; ++j) {
      dl->PrimWriteIdx(vtx(i, j));
      dl->PrimWriteIdx(vtx(i + 1, j));
      dl->PrimWriteIdx(vtx(i + 1, j + 1));
      dl->PrimWriteIdx(vtx(i, j));
      dl->PrimWriteIdx(vtx(i + 1, j + 1));
      dl->PrimWriteIdx(vtx(i, j + 1));
    }
  }
}

bool lightSphereWidget(const char* id, glm::vec3& direction, const Settings& settings,
                       const glm::mat3& viewRotation, float radius) {
  const float R = radius;
  const ImVec2 size(4.0f * R + 8.0f, 4.0f * R + 8.0f);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 c(p0.x + 0.5f * size.x, p0.y + 0.5f * size.y);
  ImGui::InvisibleButton(id, size);
  bool changed = false;
  if (ImGui::IsItemActive()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const glm::vec2 disc((m.x - c.x) / R, -(m.y - c.y) / R);
    const glm::vec3 sunView = arcballPoint(disc, 1.0f);
    glm::vec3 dir;
    if (normalizedDirection(-(glm::transpose(viewRotation) * sunView), dir)) {
      if (ImGui::GetIO().KeyShift) dir = snapDirection(dir, 15.0f);
      if (dir != direction) {
        direction = dir;
        changed = true;
      }
    }
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // The far half: a ring around the disc.
  dl->AddCircleFilled(c, 2.0f * R, IM_COL32(40, 42, 48, 255), 64);
  dl->AddCircle(c, 2.0f * R, IM_COL32(90, 90, 100, 255), 64);
  dl->AddText(ImVec2(c.x - 2.0f * R + 4.0f, c.y - 2.0f * R + 2.0f), IM_COL32(140, 140, 150, 255), "behind");
  // The near half, lit by the current light.
  glm::vec3 toLight;
  if (!normalizedDirection(-direction, toLight)) toLight = {0.0f, 0.0f, 1.0f};
  drawLitHemisphere(dl, c, R, glm::transpose(viewRotation), settings.light, toLight);
  dl->AddCircle(c, R, IM_COL32(150, 150, 160, 255), 48, 1.5f);
  // The sun where it is: on the disc when in front, in the ring when behind.
  const glm::vec3 sun = viewRotation * toLight;
  glm::vec2 pos(sun.x, sun.y);
  if (sun.z < 0.0f) {
    const float horizontal = glm::length(pos);
    const float rr = std::acos(std::clamp(sun.z, -1.0f, 1.0f)) / (0.5f * kPi);
    pos = horizontal > 1e-6f ? pos / horizontal * rr : glm::vec2(0.0f, -2.0f);
  }
  const ImVec2 s(c.x + pos.x * R, c.y - pos.y * R);
  dl->AddLine(s, c, IM_COL32(255, 210, 80, sun.z >= 0.0f ? 200 : 90), 1.5f);
  dl->AddCircleFilled(s, 5.5f, sun.z >= 0.0f ? IM_COL32(255, 200, 40, 255) : IM_COL32(160, 120, 30, 255), 16);
  dl->AddCircle(s, 5.5f, IM_COL32(20, 20, 20, 255), 16);
  if (ImGui::IsItemHovered() && !ImGui::IsItemActive())
    ImGui::SetTooltip(
        "Click or drag to place the sun: where the light comes from (seen from the camera).\n"
        "The ring is the far side. Shift snaps to 15 degrees.");
  return changed;
}

// The raw X, Y, Z of the travel direction, typed freely and applied (normalized) when the fields are left;
// a zero vector is refused and says so until the light moves.
bool directionFields(DirectionalLight& light, LightPanelState& st) {
  bool changed = false;
  if (!st.xyzWasActive && (!st.xyzRefused || light.direction != st.xyzOf)) {
    for (int i = 0; i < 3; ++i) st.xyz[i] = light.direction[i];
    st.xyzOf = light.direction;
    if (st.xyzRefused) st.message.clear();
    st.xyzRefused = false;
  }
  const float w =
      (ImGui::GetContentRegionAvail().x - panelLabelWidth() - 2.0f * ImGui::GetStyle().ItemInnerSpacing.x) /
      3.0f;
  bool anyActive = false;
  const char* ids[3] = {"##dx", "##dy", "##dz"};
  for (int i = 0; i < 3; ++i) {
    if (i > 0) ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::SetNextItemWidth(std::max(w, 30.0f));
    ImGui::InputFloat(ids[i], &st.xyz[i], 0.0f, 0.0f, "%.4f");
    UiMap::item(ids[i]);
    anyActive |= ImGui::IsItemActive();
  }
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::TextUnformatted("Travels along");
  helpMarker(
      "Direction: the way the light travels (world X, Y, Z), from the sun toward the model; the opposite of "
      "where it comes from. Normalized when you leave the fields; "
      "a zero vector has no direction and is refused.");
  if (st.xyzWasActive && !anyActive) {
    glm::vec3 dir;
    if (normalizedDirection(glm::vec3(st.xyz[0], st.xyz[1], st.xyz[2]), dir)) {
      st.message.clear();
      st.xyzRefused = false;
      if (dir != light.direction) {
        light.direction = dir;
        changed = true;
      }
    } else {
      st.message = "(0, 0, 0) has no direction: not applied.";
      st.xyzRefused = true;
      st.xyzOf = light.direction;
    }
  }
  st.xyzWasActive = anyActive;
  UiMap::value("lightMessage", st.message);
  if (!st.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", st.message.c_str());
  return changed;
}

bool lightPanel(Settings& settings, LightPanelState& st, const glm::mat3& viewRotation) {
  bool changed = false;
  DirectionalLight& light = settings.light;

  ImGui::BeginGroup();
  // Smaller in a short window, so more of the sidebar is in view without scrolling.
  const float u = ImGui::GetFontSize() / 13.0f;
  const bool shortWindow = ImGui::GetMainViewport()->WorkSize.y < 900.0f * u;
  changed |=
      lightSphereWidget("##sun", light.direction, settings, viewRotation, (shortWindow ? 30.0f : 40.0f) * u);
  ImGui::EndGroup();

  // Angles: re-derived only when the direction changed elsewhere, so azimuth survives the poles.
  if (light.direction != st.anglesOf) {
    const AzimuthElevation a = toAzimuthElevation(light.direction, st.azimuthDeg);
    st.azimuthDeg = a.azimuthDeg;
    st.elevationDeg = a.elevationDeg;
    st.anglesOf = light.direction;
  }
  ImGui::PushItemWidth(-panelLabelWidth());
  bool anglesChanged = ImGui::DragFloat("From azimuth", &st.azimuthDeg, 0.5f, -180.0f, 180.0f, "%.1f deg",
                                        ImGuiSliderFlags_AlwaysClamp);
  helpMarker(
      "Azimuth: where the light comes from, around the vertical axis: 0 = from +Z (the front), 90 = from "
      "+X. The direction below is where it travels: the opposite way.");
  anglesChanged |= ImGui::DragFloat("From elevation", &st.elevationDeg, 0.5f, -90.0f, 90.0f, "%.1f deg",
                                    ImGuiSliderFlags_AlwaysClamp);
  helpMarker(
      "Elevation: how high the light comes from, above the horizon: 90 = from straight above (it travels "
      "down), -90 = from below.");
  if (anglesChanged) {
    glm::vec3 dir = fromAzimuthElevation({st.azimuthDeg, st.elevationDeg});
    if (ImGui::GetIO().KeyShift) dir = snapDirection(dir, 15.0f);
    light.direction = dir;
    st.anglesOf = dir;
    changed = true;
  }
  ImGui::PopItemWidth();

  changed |= directionFields(light, st);

  ImGui::Checkbox("Light follows camera", &st.followCamera);
  helpMarker(
      "On: the light keeps its direction relative to the camera while you orbit (a headlamp "
      "when it points along the view). Off: it stays fixed in the world. Key: L");

  ImGui::PushItemWidth(-panelLabelWidth());
  changed |= settingColour(settings, "light.color", ImGuiColorEditFlags_Float);
  changed |= settingSlider(settings, "light.ambientIntensity");
  helpMarker(keyStepHelp("Ambient intensity", "A / S", "light.ambientIntensity").c_str());
  changed |= settingSlider(settings, "light.diffuseIntensity");
  helpMarker(keyStepHelp("Diffuse intensity", "Z / X", "light.diffuseIntensity").c_str());
  ImGui::PopItemWidth();
  return changed;
}

bool normalsPanel(Settings& settings) {
  bool changed = false;
  NormalSettings& n = settings.normals;
  ImGui::PushItemWidth(-panelLabelWidth());
  // "##mode": the section header above is "Normals" too, and one ID for both kept the combo shut.
  changed |= settingCombo<NormalMode>(settings, "normals.mode", "##mode");
  helpMarker(
      "file: the model's NORMAL attribute (vertex normals when it has none). face: one normal per "
      "triangle. vertex: smoothed from the faces around each vertex. Key: N toggles face/vertex.");
  ImGui::BeginDisabled(n.mode == NormalMode::Face);
  changed |= settingCombo<Weighting>(settings, "normals.weighting");
  helpMarker("How face normals are averaged at a vertex. uniform is the seed's CalcNormals.");
  changed |= settingCheckbox(settings, "normals.weld");
  helpMarker("Merge vertices at the same position (UV seams) before smoothing.");
  changed |= settingSlider(settings, "normals.creaseDeg", n.creaseDeg >= 180.0f ? "off" : nullptr);
  helpMarker("Edges whose faces meet at more than this angle stay sharp. 180 = off.");
  ImGui::EndDisabled();

  ImGui::Separator();
  ArrowSettings& a = settings.arrows;
  changed |= settingCheckbox(settings, "arrows.show");
  helpMarker(
      "Show the normals as arrows (per vertex, or per triangle for face normals). Max arrows: at most "
      "this many, spread over the surface (0 = all). Key: W");
  ImGui::BeginDisabled(!a.show);
  bool autoLength = a.length <= 0.0f;
  if (ImGui::Checkbox("Auto length", &autoLength)) {
    a.length = autoLength ? 0.0f : 0.1f;
    changed = true;
  }
  helpMarker(
      "1.5 mean edge lengths between the drawn arrows (at most a quarter of the bounding radius); "
      "off: a fraction of the bounding radius.");
  // The rest only while arrows are shown, so the panel below keeps its place (and fits) otherwise.
  if (a.show && !autoLength) changed |= settingSlider(settings, "arrows.length");
  if (a.show) {
    changed |= settingSlider(settings, "arrows.maxArrows", a.maxArrows == 0 ? "all" : nullptr);
    changed |= settingSlider(settings, "arrows.widthPx");
    changed |= settingCheckbox(settings, "arrows.heads");
  }
  changed |= settingColour(settings, "arrows.color");
  ImGui::EndDisabled();
  ImGui::PopItemWidth();
  return changed;
}

bool shadingPanel(Settings& settings) {
  bool changed = false;
  changed |= settingRadios<Shading>(settings, "shading");
  helpMarker(
      "Per fragment: the normal is interpolated and renormalized per pixel (the seed, Phong "
      "shading). Per vertex: the lighting is computed at the vertices and interpolated (Gouraud). Key: G");
  ImGui::PushItemWidth(-panelLabelWidth());
  changed |= settingCombo<NormalMatrixMode>(settings, "normalMatrix");
  helpMarker(
      "How normals reach world space. The seed uses the world matrix itself, which is wrong under "
      "non-uniform scale; the inverse transpose is right.");
  changed |= settingCombo<ViewMode>(settings, "view");
  helpMarker(
      "What the pixels show: the seed's sum, one of its two terms, the raw cosine as grey, or the "
      "normal as a colour, or the cosine in bands of 0.1 with the terminator (N.L = 0) as a red line. "
      "Keys 1-5, V cycles.");
  changed |= settingCheckbox(settings, "wireframe");
  UiMap::item(settingField("wireframe").ui.label);
  changed |= msaaCombo(settings);
  helpMarker(
      "Multisampled anti-aliasing of the viewport and screenshots: smoother edges for an extra pass and "
      "a resolve. The driver may round the count (llvmpipe has only 4x). See Accuracy & cost.");
  changed |= settingColour(settings, "output.background");
  ImGui::PopItemWidth();
  return changed;
}

}  // namespace lightlab
