// The editor's file actions: open, load and save setups, export, screenshot, dropped files, and the
// crash recovery's autosave and restore.
#include <imgui.h>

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
#include "timing.hpp"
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
      if (!modelDropped) modelDropped = loadModel(path) || true;
    } else {
      loadSettings(path);
    }
  }
}

// One path dialog at a time: the one asked for takes the keyboard.
void Editor::openModelDialog() {
  closeDialogs();
  m_openDialog.open("Open model", "Open", m_scene ? m_scene->source : "", modelBrowse());
}

void Editor::loadSetupDialog() {
  closeDialogs();
  m_loadDialog.open("Load light setup", "Load", m_settingsPath, setupBrowse(false));
}

void Editor::saveSetup() {
  if (m_settingsPath.empty()) {
    closeDialogs();
    m_saveDialog.open("Save light setup", "Save", "light.json", setupBrowse(true));
  } else {
    saveSettings(m_settingsPath);
  }
}

void Editor::saveSetupAs() {
  closeDialogs();
  m_saveDialog.open("Save light setup", "Save", m_settingsPath.empty() ? "light.json" : m_settingsPath,
                    setupBrowse(true));
}

void Editor::exportDialog() {
  closeDialogs();
  m_exportDialog.open("Export glTF", "Export", modelStem(m_scene ? m_scene->source : "") + "_lit.glb",
                      exportBrowse());
}

void Editor::addRecent(const std::string& path) {
  m_recent.add(path);
  m_recent.save(m_recentPath);
}

bool Editor::loadModel(const std::string& source) {
  cancelLoad();  // opening another model while one loads replaces it
  LoadOptions options;
  options.budget = m_settings.load;
  m_loadStart = std::chrono::steady_clock::now();
  try {
    m_load = std::make_unique<BackgroundLoad>(source, options, m_settings, [this] { m_window.wake(); });
  } catch (const std::exception& e) {  // no thread to be had
    m_load.reset();
    setMessage(e.what(), true);
    return false;
  }
  m_window.requestFrames(1);
  return true;
}

bool Editor::loadModelNow(const std::string& source) {
  try {
    LoadOptions options;
    options.budget = m_settings.load;
    m_loadStart = std::chrono::steady_clock::now();
    adoptScene(std::make_unique<Scene>(loadScene(source, options)), source);
    return true;
  } catch (const std::exception& e) {
    setMessage(e.what(), true);
    return false;
  }
}

void Editor::pollLoad() {
  m_reaper.reap();
  if (!m_load) return;
  switch (m_load->state()) {
    case BackgroundLoad::State::Running:
      prepareNextRenderer();
      return;
    case BackgroundLoad::State::Done: {
      std::unique_ptr<BackgroundLoad> load = std::move(m_load);
      m_loadSeconds = load->seconds();
      try {
        std::unique_ptr<Scene> scene = load->takeScene();
        adoptScene(std::move(scene), load->source(), load->takeStreams());
      } catch (const std::exception& e) {
        setMessage(e.what(), true);
      }
      return;
    }
    case BackgroundLoad::State::Failed: {
      std::unique_ptr<BackgroundLoad> load = std::move(m_load);
      m_nextRenderer.reset();
      m_recent.remove(load->source());
      if (m_scene) {
        setMessage(load->error() + " (the current scene is kept)", true);
      } else {
        // At start-up, with nothing to show yet: the built-in pyramid, and why.
        loadModelNow("builtin:pyramid");
        setMessage(load->error() + " (showing the built-in pyramid)", true);
      }
      return;
    }
    case BackgroundLoad::State::Cancelled:
      m_reaper.add(std::move(m_load));
      return;
  }
}

