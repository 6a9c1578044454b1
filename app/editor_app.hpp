#pragma once
// The editor: the composition root. It owns the document and the panes and lays out a frame over an
// EditorWindow: input, the menu bar, the sidebar, the panes' windows and overlays, the viewport.
#include <chrono>
#include <memory>
#include <string>

#include "accuracy_pane.hpp"
#include "commands.hpp"
#include "dialogs.hpp"
#include "document.hpp"
#include "editor_context.hpp"
#include "lessons_pane.hpp"
#include "panels.hpp"
#include "split_pane.hpp"
#include "viewport_input.hpp"
#include "viewport_pane.hpp"

namespace lightlab {

class EditorWindow;

/// What the command line asks of the editor.
struct EditorOptions {
  std::string model = "builtin:pyramid";  ///< .gltf/.glb path or builtin:NAME
  std::string settingsFile;               ///< light setup to start with (also Ctrl+S's target)
  int width = 1280;                       ///< window size
  int height = 800;
  std::string screenshotDir = ".";  ///< where F12 writes <model>_NNN.png
};

/// The window's UI scale: the monitor's content scale times the user's factor (Ctrl+= / Ctrl+-).
struct UiScaleState {
  float user = 1.0f;             ///< kept in ui.json
  float content = 0.0f;          ///< the monitor's, as last applied (0: not yet)
  float applied = 1.0f;          ///< the two together
  bool sidebarRescaled = false;  ///< the sidebar takes its width for the new scale next frame
  std::string path;
};

/// The path dialogs, one open at a time.
struct FileDialogs {
  PathDialog open, load, save, exportModel;
  void closeAll() {
    open.close();
    load.close();
    save.close();
    exportModel.close();
  }
};

/// The editor's frame; the window (and its GL context) must outlive it.
class Editor : public CommandHost {
 public:
  /// Opens the model and the setup the options name (the built-in pyramid if the model fails).
  Editor(const EditorOptions& options, EditorWindow& window);
  ~Editor() override;

  /// Handles the queued input, lays the panels out and draws the viewport, before ImGui's draw data.
  void frame();
  /// After the frame is on screen: slow work that waits for it ("measuring...") and the undo step.
  void afterPresent();
  /// Reports a failure that escaped a frame; the editor keeps running.
  void showError(const std::string& text) { m_ctx.say(text, true); }
  bool quitRequested() const { return m_quit; }

 private:
  // The frame's parts (editor_app.cpp).
  void processInput();
  void buildUi();
  void menuBar();
  void sidebar();
  void messageOverlay();
  void layoutViewport();
  void onNewScene();
  // Files, the load's progress and the restore offer (editor_actions.cpp).
  void handleDrops();
  void dialogs();
  void loadProgressWindow();
  void restoreDialogFrame();
  // The UI scale (editor_view.cpp).
  void updateUiScale();

  // CommandHost: what the command table asks of the editor.
  void undo() override { m_doc.undo(m_lightUi.followCamera); }
  void redo() override { m_doc.redo(m_lightUi.followCamera); }
  bool canUndo() const override { return m_doc.canUndo(); }
  bool canRedo() const override { return m_doc.canRedo(); }
  void openModelDialog() override;
  void openModel(const std::string& source) override { openSource(source); }
  std::vector<std::string> recentFiles() const override { return m_doc.recentFiles(); }
  void saveSetup() override;
  void saveSetupAs() override;
  void loadSetupDialog() override;
  void exportDialog() override;
  void screenshot() override { m_shotRequested = true; }
  void frameModel() override { m_doc.frameScene(); }
  void resetCamera() override { m_doc.viewFrom(0.0f, 0.0f); }
  void viewFrom(float yawDeg, float pitchDeg) override { m_doc.viewFrom(yawDeg, pitchDeg); }
  void stepUiScale(int step) override;
  void closeDialogs() override { m_dialogs.closeAll(); }
  void quit() override { m_quit = true; }

  bool openSource(const std::string& source);

  EditorOptions m_options;
  EditorWindow& m_window;
  MessageLine m_message;
  EditorLayout m_layout;
  ViewportInput m_input;
  Document m_doc;
  EditorContext m_ctx;
  ViewportPane m_viewport;
  SplitPane m_split;
  AccuracyPane m_accuracy;
  LessonsPane m_lessons;

  LightPanelState m_lightUi;
  std::uint64_t m_settingsEpoch = 0;    ///< the document's, when the light panel last took its angles
  std::uint64_t m_sceneGeneration = 0;  ///< the document's, when the title last changed
  EditorWindows m_windows;
  FileDialogs m_dialogs;
  UiScaleState m_scale;
  bool m_shotRequested = false;
  bool m_quit = false;
  std::chrono::steady_clock::time_point m_frameStart;
  double m_frameMs = 0.0;
};

}  // namespace lightlab
