// The editor's file actions as the user reaches them: the dialogs, dropped files, the load's progress
// with Cancel, and the offer to restore a crashed session's setup. The document does the work.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "editor_app.hpp"
#include "editor_window.hpp"
#include "ui_map.hpp"

namespace lightlab {

namespace fs = std::filesystem;

namespace {

bool isModelPath(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext != ".json" && ext != ".png";
}

}  // namespace

void Editor::handleDrops() {
  bool modelDropped = false;  // one model a drop; setups all apply, in order
  for (const std::string& path : m_window.takeDrops()) {
    if (isModelPath(path)) {
      if (!modelDropped) modelDropped = openSource(path) || true;
    } else {
      m_doc.loadSetup(path, Document::SetupUse::Drop);
    }
  }
}

// One path dialog at a time: the one asked for takes the keyboard.
void Editor::openModelDialog() {
  closeDialogs();
  m_dialogs.open.open("Open model", "Open", m_doc.scene() ? m_doc.scene()->source : "", modelBrowse());
}

void Editor::loadSetupDialog() {
  closeDialogs();
  m_dialogs.load.open("Load light setup", "Load", m_doc.setupPath(), setupBrowse(false));
}

void Editor::saveSetup() {
  if (m_doc.setupPath().empty()) {
    closeDialogs();
    m_dialogs.save.open("Save light setup", "Save", "light.json", setupBrowse(true));
  } else {
    m_doc.saveSetup(m_doc.setupPath());
  }
}

void Editor::saveSetupAs() {
  closeDialogs();
  const std::string& path = m_doc.setupPath();
  m_dialogs.save.open("Save light setup", "Save", path.empty() ? "light.json" : path, setupBrowse(true));
}

void Editor::exportDialog() {
  closeDialogs();
  m_dialogs.exportModel.open("Export glTF", "Export",
                             modelStem(m_doc.scene() ? m_doc.scene()->source : "") + "_lit.glb",
                             exportBrowse());
}

void Editor::dialogs() {
  const std::vector<std::string>& recent = m_doc.recentFiles();
  std::string path;
  if (m_dialogs.open.draw(&recent, path)) openSource(path);
  if (m_dialogs.load.draw(&recent, path)) m_doc.loadSetup(path, Document::SetupUse::Dialog);
  if (m_dialogs.save.draw(&recent, path)) m_doc.saveSetup(path);
  if (m_dialogs.exportModel.draw(&recent, path)) m_doc.exportModel(path);
  if (screenshotDialog(&m_windows.screenshotOptions, m_viewport.shotOptions(), m_viewport.maxShotSize(),
                       int(m_layout.viewportW), int(m_layout.viewportH)))
    m_shotRequested = true;
}

// While a load runs: its stage and progress over the viewport, and Cancel. The scene stays editable.
void Editor::loadProgressWindow() {
  const BackgroundLoad* load = m_doc.loading();
  if (!load) return;
  const float width = std::min(420.0f, std::max(200.0f, m_layout.viewportW - 40.0f));
  ImGui::SetNextWindowPos(ImVec2(m_layout.viewportW * 0.5f, m_layout.menuHeight + 16.0f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.9f);
  ImGui::Begin("##loading", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  const std::string stage = load->stage();
  ImGui::TextUnformatted(("Loading " + load->source()).c_str());
  // The seconds so far, so a stage that reports no fraction still shows the load is alive.
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s  %.0f%%  %.1f s", stage.c_str(), load->fraction() * 100.0f,
                m_doc.secondsSinceLoadStart());
  ImGui::ProgressBar(load->fraction(), ImVec2(width - 90.0f, 0.0f), overlay);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel##load");
  UiMap::item("loadCancel");
  UiMap::value("loading", load->source() + " | " + stage + " | " + std::to_string(load->fraction()));
  ImGui::End();
  m_window.requestFrameIn(0.25);  // the seconds tick on while the loader is quiet
  if (cancel) {
    LoadNews ended;
    ended.ended = true;
    m_viewport.onLoad(ended);  // the next renderer prepared for it goes too
    m_doc.cancelLoad();
  }
}

void Editor::restoreDialogFrame() {
  const RestoreOffer& offer = m_doc.restoreOffer();
  if (offer.what.empty()) return;
  const RestoreChoice choice = restoreDialog(offer.what, offer.when);
  if (choice == RestoreChoice::Pending) return;
  m_doc.answerRestore(choice == RestoreChoice::Restore, m_lightUi.followCamera);
}

}  // namespace lightlab