// As lightlab-render does: the shaders the file calls for are compiled (and drawn once, where llvmpipe
// makes machine code) on this thread while the worker still validates and converts, by a renderer of
// its own, since preparing one drops its scene and the current one stays on screen meanwhile. The
// straight draw of the first picture is what it warms (drawNextDirect); the relit one that follows
// builds its own targets and programs.
void Editor::prepareNextRenderer() {
  std::vector<ShadingNeeds> needs;
  if (!m_load->takeShadingNeeds(needs)) return;
  try {
    const glm::ivec2 size = viewportPixels();
    // The stand-in's picture is thrown away: one pixel holds it (GL clips the viewport to it), while
    // the renderer's own targets are made at the viewport's size.
    OffscreenTarget scratch(1, 1, 0);
    scratch.bind();
    if (!m_nextRenderer) m_nextRenderer = std::make_unique<Renderer>();
    m_nextRenderer->drawNextDirect();  // as adoptScene will ask
    Settings s = m_settings;
    s.output.background.a = 1.0f;
    m_nextRenderer->prepare(s, needs, size.x, size.y);
  } catch (const std::exception& e) {
    m_nextRenderer.reset();  // the first draw builds them instead
    std::cerr << "lightlab: warning: shaders not prepared: " << e.what() << "\n";
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Editor::cancelLoad() {
  m_nextRenderer.reset();
  if (!m_load) return;
  const std::string source = m_load->source();
  m_load->cancel();
  m_reaper.add(std::move(m_load));
  setMessage("Cancelled loading " + source + (m_scene ? " (the current scene is kept)" : ""), false);
  if (!m_scene) loadModelNow("builtin:pyramid");
}

void Editor::adoptScene(std::unique_ptr<Scene> scene, const std::string& source, PreparedStreams streams) {
  if (!scene) return;
  if (m_nextRenderer) {
    m_retiredCounters = renderCounters();
    m_renderer = std::move(m_nextRenderer);
  }
  m_renderer->setScene(scene.get(), std::move(streams));  // uploaded by the next draw, on this (GL) thread
  m_renderer->drawNextDirect();  // the picture first; its relight targets the frame after
  m_scene = std::move(scene);
  m_view.invalidate();
  m_hit = {};
  m_probe = {};
  m_pins.clear();  // they were points of the old scene
  m_probeScene = nullptr;
  if (m_keepCameraOnLoad) {
    m_keepCameraOnLoad = false;  // the start-up setup's own camera
  } else {
    frameScene();
  }
  m_timeFirstPicture = true;
  addRecent(source);
  m_window.setTitle("LightLab - " + source);
  std::string note = "Opened " + source + " (" + std::to_string(m_scene->triangleCount()) + " triangles)";
  if (m_keepLightOnLoad) {
    m_keepLightOnLoad = false;  // the start-up setup's own light
  } else if (const std::string light = applyInitialLight(*m_scene, m_settings.light); !light.empty()) {
    note += "; " + light;
  }
  for (const std::string& w : m_scene->warnings) {
    std::cerr << "lightlab: warning: " << w << "\n";
    note += "\nwarning: " + w;
  }
  setMessage(note, false);
}

RenderCounters Editor::renderCounters() const {
  const RenderCounters& c = m_renderer->stats().counters;
  RenderCounters sum = m_retiredCounters;
  sum.rasterizations += c.rasterizations;
  sum.relightPasses += c.relightPasses;
  sum.normalRecomputes += c.normalRecomputes;
  sum.uploads += c.uploads;
  sum.shaderCompiles += c.shaderCompiles;
  sum.frames += c.frames;
  return sum;
}

// While a load runs: its stage and progress over the viewport, and Cancel. The scene stays editable.
void Editor::loadProgressWindow() {
  if (!m_load) return;
  const float width = std::min(420.0f, std::max(200.0f, m_viewportW - 40.0f));
  ImGui::SetNextWindowPos(ImVec2(m_viewportW * 0.5f, m_menuHeight + 16.0f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.9f);
  ImGui::Begin("##loading", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  const std::string stage = m_load->stage();
  ImGui::TextUnformatted(("Loading " + m_load->source()).c_str());
  // The seconds so far, so a stage that reports no fraction still shows the load is alive.
  const double seconds = secondsSince(m_loadStart);
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s  %.0f%%  %.1f s", stage.c_str(), m_load->fraction() * 100.0f,
                seconds);
  ImGui::ProgressBar(m_load->fraction(), ImVec2(width - 90.0f, 0.0f), overlay);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel##load");
  UiMap::item("loadCancel");
  UiMap::value("loading", m_load->source() + " | " + stage + " | " + std::to_string(m_load->fraction()));
  ImGui::End();
  m_window.frameWithin(0.25);  // the seconds tick on while the loader is quiet
  if (cancel) cancelLoad();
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
    m_view.invalidate();  // the draw below replaces the renderer's cached targets
    std::vector<std::uint8_t> pixels;
    if (m_split.active()) {
      pixels = splitScreenshot(s);  // the split view as shown
    } else {
      OffscreenTarget target(s.output.width, s.output.height, s.output.msaa);
      target.bind();
      m_renderer->draw(s, target.width(), target.height());
      pixels = target.readRgba();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (s.output.background.a < 1.0f) unpremultiplyAlpha(pixels);
    if (m_shot.annotated) annotateShot(pixels, s.output.width, s.output.height, s);
    writePng(path.string(), s.output.width, s.output.height, pixels, settingsToJson(s),
             s.output.pngCompression);
    std::cout << "lightlab: wrote " << path.string() << "\n" << std::flush;
    setMessage("Saved " + path.string() + " (" + std::to_string(s.output.width) + "x" +
                   std::to_string(s.output.height) + ")",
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
                "light travelling along (%.3f, %.3f, %.3f), ambient %.3f, diffuse %.3f\n"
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
