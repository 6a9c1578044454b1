#include "document.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iostream>

#include "atomic_file.hpp"
#include "default_light.hpp"
#include "gltf_export.hpp"
#include "gltf_loader.hpp"
#include "timing.hpp"

namespace lightlab {

namespace fs = std::filesystem;

namespace {

// "on 2026-12-22 at 12:04:31 (3 min ago)".
std::string savedWhen(const fs::path& file) {
  std::error_code ec;
  const fs::file_time_type written = fs::last_write_time(file, ec);
  if (ec) return "at an unknown time";
  const auto sinceNow = fs::file_time_type::clock::now() - written;
  const std::time_t when = std::chrono::system_clock::to_time_t(
      std::chrono::system_clock::now() -
      std::chrono::duration_cast<std::chrono::system_clock::duration>(sinceNow));
  std::tm local{};
  localtime_r(&when, &local);
  char text[64];
  std::strftime(text, sizeof text, "on %Y-%m-%d at %H:%M:%S", &local);
  const long minutes = long(std::chrono::duration_cast<std::chrono::minutes>(sinceNow).count());
  return std::string(text) + " (" + (minutes < 1 ? "less than a minute" : std::to_string(minutes) + " min") +
         " ago)";
}

std::string describeSetup(const Settings& s) {
  char text[256];
  std::snprintf(text, sizeof text,
                "light travelling along (%.3f, %.3f, %.3f), ambient %.3f, diffuse %.3f\n"
                "normals %s, %s shading, view %s",
                s.light.direction.x, s.light.direction.y, s.light.direction.z, s.light.ambientIntensity,
                s.light.diffuseIntensity, toString(s.normals.mode), toString(s.shading), toString(s.view));
  return text;
}

}  // namespace

Document::Document(DocumentHost host, const fs::path& configDir)
    : m_host(std::move(host)), m_configDir(configDir) {
  if (!configDir.empty()) {
    // JSON since names may hold newlines; the plain-text list of older versions is read once.
    m_recentPath = configDir / "recent.json";
    m_recent.load(fs::exists(m_recentPath) ? m_recentPath : configDir / "recent.txt");
  }
}

Document::~Document() {
  if (!m_recentPath.empty()) m_recent.save(m_recentPath);
}

void Document::say(const std::string& text, bool error) const {
  if (m_host.message) m_host.message(text, error);
}

// ---- the settings and the camera ----------------------------------------------------------------

Settings Document::current() const {
  Settings s = m_settings;
  s.camera = m_orbit.toSettings();
  return s;
}

Settings Document::toDraw() const {
  Settings s = current();
  s.output.background.a = 1.0f;
  return s;
}

void Document::replaceSettings(const Settings& settings) {
  m_settings = settings;
  m_orbit.fovDeg = settings.camera.fovDeg;
  ++m_settingsEpoch;
}

void Document::frameScene() {
  if (m_scene) m_orbit.frame(m_scene->bounds, m_aspect);
}

void Document::viewFrom(float yawDeg, float pitchDeg) {
  m_orbit.yawDeg = yawDeg;
  m_orbit.pitchDeg = pitchDeg;
  frameScene();
}

// ---- undo -------------------------------------------------------------------------------------------

void Document::commitEdit(bool following) {
  if (m_edits.commit(m_settings, following)) autosave();
}

void Document::endFrame(bool following, bool editing) {
  if (m_edits.endFrame(m_settings, following, editing)) autosave();
}

void Document::undo(bool& following) {
  m_edits.undo(m_settings, following);
  autosave();
}

void Document::redo(bool& following) {
  m_edits.redo(m_settings, following);
  autosave();
}

void Document::followCamera(bool following, const glm::mat3& viewRotation) {
  m_edits.followCamera(following, viewRotation, m_settings.light.direction);
}

// ---- loading ----------------------------------------------------------------------------------------

bool Document::open(const std::string& source) {
  cancelLoad();  // opening another model while one loads replaces it
  LoadOptions options;
  options.budget = m_settings.load;
  m_loadStart = std::chrono::steady_clock::now();
  try {
    m_load = std::make_unique<BackgroundLoad>(source, options, m_settings, m_host.wake);
  } catch (const std::exception& e) {  // no thread to be had
    m_load.reset();
    say(e.what(), true);
    return false;
  }
  return true;
}

bool Document::openNow(const std::string& source) {
  try {
    LoadOptions options;
    options.budget = m_settings.load;
    m_loadStart = std::chrono::steady_clock::now();
    adopt(std::make_unique<Scene>(loadScene(source, options)), source);
    return true;
  } catch (const std::exception& e) {
    say(e.what(), true);
    return false;
  }
}

void Document::cancelLoad() {
  if (!m_load) return;
  const std::string source = m_load->source();
  m_load->cancel();
  m_reaper.add(std::move(m_load));
  say("Cancelled loading " + source + (m_scene ? " (the current scene is kept)" : ""), false);
  if (!m_scene) openNow("builtin:pyramid");
}

double Document::secondsSinceLoadStart() const {
  return secondsSince(m_loadStart);
}

LoadNews Document::poll() {
  LoadNews news;
  m_reaper.reap();
  if (!m_load) return news;
  switch (m_load->state()) {
    case BackgroundLoad::State::Running:
      news.hasNeeds = m_load->takeShadingNeeds(news.needs);
      return news;
    case BackgroundLoad::State::Done: {
      std::unique_ptr<BackgroundLoad> load = std::move(m_load);
      m_loadSeconds = load->seconds();
      try {
        adopt(load->takeScene(), load->source());
        news.streams = load->takeStreams();
        news.adopted = true;
      } catch (const std::exception& e) {
        say(e.what(), true);
        news.ended = true;
      }
      return news;
    }
    case BackgroundLoad::State::Failed: {
      std::unique_ptr<BackgroundLoad> load = std::move(m_load);
      news.ended = true;
      m_recent.remove(load->source());
      if (m_scene) {
        say(load->error() + " (the current scene is kept)", true);
      } else {
        // At start-up, with nothing to show yet: the built-in pyramid, and why.
        news.adopted = openNow("builtin:pyramid");
        news.ended = !news.adopted;
        say(load->error() + " (showing the built-in pyramid)", true);
      }
      return news;
    }
    case BackgroundLoad::State::Cancelled:
      m_reaper.add(std::move(m_load));
      news.ended = true;
      return news;
  }
  return news;
}

// A new scene: a new generation, framed unless the start-up setup gave the camera, lit by the light it
// starts with unless the setup gave that.
void Document::adopt(std::unique_ptr<Scene> scene, const std::string& source) {
  if (!scene) return;
  m_scene = std::shared_ptr<const Scene>(std::move(scene));
  ++m_generation;
  if (m_keepCamera) {
    m_keepCamera = false;
  } else {
    frameScene();
  }
  addRecent(source);
  std::string note = "Opened " + source + " (" + std::to_string(m_scene->triangleCount()) + " triangles)";
  if (m_keepLight) {
    m_keepLight = false;
  } else if (const std::string light = applyInitialLight(*m_scene, m_settings.light); !light.empty()) {
    note += "; " + light;
  }
  for (const std::string& w : m_scene->warnings) {
    std::cerr << "lightlab: warning: " << w << "\n";
    note += "\nwarning: " + w;
  }
  say(note, false);
}

void Document::addRecent(const std::string& path) {
  m_recent.add(path);
  if (!m_recentPath.empty()) m_recent.save(m_recentPath);
}

// ---- files ------------------------------------------------------------------------------------------

bool Document::loadSetup(const std::string& path, SetupUse use) {
  try {
    // What the file leaves out stays as it is; at start-up the camera is still to be framed, so a setup
    // without a camera leaves it automatic rather than pinning the default orbit.
    Settings base = current();
    if (use == SetupUse::Startup) base.camera = CameraSettings{};
    const Settings s = loadSettingsFile(path, base);  // validated by the reader
    m_settings = s;
    if (!s.camera.automatic) {
      m_orbit = OrbitCamera::fromSettings(s.camera);
    } else {
      m_orbit.fovDeg = s.camera.fovDeg;
      frameScene();
    }
    ++m_settingsEpoch;
    if (use != SetupUse::Drop) m_setupPath = path;
    if (use == SetupUse::Startup) {
      m_keepCamera = !s.camera.automatic;
      m_keepLight = true;  // the setup's light, not the one the model would start with
    }
    say("Loaded light setup " + path, false);
    return true;
  } catch (const std::exception& e) {
    say(e.what(), true);
    return false;
  }
}

bool Document::saveSetup(const std::string& path) {
  try {
    // Written beside and renamed, so a failed write never leaves half a setup behind.
    writeFileAtomically(path, settingsToJson(current()));
    m_setupPath = path;
    say("Saved light setup " + path, false);
    return true;
  } catch (const std::exception& e) {
    say(e.what(), true);
    return false;
  }
}

void Document::exportModel(const std::string& path) {
  if (!m_scene) return;
  try {
    exportGltf(path, *m_scene, current());
    say("Exported " + path + " (with the light as KHR_lights_punctual)", false);
  } catch (const std::exception& e) {
    say(e.what(), true);
  }
}

// ---- crash recovery -----------------------------------------------------------------------------------

void Document::autosave() {
  if (!m_recovery) return;
  try {
    m_recovery->autosave(settingsToJson(current()));
    m_autosaveError.clear();
  } catch (const std::exception& e) {
    // Said once, not after every edit; the editor carries on without a safety net.
    if (m_autosaveError != e.what()) say(std::string("autosave: ") + e.what(), true);
    m_autosaveError = e.what();
  }
}

void Document::offerRestore() {
  if (m_configDir.empty()) return;
  try {
    m_recovery = std::make_unique<SessionRecovery>(m_configDir);
  } catch (const std::exception& e) {
    say(std::string("crash recovery is off: ") + e.what(), true);
    return;
  }
  if (!m_recovery->recoverable()) return;
  try {
    const Settings s = settingsFromJson(*m_recovery->recoverable(), m_recovery->recoverablePath().string());
    m_restore = {describeSetup(s), savedWhen(m_recovery->recoverablePath())};
  } catch (const std::exception& e) {
    say(std::string("the previous session's autosave cannot be restored: ") + e.what(), true);
    m_recovery->discardRecoverable();
  }
}

void Document::answerRestore(bool restore, bool following) {
  m_restore = {};
  if (!m_recovery) return;
  if (restore && m_recovery->recoverable()) {
    try {
      const std::string source = m_recovery->recoverablePath().string();
      const Settings s = settingsFromJson(*m_recovery->recoverable(), source, current());
      m_settings = s;
      if (!s.camera.automatic) m_orbit = OrbitCamera::fromSettings(s.camera);
      ++m_settingsEpoch;
      commitEdit(following);  // one undo step: Ctrl+Z returns to what the editor started with
      say("Restored the previous session's light setup", false);
    } catch (const std::exception& e) {
      say(e.what(), true);
    }
  }
  m_recovery->discardRecoverable();
}

}  // namespace lightlab
