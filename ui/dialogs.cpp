#include "dialogs.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <utility>

#include "ui_map.hpp"

namespace lightlab {

void PathDialog::open(std::string title, std::string confirm, std::string path) {
  m_title = std::move(title);
  m_confirm = std::move(confirm);
  m_path = std::move(path);
  m_open = true;
  m_focus = true;
}

bool PathDialog::draw(const std::vector<std::string>* recent, std::string& path) {
  if (!m_open) return false;
  bool confirmed = false;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.3f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(560.0f, 0.0f), ImGuiCond_Appearing);
  // The title may change (Save / Save as); the ID stays, and differs between the dialogs so two open
  // at once are two windows, not one with two "##path" fields fighting over one ID.
  const std::string id = m_title + "###pathdialog-" + m_confirm;
  if (ImGui::Begin(id.c_str(), &m_open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    if (m_focus) {
      ImGui::SetKeyboardFocusHere();
      m_focus = false;
    }
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::InputText("##path", &m_path, ImGuiInputTextFlags_EnterReturnsTrue)) confirmed = true;
    UiMap::item("path");
    UiMap::value("pathDialog", m_title);
    if (recent && !recent->empty()) {
      ImGui::TextDisabled("Recent");
      if (ImGui::BeginListBox("##recent",
                              ImVec2(-1.0f, std::min<float>(8.0f, recent->size()) * 20.0f + 6.0f))) {
        for (const std::string& r : *recent) {
          if (ImGui::Selectable(r.c_str(), r == m_path, ImGuiSelectableFlags_AllowDoubleClick)) {
            m_path = r;
            if (ImGui::IsMouseDoubleClicked(0)) confirmed = true;
          }
        }
        ImGui::EndListBox();
      }
    }
    if (ImGui::Button(m_confirm.c_str(), ImVec2(100.0f, 0.0f))) confirmed = true;
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(100.0f, 0.0f)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      m_open = false;
  }
  ImGui::End();
  if (confirmed && !m_path.empty()) {
    path = m_path;
    m_open = false;
    return true;
  }
  return false;
}

bool screenshotDialog(bool* open, ScreenshotOptions& o, int maxSize, int viewportWidth, int viewportHeight) {
  if (!*open) return false;
  bool take = false;
  ImGui::SetNextWindowSize(ImVec2(400.0f, 0.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Screenshot", open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::Checkbox("Viewport size", &o.viewportSize);
    if (o.viewportSize) {
      ImGui::SameLine();
      ImGui::TextDisabled("(%d x %d)", viewportWidth, viewportHeight);
    } else {
      int wh[2] = {o.width, o.height};
      ImGui::SetNextItemWidth(200.0f);
      if (ImGui::InputInt2("Size", wh)) {
        o.width = std::clamp(wh[0], 1, std::max(1, maxSize));
        o.height = std::clamp(wh[1], 1, std::max(1, maxSize));
      }
      UiMap::item("shotSize");
      ImGui::SameLine();
      ImGui::TextDisabled("max %d", maxSize);
    }
    ImGui::SetNextItemWidth(200.0f);
    ImGui::Combo("Normal arrows", &o.arrows, "as in the viewport\0without\0with\0");
    UiMap::item("Normal arrows");
    ImGui::Checkbox("Transparent background", &o.transparent);
    ImGui::Checkbox("Name after the model (<model>_NNN.png)", &o.autoName);
    ImGui::SetNextItemWidth(-60.0f);
    if (o.autoName) {
      ImGui::InputText("Folder", &o.folder);
      UiMap::item("shotFolder");
    } else {
      ImGui::InputText("File", &o.path);
      UiMap::item("shotFile");
    }
    ImGui::TextDisabled("The PNG carries the settings: lightlab-render --settings FILE.png");
    if (ImGui::Button("Take (F12)", ImVec2(120.0f, 0.0f))) take = true;
    ImGui::SameLine();
    if (ImGui::Button("Close", ImVec2(80.0f, 0.0f))) *open = false;
  }
  ImGui::End();
  return take;
}

RestoreChoice restoreDialog(const std::string& what, const std::string& when) {
  constexpr const char* kTitle = "Restore unsaved work?";
  if (!ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.4f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  RestoreChoice choice = RestoreChoice::Pending;
  if (ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The last editor session did not end normally.");
    ImGui::Text("Its light setup was saved %s:", when.c_str());
    ImGui::Indent();
    ImGui::TextUnformatted(what.c_str());
    ImGui::Unindent();
    ImGui::TextDisabled("Restore applies it as an edit (Ctrl+Z takes it back). Discard forgets it.");
    if (ImGui::Button("Restore", ImVec2(120.0f, 0.0f))) choice = RestoreChoice::Restore;
    UiMap::item("restore");
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(120.0f, 0.0f))) choice = RestoreChoice::Discard;
    UiMap::item("discard");
    if (choice != RestoreChoice::Pending) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  UiMap::value("restoreOffer", choice == RestoreChoice::Pending ? what : "");
  return choice;
}

}  // namespace lightlab
