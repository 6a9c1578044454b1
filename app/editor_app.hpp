#pragma once
// The editor: what a frame does (input, panels, viewport) over an EditorWindow, and its file actions.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "accuracy_panel.hpp"
#include "background_load.hpp"
#include "camera.hpp"
#include "commands.hpp"
#include "dialogs.hpp"
#include "edit_state.hpp"
#include "editor_files.hpp"
#include "frame_stats.hpp"
#include "light_sweep.hpp"
#include "offscreen.hpp"
#include "orbit_camera.hpp"
#include "panels.hpp"
#include "probe.hpp"
#include "probe_locator.hpp"
#include "probe_pins.hpp"
#include "renderer.hpp"
#include "session_recovery.hpp"
#include "split_renderer.hpp"
#include "split_view.hpp"
#include "viewport_input.hpp"
#include "viewport_view.hpp"

namespace lightlab {

class EditorWindow;
class AccuracyWorker;
class ErrorMapView;

/// What the command line asks of the editor.
struct EditorOptions {
  std::string model = "builtin:pyramid";  ///< .gltf/.glb path or builtin:NAME
  std::string settingsFile;               ///< light setup to start with (also Ctrl+S's target)
  int width = 1280;                       ///< window size
  int height = 800;
  std::string screenshotDir = ".";  ///< where F12 writes <model>_NNN.png
};

/// The editor's state and its frame; the window (and its GL context) must outlive it.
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
  void showError(const std::string& text) { setMessage(text, true); }
  bool quitRequested() const { return m_quit; }

 private:
  // The frame's parts (editor_app.cpp).
  void handleDrops();
  void processInput();
  void buildUi();
  void menuBar();
  void sidebar();
  void viewportOverlay();
  void dialogs();
  void messageOverlay();
  // Says in the message line how many vertices fell back to +Z normals, when that count changes.
  void reportFallbackNormals(std::size_t count);
  // The Accuracy window and the measurement on its worker (editor_accuracy.cpp).
  void accuracyWindow();
  void runAccuracy();
  void pollAccuracy();
  void errorMapOverlay();
  void updateFollowCamera();
  // The view (editor_view.cpp). Applies the monitor's content scale times the user's factor when
  // either changed; pins the probe under a Shift+click (true: the click is taken); the probe window.
  void updateUiScale();
  bool pinClick(const InputEvent& event);
  ProbeSample probeAt(const SurfaceHit& hit);
  void updatePins();
  void probeWindowFrame();
  // Draws the pinned probes' marks and their legend into a screenshot taken with `settings`.
  void annotateShot(std::vector<std::uint8_t>& pixels, int width, int height, const Settings& settings);
  void updateProbe();
  void drawViewport();
  /// The surface under window point `mouse` from the viewport's last image, ray-cast on the CPU only
  /// where the image cannot tell (no cached targets, or the camera moved since it was drawn).
  SurfaceHit pickAt(glm::vec2 mouse, bool needTriangle);

  // CommandHost: what the command table asks of the editor.
  void undo() override;
  void redo() override;
  bool canUndo() const override { return m_edits.canUndo(); }
  bool canRedo() const override { return m_edits.canRedo(); }
  void openModelDialog() override;
  void openModel(const std::string& source) override { loadModel(source); }
  std::vector<std::string> recentFiles() const override { return m_recent.items(); }
  void saveSetup() override;
  void saveSetupAs() override;
  void loadSetupDialog() override;
  void exportDialog() override;
  void screenshot() override { m_shotRequested = true; }
  void frameModel() override { frameScene(); }
  void resetCamera() override;
  void viewFrom(float yawDeg, float pitchDeg) override;
  void stepUiScale(int step) override;
  void closeDialogs() override;
  void quit() override { m_quit = true; }

  // File actions (editor_actions.cpp); failures become a message and leave the editor as it was.
  /// Starts loading `source` on a worker thread (cancelling a load in flight); the current scene stays
  /// until the new one is ready. False if it failed at once.
  bool loadModel(const std::string& source);
  /// Loads on this thread (the built-in fallback at startup).
  bool loadModelNow(const std::string& source);
  /// The worker's news: progress, or the scene to upload and show, or why it failed.
  void pollLoad();
  void cancelLoad();
  void prepareNextRenderer();
  /// The renderers' counters since the editor started (replaced renderers included).
  RenderCounters renderCounters() const;
  void loadProgressWindow();
  /// Shows a loaded scene: hands it to the renderer (which uploads at the next draw), frames it.
  void adoptScene(std::unique_ptr<Scene> scene, const std::string& source, PreparedStreams streams = {});
  bool loadSettings(const std::string& path);
  bool saveSettings(const std::string& path);
  void exportModel(const std::string& path);
  void takeScreenshot();
  void addRecent(const std::string& path);
  // Crash recovery (editor_actions.cpp): the setup autosaved after each finished edit, and the offer
  // to restore what a session that died left behind.
  void commitEdit();
  void autosave();
  void offerRestore();
  void restoreDialogFrame();

