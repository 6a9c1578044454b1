#include "ui_map.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "atomic_file.hpp"

namespace lightlab {

namespace {

struct MapState {
  std::string path;
  nlohmann::json items = nlohmann::json::object();
  nlohmann::json values = nlohmann::json::object();
  std::string written;
};

MapState* state() {
  static MapState* s = [] {
    const char* path = std::getenv("LIGHTLAB_UI_MAP");
    if (!path || !*path) return static_cast<MapState*>(nullptr);
    static MapState m;
    m.path = path;
    return &m;
  }();
  return s;
}

}  // namespace

bool UiMap::enabled() {
  return state() != nullptr;
}

void UiMap::item(const char* name) {
  MapState* s = state();
  if (!s) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  // A combo's popup is named after the combo's ID (ImGui's BeginCombo), so this tells whether it is open.
  const ImGuiID popup = ImHashStr("##ComboPopup", 0, ImGui::GetItemID());
  nlohmann::json entry = {{"rect", {a.x, a.y, b.x, b.y}},
                          {"active", ImGui::IsItemActive()},
                          {"open", ImGui::IsPopupOpen(popup, ImGuiPopupFlags_None)}};
  if (ImGuiInputTextState* text = ImGui::GetInputTextState(ImGui::GetItemID()); text && ImGui::IsItemActive())
    entry["text"] = std::string(text->TextA.Data ? text->TextA.Data : "", std::size_t(text->CurLenA));
  s->items[name] = std::move(entry);
}

void UiMap::value(const char* name, const std::string& text) {
  if (MapState* s = state()) s->values[name] = text;
}

void UiMap::endFrame() {
  MapState* s = state();
  if (!s) return;
  s->values["popupOpen"] =
      ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel) ? "1" : "0";
  const std::string text = nlohmann::json{{"items", s->items}, {"values", s->values}}.dump(
      -1, ' ', false, nlohmann::json::error_handler_t::replace);
  s->items = nlohmann::json::object();
  s->values = nlohmann::json::object();
  if (text == s->written) return;
  try {
    writeFileAtomically(s->path, text);
    s->written = text;
  } catch (const std::exception& e) {
    std::cerr << "lightlab: UI map: " << e.what() << "\n";
  }
}

}  // namespace lightlab
