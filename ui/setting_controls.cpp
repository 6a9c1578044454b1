#include "setting_controls.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ui_map.hpp"

namespace lightlab {

bool settingSlider(Settings& settings, const char* path, const char* format) {
  const SettingField& row = settingField(path);
  const UiDomain& ui = row.ui;
  // No AlwaysClamp: a drag stays in the soft range, a typed value only in the hard one.
  const ImGuiSliderFlags flags = ui.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
  const char* shown = format ? format : ui.format;
  if (const auto* ref = std::get_if<FieldRef<float>>(&row.value)) {
    float& v = (*ref)(settings);
    if (!ImGui::SliderFloat(ui.label, &v, float(ui.min), float(ui.max), shown, flags)) return false;
    v = float(clampToRow(row, v));
    return true;
  }
  int& v = std::get<FieldRef<int>>(row.value)(settings);
  if (!ImGui::SliderInt(ui.label, &v, int(ui.min), int(ui.max), shown, flags)) return false;
  v = int(clampToRow(row, v));
  return true;
}

bool settingCheckbox(Settings& settings, const char* path) {
  const SettingField& row = settingField(path);
  return ImGui::Checkbox(row.ui.label, &std::get<FieldRef<bool>>(row.value)(settings));
}

bool settingColour(Settings& settings, const char* path, int flags) {
  const SettingField& row = settingField(path);
  if (const auto* rgba = std::get_if<FieldRef<glm::vec4>>(&row.value))
    return ImGui::ColorEdit3(row.ui.label, &(*rgba)(settings).x, flags);
  return ImGui::ColorEdit3(row.ui.label, &std::get<FieldRef<glm::vec3>>(row.value)(settings).x, flags);
}

template <typename E>
bool settingCombo(Settings& settings, const char* path, const char* idSuffix) {
  const SettingField& row = settingField(path);
  const EnumRef& ref = std::get<EnumRef>(row.value);
  const std::string id = std::string(row.ui.label) + idSuffix;
  E current{};
  enumFromName(ref.name(settings), current);
  bool changed = false;
  if (ImGui::BeginCombo(id.c_str(), enumLabel(current))) {
    for (const EnumName<E>& value : enumNames(E{})) {
      const bool selected = value.value == current;
      if (ImGui::Selectable(value.label, selected) && !selected) changed = ref.set(settings, value.name);
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();  // restores the combo as the last item
  }
  UiMap::item(id.c_str());
  return changed;
}

template <typename E>
bool settingRadios(Settings& settings, const char* path) {
  const SettingField& row = settingField(path);
  const EnumRef& ref = std::get<EnumRef>(row.value);
  ImGui::TextUnformatted(row.ui.label);
  ImGui::SameLine(ImGui::CalcTextSize(row.ui.label).x + 2.0f * ImGui::GetStyle().ItemSpacing.x);
  const std::string current = ref.name(settings);
  bool changed = false, first = true;
  for (const EnumName<E>& value : enumNames(E{})) {
    if (!first) ImGui::SameLine();
    first = false;
    if (ImGui::RadioButton(value.label, current == value.name) && current != value.name)
      changed = ref.set(settings, value.name);
  }
  return changed;
}

template bool settingCombo<NormalMode>(Settings&, const char*, const char*);
template bool settingCombo<Weighting>(Settings&, const char*, const char*);
template bool settingCombo<NormalMatrixMode>(Settings&, const char*, const char*);
template bool settingCombo<ViewMode>(Settings&, const char*, const char*);
template bool settingRadios<Shading>(Settings&, const char*);

bool msaaCombo(Settings& settings) {
  const SettingField& row = settingField("output.msaa");
  int& msaa = std::get<FieldRef<int>>(row.value)(settings);
  const int current = outputSamples(settings.output);
  std::vector<int> listed = row.ui.choices;
  if (std::find(listed.begin(), listed.end(), current) == listed.end()) listed.push_back(current);
  auto name = [](int n) { return n == 0 ? std::string("off") : std::to_string(n) + "x"; };
  bool changed = false;
  if (ImGui::BeginCombo(row.ui.label, name(current).c_str())) {
    for (int n : listed) {
      if (ImGui::Selectable(name(n).c_str(), n == current) && n != current) {
        msaa = n;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  UiMap::item(row.ui.label);
  return changed;
}

float stepSetting(const SettingField& row, float value, int direction) {
  const float lo = std::min(float(row.ui.min), value), hi = std::max(float(row.ui.max), value);
  const float v = float(clampToRow(row, std::clamp(value + float(direction * row.ui.step), lo, hi)));
  return std::round(v * 1e4f) / 1e4f;
}

void stepSetting(Settings& settings, const char* path, int direction) {
  const SettingField& row = settingField(path);
  float& v = std::get<FieldRef<float>>(row.value)(settings);
  v = stepSetting(row, v, direction);
}

std::string keyStepHelp(const char* what, const char* keys, const char* path) {
  return std::string(what) + " (keys " + keys + ": +/- " + shortestText(float(settingField(path).ui.step)) +
         "). Ctrl+click to type a value.";
}

}  // namespace lightlab
