// The editor's file actions: open, load and save setups, export, screenshot, dropped files, and the
// crash recovery's autosave and restore.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "atomic_file.hpp"
#include "default_light.hpp"
#include "editor_app.hpp"
#include "editor_window.hpp"
#include "error.hpp"
#include "gl.hpp"
#include "gltf_export.hpp"
#include "gltf_loader.hpp"
#include "png_io.hpp"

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
      if (!modelDropped) modelDropped = loadModel(path) || true;
    } else {
      loadSettings(path);
    }
  }
}

// One path dialog at a time: the one asked for takes the keyboard.
void Editor::openModelDialog() {
  closeDialogs();
  m_openDialog.open("Open model", "Open", m_scene ? m_scene->source : "");
}

void Editor::loadSetupDialog() {
  closeDialogs();
  m_loadDialog.open("Load light setup", "Load", m_settingsPath);
}

void Editor::saveSetup() {
  if (m_settingsPath.empty()) {
    closeDialogs();
    m_saveDialog.open("Save light setup", "Save", "light.json");
  } else {
    saveSettings(m_settingsPath);
  }
}

void Editor::saveSetupAs() {
  closeDialogs();
  m_saveDialog.open("Save light setup", "Save", m_settingsPath.empty() ? "light.json" : m_settingsPath);
}

void Editor::exportDialog() {
  closeDialogs();
  m_exportDialog.open("Export glTF", "Export", modelStem(m_scene ? m_scene->source : "") + "_lit.glb");
}

void Editor::addRecent(const std::string& path) {
  m_recent.add(path);
  m_recent.save(m_recentPath);
}

bool Editor::loadModel(const std::string& source) {
  try {
    LoadOptions options;
    options.budget = m_settings.load;
    auto scene = std::make_unique<Scene>(loadScene(source, options));
    m_renderer->setScene(scene.get());
    m_scene = std::move(scene);
    m_hit = {};
    m_probe = {};
    m_probeScene = nullptr;
    frameScene();
    addRecent(source);
    m_window.setTitle("LightLab - " + source);
    std::string note = "Opened " + source + " (" + std::to_string(m_scene->triangleCount()) + " triangles)";
    if (const std::string light = applyInitialLight(*m_scene, m_settings.light); !light.empty())
      note += "; " + light;
    for (const std::string& w : m_scene->warnings) {
      std::cerr << "lightlab: warning: " << w << "\n";
      note += "\nwarning: " + w;
    }
    setMessage(note, false);
    return true;
  } catch (const std::exception& e) {
    m_recent.remove(source);
    setMessage(std::string(e.what()) + (m_scene ? " (the current scene is kept)" : ""), true);
    return false;
  }
}

bool Editor::loadSettings(const std::string& path) {
  try {
    const Settings s = loadSettingsFile(path, m_settings);  // validated by the reader
    m_settings = s;
    if (!s.camera.automatic) {
      m_orbit = OrbitCamera::fromSettings(s.camera);
    } else {
      m_orbit.fovDeg = s.camera.fovDeg;
      frameScene();
    }
    m_lightUi.anglesOf = glm::vec3(0.0f);  // re-derive the panel's angles
    setMessage("Loaded light setup " + path, false);
    return true;
  } catch (const std::exception& e) {
    setMessage(e.what(), true);
    return false;
  }
}

bool Editor::saveSettings(const std::string& path) {
  try {
    Settings s = m_settings;
    s.camera = m_orbit.toSettings();
    // Written beside and renamed, so a failed write never leaves half a setup behind.
    writeFileAtomically(path, settingsToJson(s));
    setMessage("Saved light setup " + path, false);
    return true;
  } catch (const std::exception& e) {
    setMessage(e.what(), true);
    return false;
  }
}

void Editor::exportModel(const std::string& path) {
  if (!m_scene) return;
  try {
    Settings s = m_settings;
    s.camera = m_orbit.toSettings();
    exportGltf(path, *m_scene, s);
    setMessage("Exported " + path + " (with the light as KHR_lights_punctual)", false);
  } catch (const std::exception& e) {
    setMessage(e.what(), true);
  }
}