  // Lessons (editor_lessons.cpp): presets, the split view with its legend, the light sweep.
  void applyPreset(int index);
  void lessonsPanel();
  void lessonOverlay();
  void advanceSweep();
  void exportSweep();
  bool splitTakesEvent(const InputEvent& e);
  /// Draws the split view instead of the single picture; false when it is off.
  bool drawSplitViewport(const Settings& s, glm::ivec2 size);
  std::vector<std::uint8_t> splitScreenshot(const Settings& s);

  void frameScene();
  void setMessage(const std::string& text, bool error);
  /// The viewport is the window less the panel and the menu bar.
  void layoutViewport();
  ViewportRect viewportRect() const { return {{0.0f, m_menuHeight}, {m_viewportW, m_viewportH}}; }
  CameraMatrices camera() const;
  /// The viewport's size in framebuffer pixels (more than window pixels on a HiDPI screen).
  glm::ivec2 viewportPixels() const;
  ShadedMeshSource shadedSource();

  EditorOptions m_options;
  EditorWindow& m_window;
  std::string m_recentPath;
  std::unique_ptr<SessionRecovery> m_recovery;
  std::string m_restoreWhat, m_restoreWhen;  ///< the restore offer while it is shown
  std::string m_autosaveError;               ///< the last autosave failure, reported once

  std::unique_ptr<Scene> m_scene;
  std::unique_ptr<Renderer> m_renderer;
  /// The loading scene's renderer, its shaders built while the file loads; replaces m_renderer with it.
  std::unique_ptr<Renderer> m_nextRenderer;
  RenderCounters m_retiredCounters;  ///< what replaced renderers counted, so the stats line keeps adding
  Settings m_settings;
  OrbitCamera m_orbit;
  EditSession m_edits;
  LightPanelState m_lightUi;
  ViewportInput m_input;

  float m_menuHeight = 19.0f, m_panelWidth = 360.0f;
  float m_viewportW = 1.0f, m_viewportH = 1.0f;  ///< window units

  float m_userUiScale = 1.0f;      ///< Ctrl+= / Ctrl+-, kept in ui.json
  float m_contentScale = 0.0f;     ///< the monitor's, as last applied (0: not yet)
  float m_uiScale = 1.0f;          ///< the two together
  bool m_sidebarRescaled = false;  ///< the sidebar takes its width for the new scale next frame
  std::string m_uiScalePath;

  EditorWindows m_windows;
  bool m_quit = false;
  PathDialog m_openDialog, m_loadDialog, m_saveDialog, m_exportDialog;
  ScreenshotOptions m_shot;
  bool m_shotRequested = false;
  RecentFiles m_recent;
  std::string m_settingsPath;
  std::string m_message;
  bool m_messageError = false;
  std::chrono::steady_clock::time_point m_messageShown;  ///< it dismisses itself messageLifetime() later

  SurfaceHit m_hit;
  ProbeSample m_probe;
  ProbePins m_pins;
  glm::vec2 m_probeMouse{-1.0f};
  CameraSettings m_probeCamera;
  NormalSettings m_probeNormals;
  const Scene* m_probeScene = nullptr;
  ProbeLocator m_locator;  ///< the probed triangle from the image's point, not a cast over every triangle

  // Accuracy & cost: measured on request on a worker thread with a GL context of its own.
  AccuracyPanelState m_accuracy;
  std::unique_ptr<AccuracyWorker> m_accuracyWorker;
  std::chrono::steady_clock::time_point m_accuracyStart;
  Settings m_accuracySettings, m_measuringSettings;  ///< what the report / the running measurement used
  const Scene* m_accuracyScene = nullptr;
  const Scene* m_measuringScene = nullptr;
  std::string m_accuracySource;
  std::unique_ptr<ErrorMapView> m_errorMap;  ///< while the error map view is on

  SplitState m_split;
  std::unique_ptr<SplitRenderer> m_splitRenderer;  ///< only while the split view shows
  SweepPlayer m_sweep;
  std::chrono::steady_clock::time_point m_sweepLast;
  int m_preset = -1;  ///< the lesson last loaded, whose explanation the panel shows

  ViewportView m_view;
  int m_maxSamples = 0;
  std::string m_msaaReported;  ///< the MSAA failure last said, so it is said once
  EditorFrameCounters m_counters;
  bool m_sceneDrawn = false;  ///< this frame drew the scene (else it was UI-only)

  // The load in flight, and cancelled ones still finishing.
  std::unique_ptr<BackgroundLoad> m_load;
  LoadReaper m_reaper;
  bool m_keepCameraOnLoad = false;  ///< the start-up setup names a camera: do not frame over it
  bool m_keepLightOnLoad = false;  ///< the start-up setup gave the light: the first load keeps it
  std::chrono::steady_clock::time_point m_loadStart;
  bool m_timeFirstPicture = false;  ///< report the time to the first picture after the next scene draw
  double m_loadSeconds = 0.0;
  double m_firstPictureMs = -1.0;  ///< of the last load, for the GUI tests

  std::chrono::steady_clock::time_point m_frameStart;
  double m_frameMs = 0.0, m_normalsMs = 0.0;
  std::size_t m_fallbackNormals = 0;  // last reported by reportFallbackNormals
  int m_maxShotSize = 4096;
  std::string m_glRenderer;
};

}  // namespace lightlab
