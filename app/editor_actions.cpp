// The editor's file actions: open, load and save setups, export, screenshot, dropped files.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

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

void Editor::openModelDialog() {
  m_openDialog.open("Open model", "Open", m_scene ? m_scene->source : "");
}

void Editor::loadSetupDialog() {
  m_loadDialog.open("Load light setup", "Load", m_settingsPath);
}

void Editor::saveSetup() {
  if (m_settingsPath.empty())
    m_saveDialog.open("Save light setup", "Save", "light.json");
  else
    saveSettings(m_settingsPath);
}

void Editor::saveSetupAs() {
  m_saveDialog.open("Save light setup", "Save", m_settingsPath.empty() ? "light.json" : m_settingsPath);
}

void Editor::exportDialog() {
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
    const std::string json = settingsToJson(s);
    const fs::path tmp = path + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc | std::ios::binary);
      out << json;
      if (!out.good()) throw Error(path, "cannot write the file");
    }
    // Written beside and renamed, so a failed write never leaves half a setup behind.
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw Error(path, ec.message());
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

}  // namespace lightlab