void Editor::takeScreenshot() {
  if (!m_scene) return;
  try {
    const int maxSize = OffscreenTarget::maxSize();
    Settings s = m_settings;
    s.camera = m_orbit.toSettings();
    if (m_shot.viewportSize) {
      s.output.width = viewportPixels().x;
      s.output.height = viewportPixels().y;
    } else {
      s.output.width = m_shot.width;
      s.output.height = m_shot.height;
    }
    s.output.width = std::clamp(s.output.width, 1, maxSize);
    s.output.height = std::clamp(s.output.height, 1, maxSize);
    if (m_shot.arrows == 1) s.arrows.show = false;
    if (m_shot.arrows == 2) s.arrows.show = true;
    s.output.background.a = m_shot.transparent ? 0.0f : 1.0f;
    fs::path path;
    if (m_shot.autoName) {
      std::error_code ec;
      fs::create_directories(m_shot.folder.empty() ? "." : m_shot.folder, ec);
      path = nextScreenshotPath(m_shot.folder.empty() ? "." : m_shot.folder, modelStem(m_scene->source));
    } else {
      path = m_shot.path;
    }
    OffscreenTarget target(s.output.width, s.output.height, s.output.msaa);
    target.bind();
    m_renderer->draw(s, target.width(), target.height());
    std::vector<std::uint8_t> pixels = target.readRgba();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (s.output.background.a < 1.0f) unpremultiplyAlpha(pixels);
    writePng(path.string(), target.width(), target.height(), pixels, settingsToJson(s),
             s.output.pngCompression);
    std::cout << "lightlab: wrote " << path.string() << "\n" << std::flush;
    setMessage("Saved " + path.string() + " (" + std::to_string(target.width()) + "x" +
                   std::to_string(target.height()) + ")",
               false);
  } catch (const std::exception& e) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    setMessage(e.what(), true);
  }
}

// ---- crash recovery -----------------------------------------------------------------------------

namespace {

// "12:04:31 (3 min ago)", or with the date when not today.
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
                "light direction (%.3f, %.3f, %.3f), ambient %.3f, diffuse %.3f\n"
                "normals %s, %s shading, view %s",
                s.light.direction.x, s.light.direction.y, s.light.direction.z, s.light.ambientIntensity,
                s.light.diffuseIntensity, toString(s.normals.mode), toString(s.shading), toString(s.view));
  return text;
}

}  // namespace

void Editor::commitEdit() {
  if (m_edits.commit(m_settings, m_lightUi.followCamera)) autosave();
}

void Editor::autosave() {
  if (!m_recovery) return;
  try {
    Settings s = m_settings;
    s.camera = m_orbit.toSettings();
    m_recovery->autosave(settingsToJson(s));
    m_autosaveError.clear();
  } catch (const std::exception& e) {
    // Said once, not after every edit; the editor carries on without a safety net.
    if (m_autosaveError != e.what()) setMessage(std::string("autosave: ") + e.what(), true);
    m_autosaveError = e.what();
  }
}

void Editor::offerRestore() {
  try {
    m_recovery = std::make_unique<SessionRecovery>(editorConfigDir());
  } catch (const std::exception& e) {
    setMessage(std::string("crash recovery is off: ") + e.what(), true);
    return;
  }
  if (!m_recovery->recoverable()) return;
  try {
    const Settings s = settingsFromJson(*m_recovery->recoverable(), m_recovery->recoverablePath().string());
    m_restoreWhat = describeSetup(s);
    m_restoreWhen = savedWhen(m_recovery->recoverablePath());
  } catch (const std::exception& e) {
    setMessage(std::string("the previous session's autosave cannot be restored: ") + e.what(), true);
    m_recovery->discardRecoverable();
  }
}

void Editor::restoreDialogFrame() {
  if (m_restoreWhat.empty() || !m_recovery) return;
  const RestoreChoice choice = restoreDialog(m_restoreWhat, m_restoreWhen);
  if (choice == RestoreChoice::Pending) return;
  m_restoreWhat.clear();
  if (choice == RestoreChoice::Restore && m_recovery->recoverable()) {
    try {
      const std::string source = m_recovery->recoverablePath().string();
      const Settings s = settingsFromJson(*m_recovery->recoverable(), source, m_settings);
      m_settings = s;
      if (!s.camera.automatic) m_orbit = OrbitCamera::fromSettings(s.camera);
      m_lightUi.anglesOf = glm::vec3(0.0f);
      commitEdit();  // one undo step: Ctrl+Z returns to what the editor started with
      setMessage("Restored the previous session's light setup", false);
    } catch (const std::exception& e) {
      setMessage(e.what(), true);
    }
  }
  m_recovery->discardRecoverable();
}

}  // namespace lightlab
