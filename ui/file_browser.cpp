#include "file_browser.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <system_error>
#include <utility>

#include "ui_map.hpp"

namespace lightlab {

namespace fs = std::filesystem;

namespace {

bool isBuiltin(const std::string& path) {
  return path.rfind("builtin:", 0) == 0;
}

}  // namespace

void FileBrowser::reset(const std::string& path, BrowseOptions options) {
  m_options = std::move(options);
  m_allFiles = false;
  m_selected.clear();
  if (isBuiltin(path)) {
    m_path = path;
    go(fs::current_path());
    m_path = path;
    return;
  }
  const fs::path full = absoluteFolder(path);
  std::error_code ec;
  const bool folder = path.empty() || fs::is_directory(full, ec);
  m_path = folder && !m_options.pickFolder ? (full / "").string() : full.string();
  go(folder ? full : full.parent_path());
}

void FileBrowser::relist(const fs::path& folder) {
  const FileFilter all{"All files", {}};
  m_listing = listFolder(folder, m_allFiles ? all : m_options.filter);
}

void FileBrowser::go(const fs::path& folder) {
  relist(folder);
  m_selected.clear();
  if (m_options.pickFolder) {
    m_path = m_listing.folder.string();
  } else if (m_options.saving && !isBuiltin(m_path) && !fs::path(m_path).filename().empty()) {
    m_path = (m_listing.folder / fs::path(m_path).filename()).string();
  } else {
    m_path = (m_listing.folder / "").string();
  }
}

void FileBrowser::choose(const std::string& path) {
  m_path = path;
  if (isBuiltin(path)) return;
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    go(p);
  } else if (absoluteFolder(p.parent_path()) != m_listing.folder) {
    go(p.parent_path());
    m_path = path;
  }
}

void FileBrowser::topRow(const std::vector<std::string>* recent) {
  if (ImGui::Button("Up")) go(parentFolder(m_listing.folder));
  UiMap::item("browser:up");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The parent folder");
  ImGui::SameLine();
  if (ImGui::Button("Home")) go(homeFolder());
  UiMap::item("browser:home");
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) relist();
  ImGui::SameLine();
  std::vector<const std::string*> shown;
  if (recent) {
    for (const std::string& r : *recent)
      if ((m_options.builtins && isBuiltin(r)) || (!isBuiltin(r) && matchesFilter(r, m_options.filter)))
        shown.push_back(&r);
  }
  ImGui::BeginDisabled(shown.empty());
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##recent", shown.empty() ? "no recent files" : "Recent files",
                        ImGuiComboFlags_HeightLarge)) {
    for (const std::string* r : shown)
      if (ImGui::Selectable(r->c_str(), *r == m_path)) choose(*r);
    ImGui::EndCombo();
  }
  UiMap::item("browser:recent");
  ImGui::EndDisabled();
  // The folder in full, wrapped rather than cut: where the file lands is never a guess.
  ImGui::TextDisabled("Folder");
  ImGui::SameLine();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(m_listing.folder.string().c_str());
  ImGui::PopTextWrapPos();
  UiMap::value("browserFolder", m_listing.folder.string());
}

bool FileBrowser::entries(float height) {
  bool confirmed = false;
  if (!m_listing.error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.4f, 1.0f), "%s", m_listing.error.c_str());
    ImGui::PopTextWrapPos();
  }
  UiMap::value("browserError", m_listing.error);
  if (!ImGui::BeginChild("##entries", ImVec2(0.0f, std::max(height, ImGui::GetFrameHeight() * 3.0f)), true)) {
    ImGui::EndChild();
    return false;
  }
  fs::path enter;
  for (const FolderEntry& e : m_listing.entries) {
    const std::string label = (e.folder ? "[dir]  " : "       ") + e.name + (e.folder ? "/" : "");
    if (ImGui::Selectable(label.c_str(), e.name == m_selected, ImGuiSelectableFlags_AllowDoubleClick)) {
      m_selected = e.name;
      const bool twice = ImGui::IsMouseDoubleClicked(0);
      if (e.folder) {
        if (twice) enter = m_listing.folder / e.name;
        if (m_options.pickFolder) m_path = (m_listing.folder / e.name).string();
      } else if (!m_options.pickFolder) {
        m_path = (m_listing.folder / e.name).string();
        confirmed = twice;
      }
    }
    UiMap::item(("entry:" + e.name).c_str());
  }
  if (m_listing.entries.empty() && m_listing.error.empty()) ImGui::TextDisabled("(no matching files)");
  ImGui::EndChild();
  if (!enter.empty()) go(enter);
  return confirmed;
}

bool FileBrowser::draw(const std::vector<std::string>* recent, float height, bool focusField) {
  bool confirmed = false;
  topRow(recent);
  const float below = ImGui::GetFrameHeightWithSpacing() * 2.0f;
  confirmed |= entries(height - below - ImGui::GetFrameHeightWithSpacing() * 2.5f);
  // The filter, and the field: the full path, typed or picked.
  if (!m_options.filter.extensions.empty()) {
    bool only = !m_allFiles;
    if (ImGui::Checkbox(("Only " + m_options.filter.label).c_str(), &only)) {
      m_allFiles = !only;
      relist();
    }
    UiMap::item("browser:filter");
  }
  if (focusField) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::InputText("##path", &m_path, ImGuiInputTextFlags_EnterReturnsTrue)) {
    const TypedPath t = resolveTypedPath(m_path, m_listing.folder);
    if (isBuiltin(m_path)) {
      confirmed = true;
    } else if (t.isFolder && !m_options.pickFolder) {
      go(t.path);  // Enter on a folder goes there; a file (even a missing one) is the answer
    } else if (!m_path.empty()) {
      if (fs::path(m_path).is_relative()) m_path = t.path.string();  // an absolute path goes as typed
      confirmed = true;
    }
  }
  UiMap::item("path");
  return confirmed;
}

}  // namespace lightlab
