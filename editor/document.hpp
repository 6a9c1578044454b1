#pragma once
// The editor's document: the scene (shared, immutable, numbered by its load), the settings with their one
// camera, undo, the autosave with its crash recovery, the background load and the file actions. No GL and
// no window: news goes out through a DocumentHost.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "background_load.hpp"
#include "edit_state.hpp"
#include "editor_files.hpp"
#include "orbit_camera.hpp"
#include "session_recovery.hpp"
#include "settings.hpp"

namespace lightlab {

/// Where the document's news goes. Both may be empty (the tests').
struct DocumentHost {
  std::function<void(const std::string& text, bool error)> message;  ///< a line for the user
  std::function<void()> wake;  ///< from any thread: a load has news, look soon
};

/// What a poll of the load brought: a scene adopted (with the first draw's streams), the shaders the
/// file will need (once, while it still loads), or nothing.
struct LoadNews {
  bool adopted = false;
  PreparedStreams streams;
  bool hasNeeds = false;
  std::vector<ShadingNeeds> needs;
  bool ended = false;  ///< the load ended without a scene (failed or cancelled): drop what was prepared
};

/// A crashed session's setup, offered for restore while `what` is not empty.
struct RestoreOffer {
  std::string what, when;
};

class Document {
 public:
  /// `configDir` holds the recent files and the autosave; "" for neither (the tests').
  Document(DocumentHost host, const std::filesystem::path& configDir);
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // ---- the scene ----
  const Scene* scene() const { return m_scene.get(); }
  /// The scene to keep alive past a later load (a measurement on another thread).
  const std::shared_ptr<const Scene>& sharedScene() const { return m_scene; }
  /// A new number for each adopted scene (0 before the first): what caches of the scene are keyed on,
  /// never its address, which a later scene may reuse.
  std::uint64_t generation() const { return m_generation; }
  Bounds bounds() const { return m_scene ? m_scene->bounds : Bounds{}; }

  // ---- the settings and the camera ----
  /// What the panels and keys edit. Its camera is not kept: the orbit camera() is the only one.
  Settings& settings() { return m_settings; }
  const Settings& settings() const { return m_settings; }
  OrbitCamera& camera() { return m_orbit; }
  const OrbitCamera& camera() const { return m_orbit; }
  /// The settings with the orbit camera in them: what a setup file, an export or a shot records.
  Settings current() const;
  /// current() on an opaque background: what the viewport and the panes draw.
  Settings toDraw() const;
  /// Counts the times the settings were replaced whole (a setup, a restore, a lesson), so views derived
  /// from them (the light panel's angles) know to start again.
  std::uint64_t settingsEpoch() const { return m_settingsEpoch; }
  /// Replaces the settings (a lesson's): the camera keeps its place and takes the field of view.
  void replaceSettings(const Settings& settings);
  /// The viewport's width over height, for framing.
  void setAspect(float aspect) { m_aspect = aspect; }
  void frameScene();
  void viewFrom(float yawDeg, float pitchDeg);

  // ---- undo ----
  /// `following` is the light panel's "follows the camera", which undo records with the settings.
  void resetHistory(bool following) { m_edits.reset(m_settings, following); }
  void commitEdit(bool following);
  /// At the frame's end: one undo step per finished edit (nothing while `editing`).
  void endFrame(bool following, bool editing);
  void undo(bool& following);
  void redo(bool& following);
  bool canUndo() const { return m_edits.canUndo(); }
  bool canRedo() const { return m_edits.canRedo(); }
  /// While following, the light's world direction from the view (EditSession::followCamera).
  void followCamera(bool following, const glm::mat3& viewRotation);

  // ---- loading ----
  /// Starts loading `source` on a worker (cancelling a load in flight); the scene stays until the new
  /// one is ready. False if it failed at once.
  bool open(const std::string& source);
  /// Loads on this thread (the built-in fallback, the lessons' small models).
  bool openNow(const std::string& source);
  void cancelLoad();
  /// Once a frame: the load's news. A failed load at start-up falls back to the built-in pyramid.
  LoadNews poll();
  const BackgroundLoad* loading() const { return m_load.get(); }
  double secondsSinceLoadStart() const;
  double loadSeconds() const { return m_loadSeconds; }

  // ---- files ----
  /// How a setup arrives: from the dialog it becomes Ctrl+S's target; dropped it only applies; at
  /// start-up it is the target and the first scene keeps its light (and its camera, if it names one).
  enum class SetupUse { Dialog, Drop, Startup };
  bool loadSetup(const std::string& path, SetupUse use);
  bool saveSetup(const std::string& path);
  void exportModel(const std::string& path);
  /// The setup file last loaded or saved ("" for none): Ctrl+S's target.
  const std::string& setupPath() const { return m_setupPath; }
  const std::vector<std::string>& recentFiles() const { return m_recent.items(); }

  // ---- crash recovery ----
  /// Looks for a crashed session's autosave; its offer shows while restoreOffer().what is set.
  void offerRestore();
  const RestoreOffer& restoreOffer() const { return m_restore; }
  /// The user's answer to the offer (the offer is gone either way).
  void answerRestore(bool restore, bool following);
  void autosave();

 private:
  void say(const std::string& text, bool error) const;
  void adopt(std::unique_ptr<Scene> scene, const std::string& source);
  void addRecent(const std::string& path);

  DocumentHost m_host;
  std::shared_ptr<const Scene> m_scene;
  std::uint64_t m_generation = 0;
  Settings m_settings;
  OrbitCamera m_orbit;
  float m_aspect = 1.0f;
  std::uint64_t m_settingsEpoch = 0;
  EditSession m_edits;

  std::unique_ptr<BackgroundLoad> m_load;
  LoadReaper m_reaper;
  std::chrono::steady_clock::time_point m_loadStart;
  double m_loadSeconds = 0.0;
  bool m_keepCamera = false, m_keepLight = false;

  std::string m_setupPath;
  std::filesystem::path m_recentPath;
  RecentFiles m_recent;
  std::unique_ptr<SessionRecovery> m_recovery;
  std::filesystem::path m_configDir;
  RestoreOffer m_restore;
  std::string m_autosaveError;  ///< the last autosave failure, said once
};

}  // namespace lightlab
