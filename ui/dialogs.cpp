#include "dialogs.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <utility>

#include "ui_map.hpp"

namespace lightlab {

void PathDialog::open(std::string title, std::string confirm, std::string path, BrowseOptions options) {
  m_title = std::move(title);
  m_confirm = std::move(confirm);
  m_browser.reset(path, std::move(options));
  m_open = true;
  m_focus = true;
}

BrowseOptions modelBrowse() {
  BrowseOptions o;
  o.filter = {"glTF files (.gltf, .glb)", {".gltf", ".glb"}};
  o.builtins = true;
  return o;
}

BrowseOptions setupBrowse(bool saving) {
  BrowseOptions o;
  o.filter = saving ? FileFilter{"light setups (.json)", {".json"}}
                    : FileFilter{"light setups (.json, .png)", {".json", ".png"}};
  o.saving = saving;
  return o;
}

BrowseOptions exportBrowse() {
  BrowseOptions o;
  o.filter = {"glTF files (.gltf, .glb)", {".gltf", ".glb"}};
  o.saving = true;
  return o;
}

bool PathDialog::draw(const std::vector<std::string>* recent, std::string& path) {
  if (!m_open) return false;
  bool confirmed = false;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  // Sized in lines of the current font, so it scales with the UI, and never larger than the window.
  const float em = ImGui::GetFontSize();
  const ImVec2 size(std::min(46.0f * em, vp->WorkSize.x - 2.0f * em),
                    std::min(30.0f * em, vp->WorkSize.y - 2.0f * em));
  ImGui::SetNextWindowPos(
      ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
      ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(size, ImGuiCond_Appearing);
  // The title may change (Save / Save as); the ID stays, and differs between the dialogs so two open
  // at once are two windows, not one with two "##path" fields fighting over one ID.
  const std::string id = m_title + "###pathdialog-" + m_confirm;
  if (ImGui::Begin(id.c_str(), &m_open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    const float footer = ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().WindowPadding.y;
    confirmed = m_browser.draw(recent, ImGui::GetContentRegionAvail().y - footer, m_focus);
    m_focus = false;
    UiMap::value("pathDialog", m_title);
    if (ImGui::Button(m_confirm.c_str(), ImVec2(7.0f * em, 0.0f))) confirmed = true;
    UiMap::item("browser:confirm");
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(7.0f * em, 0.0f)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      m_open = false;
  }
  ImGui::End();
  if (confirmed && !m_browser.path().empty()) {
    path = m_browser.path();
    m_open = false;
    return true;
  }
  return false;
}

namespace {

// The screenshot window's own browser for its folder or file (there is one screenshot window).
PathDialog& shotBrowser() {
  static PathDialog dialog;
  return dialog;
}

}  // namespace

bool screenshotDialog(bool* open, ScreenshotOptions& o, int maxSize, int viewportWidth, int viewportHeight) {
  std::string picked;
  if (shotBrowser().draw(nullptr, picked)) (o.autoName ? o.folder : o.path) = picked;
  if (!*open) return false;
  bool take = false;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float em = ImGui::GetFontSize();
  // Never taller than the window: the options scroll, the buttons under them stay in view.
  ImGui::SetNextWindowSize(ImVec2(std::min(30.0f * em, vp->WorkSize.x - 2.0f * em),
                                  std::min(19.0f * em, vp->WorkSize.y - 2.0f * em)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(
      ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.4f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
      ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::Begin("Screenshot", open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    const float footer = ImGui::GetFrameHeightWithSpacing();
    ImGui::BeginChild("##shotOptions", ImVec2(0.0f, -footer));
    ImGui::Checkbox("Viewport size", &o.viewportSize);
    if (o.viewportSize) {
      ImGui::SameLine();
      ImGui::TextDisabled("(%d x %d)", viewportWidth, viewportHeight);
    } else {
      int wh[2] = {o.width, o.height};
      ImGui::SetNextItemWidth(12.0f * em);
      if (ImGui::InputInt2("Size", wh)) {
        o.width = std::clamp(wh[0], 1, std::max(1, maxSize));
        o.height = std::clamp(wh[1], 1, std::max(1, maxSize));
      }
      UiMap::item("shotSize");
      ImGui::SameLine();
      ImGui::TextDisabled("max %d", maxSize);
    }
    ImGui::SetNextItemWidth(12.0f * em);
    ImGui::Combo("Normal arrows", &o.arrows, "as in the viewport\0without\0with\0");
    UiMap::item("Normal arrows");
    ImGui::Checkbox("Transparent background", &o.transparent);
    ImGui::Checkbox("Annotated: pinned probes and a legend", &o.annotated);
    UiMap::item("shotAnnotated");
    ImGui::Checkbox("Name after the model (<model>_NNN.png)", &o.autoName);
    const float browseW = ImGui::CalcTextSize("Browse...").x + 2.0f * ImGui::GetStyle().FramePadding.x;
    ImGui::SetNextItemWidth(-(browseW + ImGui::GetStyle().ItemSpacing.x + ImGui::CalcTextSize("Folder").x +
                              2.0f * ImGui::GetStyle().ItemInnerSpacing.x));
    if (o.autoName) {
      ImGui::InputText("Folder", &o.folder);
      UiMap::item("shotFolder");
    } else {
      ImGui::InputText("File", &o.path);
      UiMap::item("shotFile");
    }
    ImGui::SameLine();
    if (ImGui::Button("Browse...")) {
      BrowseOptions b;
      b.pickFolder = o.autoName;
      b.saving = !o.autoName;
      b.filter = {"PNG (.png)", {".png"}};
      shotBrowser().open(o.autoName ? "Screenshot folder" : "Screenshot file",
                         o.autoName ? "Use folder" : "Save", o.autoName ? o.folder : o.path, b);
    }
    UiMap::item("shotBrowse");
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("The PNG carries the settings: lightlab-render --settings FILE.png");
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
    if (ImGui::Button("Take (F12)", ImVec2(8.0f * em, 0.0f))) take = true;
    UiMap::item("shotTake");
    ImGui::SameLine();
    if (ImGui::Button("Close", ImVec2(6.0f * em, 0.0f))) *open = false;
  }
  ImGui::End();
  return take;
}

double messageLifetime(bool error, std::size_t length) {
  if (error) return 20.0;
  return std::min(12.0, 4.0 + double(length) / 25.0);  // about 25 characters a second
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
