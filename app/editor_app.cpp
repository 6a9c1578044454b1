#include "editor_app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "accuracy.hpp"
#include "accuracy_worker.hpp"
#include "arcball.hpp"
#include "editor_window.hpp"
#include "error_map_view.hpp"
#include "gizmo.hpp"
#include "gl.hpp"
#include "probe_panel.hpp"
#include "quote.hpp"
#include "timing.hpp"
#include "ui_map.hpp"
#include "ui_scale.hpp"

namespace lightlab {

namespace fs = std::filesystem;

Editor::Editor(const EditorOptions& options, EditorWindow& window) : m_options(options), m_window(window) {
  // JSON since names may hold newlines; the plain-text list of older versions is read once.
  const fs::path config = editorConfigDir();
  m_recentPath = (config / "recent.json").string();
  m_recent.load(fs::exists(m_recentPath) ? fs::path(m_recentPath) : config / "recent.txt");
  m_uiScalePath = (config / "ui.json").string();
  m_userUiScale = loadUiScale(m_uiScalePath);
  updateUiScale();
  m_renderer = std::make_unique<Renderer>();
  m_glRenderer = Renderer::glRendererName();
  m_maxShotSize = OffscreenTarget::maxSize();
  glGetIntegerv(GL_MAX_SAMPLES, &m_maxSamples);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  m_shot.folder = m_options.screenshotDir;

  // The model loads on a worker while the window shows its progress; a failure falls back to the
  // built-in pyramid (pollLoad).
  loadModel(m_options.model);
  if (!m_options.settingsFile.empty()) {
    if (loadSettings(m_options.settingsFile)) {
      m_settingsPath = m_options.settingsFile;
      m_keepCameraOnLoad = !m_settings.camera.automatic;
      m_keepLightOnLoad = true;  // the setup's light, not the one the model would start with
    }
  }
  m_edits.reset(m_settings, m_lightUi.followCamera);
  offerRestore();
}

Editor::~Editor() {
  m_recent.save(m_recentPath);
}

// ---- the frame ----------------------------------------------------------------------------------

void Editor::frame() {
  m_frameStart = std::chrono::steady_clock::now();
  // Before the UI is built, from the last frame's panel and menu (or their defaults): a load that ends
  // now prepares its renderer at the size the viewport will have.
  layoutViewport();
  pollLoad();
  handleDrops();
  updateUiScale();
  const Settings before = m_settings;
  processInput();
  advanceSweep();
  buildUi();
  updateFollowCamera();
  m_settings.camera = m_orbit.toSettings();
  updateProbe();
  if (m_settings != before) m_window.requestFrames(2);
  if (m_shotRequested) {
    m_shotRequested = false;
    takeScreenshot();
  }
  drawViewport();
}

void Editor::afterPresent() {
  ++m_counters.frames;
  if (!m_sceneDrawn) ++m_counters.uiOnlyFrames;
  if (m_sceneDrawn && m_timeFirstPicture) {
    m_timeFirstPicture = false;
    const double ms = msSince(m_loadStart);
    const RenderStats& st = m_renderer->stats();
    char text[200];
    std::snprintf(text, sizeof text,
                  "lightlab: first picture %.1f ms after the load started (loader %.1f ms; its frame: normals "
                  "%.1f, upload %.1f, draw %.1f ms)",
                  ms, m_loadSeconds * 1000.0, st.normalsMs, st.uploadMs, st.drawMs);
    std::cerr << text << "\n";
    m_firstPictureMs = ms;
  }
  if (m_firstPictureMs >= 0.0) UiMap::value("firstPictureMs", std::to_string(m_firstPictureMs));
  pollAccuracy();
  // One undo step per finished edit: commit only once no widget or gizmo drag is in progress.
  if (m_edits.endFrame(m_settings, m_lightUi.followCamera,
                       ImGui::IsAnyItemActive() || m_input.gizmo().dragging() || m_lightUi.xyzWasActive ||
                           m_sweep.playing() || m_split.drag.dragging()))
    autosave();
  UiMap::endFrame();
  m_frameMs = msSince(m_frameStart);
}

CameraMatrices Editor::camera() const {
  const Bounds& b = m_scene ? m_scene->bounds : Bounds{};
  return cameraMatrices(m_orbit.toSettings(), b, m_viewportW / std::max(m_viewportH, 1.0f));
}

ShadedMeshSource Editor::shadedSource() {
  return [this](int mesh) -> const ShadedMesh& { return m_renderer->shadedMesh(mesh, m_settings.normals); };
}

void Editor::processInput() {
  const ImGuiIO& io = ImGui::GetIO();
  const std::vector<InputEvent> events = m_window.takeEvents();
  CommandContext commands{m_settings, m_lightUi, m_windows, *this};
  ViewportTarget viewport{m_orbit,        m_settings.light.direction, m_scene ? m_scene->bounds : Bounds{},
                          viewportRect(), io.WantCaptureMouse,        nullptr};
  if (m_scene) {
    viewport.pick = [this](const Ray& ray, glm::vec3& point) {
      // The pivot's pixel is where the ray comes from: one pixel of the last image, not a cast.
      const CameraMatrices cam = camera();
      glm::vec2 pixel;
      const bool onScreen =
          projectToPixel(cam.view, cam.proj, ray.origin + ray.direction, viewportRect().size, pixel);
      const SurfaceHit hit = onScreen ? pickAt(pixel + viewportRect().origin, false)
                                      : pickSurface(ray, *m_scene, shadedSource());
      point = hit.position;
      return hit.hit;
    };
  }
  for (const InputEvent& e : events) {
    if (pinClick(e)) continue;
    if (e.kind != InputEvent::Key) {
      if (!splitTakesEvent(e)) m_input.handle(e, viewport);
    } else if (!io.WantCaptureKeyboard && dispatchKey(commands, e)) {
      // Each key press is its own undo step, even when several arrive within one frame.
      if (!m_input.dragging() && !ImGui::IsAnyItemActive()) commitEdit();
    }
  }
}

void Editor::updateFollowCamera() {
  m_edits.followCamera(m_lightUi.followCamera, glm::mat3(camera().view), m_settings.light.direction);
}

void Editor::updateProbe() {
  if (!m_windows.probe || !m_scene || m_input.dragging()) return;
  const glm::vec2 mouse = m_input.mouse();
  const bool over = viewportRect().contains(mouse) && !ImGui::GetIO().WantCaptureMouse;
  if (!over) {
    m_hit = {};
    m_probe = {};
    return;
  }
  // Cast only when what decides the hit changed; the light alone only re-evaluates the shading.
  if (mouse != m_probeMouse || !(m_settings.camera == m_probeCamera) ||
      m_settings.normals != m_probeNormals || m_probeScene != m_scene.get()) {
    if (m_settings.normals != m_probeNormals || m_probeScene != m_scene.get()) m_locator.reset();
    m_hit = pickAt(mouse, true);
    m_probeMouse = mouse;
    m_probeCamera = m_settings.camera;
    m_probeNormals = m_settings.normals;
    m_probeScene = m_scene.get();
  }
  updatePins();
  m_probe =
      m_hit.hit
          ? probeSurface(m_hit, *m_scene,
                         m_renderer->shadedMesh(m_scene->instances[m_hit.instance].mesh, m_settings.normals),
                         m_settings)
          : ProbeSample{};
}

void Editor::layoutViewport() {
  const glm::ivec2 window = m_window.windowSize();
  m_viewportW = std::max(1.0f, float(window.x) - m_panelWidth);
  m_viewportH = std::max(1.0f, float(window.y) - m_menuHeight);
}

glm::ivec2 Editor::viewportPixels() const {
  const glm::vec2 scale = m_window.pixelScale();
  return {std::max(1, int(std::lround(m_viewportW * scale.x))),
          std::max(1, int(std::lround(m_viewportH * scale.y)))};
}

// The scene is drawn only when what the picture depends on changed (ViewportView); every frame shows
// the last image, and ImGui draws over it.
void Editor::drawViewport() {
  const glm::ivec2 size = viewportPixels();
  const int samples = outputSamples(m_settings.output, m_maxSamples);
  m_sceneDrawn = false;
  if (!m_split.active()) m_splitRenderer.reset();
  try {
    Settings s = m_settings;
    s.output.background.a = 1.0f;
    if (m_split.active() && m_scene) {
      // Both sides draw through the renderers into the split view's own targets, replacing the cached
      // targets the single view's image was drawn with.
      m_view.invalidate();
      const glm::ivec2 window = m_window.framebufferSize();
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, window.x, window.y);
      glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      const int before =
          m_splitRenderer ? m_splitRenderer->counts().aRenders + m_splitRenderer->counts().bRenders : 0;
      drawSplitViewport(s, size);
      m_sceneDrawn = m_splitRenderer->counts().aRenders + m_splitRenderer->counts().bRenders != before;
      if (m_sceneDrawn) ++m_counters.sceneDraws;
      return;
    }
    m_sceneDrawn = m_view.update(*m_renderer, s, size, samples);
    if (m_sceneDrawn && m_renderer->targetsPending()) {
      m_view.invalidate();  // drawn straight: the next frame makes the relight targets
      m_window.requestFrames(1);
    }
    if (m_sceneDrawn) {
      ++m_counters.sceneDraws;
      if (m_renderer->stats().normalsRecomputed) {
        m_normalsMs = m_renderer->stats().normalsMs;
        reportFallbackNormals(m_renderer->stats().fallbackNormals);
      }
    }
  } catch (const std::exception& e) {
    setMessage(e.what(), true);
  }
  if (m_view.msaaError() != m_msaaReported) {
    m_msaaReported = m_view.msaaError();
    if (!m_msaaReported.empty()) setMessage(m_msaaReported, true);
  }
  m_view.present(m_window.framebufferSize());
}

SurfaceHit Editor::pickAt(glm::vec2 mouse, bool needTriangle) {
  const CameraMatrices cam = camera();
  const glm::vec2 local = mouse - viewportRect().origin;
  const Ray ray = pixelRay(cam.view, cam.proj, local + glm::vec2(0.5f), viewportRect().size);
  // The image answers only for the camera it was drawn with; a drag earlier in this frame moved it.
  Settings drawn = m_settings;
  drawn.camera = m_orbit.toSettings();
  drawn.output.background.a = 1.0f;
  if (m_view.current(drawn)) {
    const glm::vec2 scale = m_window.pixelScale();
    const ViewportSample sample = m_view.sample(*m_renderer, glm::ivec2(glm::floor(local * scale)));
    if (sample.kind == ViewportSample::Background) return {};
    const bool located = sample.kind == ViewportSample::Surface || sample.kind == ViewportSample::Depth;
    if (located && !needTriangle) {
      SurfaceHit hit;
      hit.hit = true;
      hit.position = sample.surface.position;
      hit.distance = glm::dot(sample.surface.position - ray.origin, ray.direction);
      return hit;
    }
    // The probe needs the triangle (its texture coordinates, colours and corners): the ray is tested
    // against the triangles around the image's point only.
    if (located) {
      const SurfaceHit hit = m_locator.locate(ray, sample.surface.position, *m_scene, shadedSource());
      if (hit.hit) return hit;
    }
  }
  // A multisampled image without cached targets, a camera that moved since the image, or a point the
  // grid does not place (an arrow's pixel): the full cast.
  return pickSurface(ray, *m_scene, shadedSource());
}

// ---- UI ---------------------------------------------------------------------------------------

void Editor::buildUi() {
  menuBar();
  sidebar();
  layoutViewport();  // the panel's width as the sidebar just laid it out

  errorMapOverlay();
  viewportOverlay();
  lessonOverlay();
  dialogs();
  helpWindow(&m_windows.help);
  accuracyWindow();
  probeWindowFrame();
  messageOverlay();
  loadProgressWindow();
  restoreDialogFrame();
}

// The gizmo over the scene (and the probe's ring), under every window.
void Editor::viewportOverlay() {
  // Side by side, the halves have cameras of their own: the gizmo would point at neither.
  if (!m_scene || m_split.mode == SplitMode::SideBySide) return;
  const CameraMatrices cam = camera();
  const ViewportRect rect = viewportRect();
  const GizmoLayout layout =
      layoutGizmo(cam.view, cam.proj, rect.origin, rect.size, m_scene->bounds, m_settings.light.direction);
  const LightGizmo& gizmo = m_input.gizmo();
  const bool hot =
      !m_input.dragging() && !ImGui::GetIO().WantCaptureMouse && gizmo.overHandle(layout, m_input.mouse());
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  gizmo.draw(dl, layout, hot);
  if (gizmo.dragging()) {
    const AzimuthElevation a = toAzimuthElevation(m_settings.light.direction, m_lightUi.azimuthDeg);
    char buf[64];
    std::snprintf(buf, sizeof buf, "from az %.0f  el %.0f", a.azimuthDeg, a.elevationDeg);
    dl->AddText(ImVec2(layout.handle.x + 16.0f, layout.handle.y - 20.0f), IM_COL32(255, 240, 200, 255), buf);
  }
  drawPinMarks(dl, pinMarks(m_pins, cam.view, cam.proj, rect.size), rect.origin);
  if (m_windows.probe && m_probe.valid) {
    const ImVec2 m(m_input.mouse().x, m_input.mouse().y);
    dl->AddCircle(m, 6.0f, IM_COL32(255, 255, 255, 200), 16, 1.5f);
    dl->AddCircle(m, 7.5f, IM_COL32(0, 0, 0, 160), 16, 1.0f);
  }
}

void Editor::menuBar() {
  CommandContext context{m_settings, m_lightUi, m_windows, *this};
  const std::string label =
      m_scene ? m_scene->source + (m_settingsPath.empty() ? "" : "   |   " + m_settingsPath) : "";
  const float height = commandMenuBar(context, label);
  if (height > 0.0f) m_menuHeight = height;
}

void Editor::resetCamera() {
  m_orbit.yawDeg = 0.0f;
  m_orbit.pitchDeg = 0.0f;
  frameScene();
}

void Editor::closeDialogs() {
  m_openDialog.close();
  m_loadDialog.close();
  m_saveDialog.close();
  m_exportDialog.close();
}

void Editor::sidebar() {
  const int winW = m_window.windowSize().x, winH = m_window.windowSize().y;
  const float h = std::max(100.0f, float(winH) - m_menuHeight);
  // Anchored to the right edge; its width is the user's (resizable, kept in imgui.ini).
  ImGui::SetNextWindowPos(ImVec2(float(winW), m_menuHeight), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  // 360 at scale 1, and after a scale change as wide for the new font; never more than 0.6 of the window.
  const float minW = std::min(280.0f * m_uiScale, float(winW) * 0.45f);
  ImGui::SetNextWindowSize(ImVec2(std::min(360.0f * m_uiScale, float(winW) * 0.45f), h),
                           m_sidebarRescaled ? ImGuiCond_Always : ImGuiCond_FirstUseEver);
  m_sidebarRescaled = false;
  ImGui::SetNextWindowSizeConstraints(ImVec2(minW, h), ImVec2(std::max(minW, float(winW) * 0.6f), h));
  ImGui::Begin("Light", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  m_panelWidth = ImGui::GetWindowWidth();
  const glm::mat3 viewRot = glm::mat3(camera().view);
  // The sections scroll; Accuracy & cost and the stats line stay at the bottom, in view at any size.
  const float text = ImGui::GetTextLineHeightWithSpacing(), frame = ImGui::GetFrameHeightWithSpacing();
  // Two rows of Accuracy & cost and its line, then the stats: frame time, the counters (wrapping to
  // two or three lines) and the GL renderer.
  const float bottom = 2.0f * frame + 6.0f * text + 4.0f * ImGui::GetStyle().ItemSpacing.y;
  ImGui::BeginChild("##sections", ImVec2(0.0f, -bottom));
  if (ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen))
    lightPanel(m_settings, m_lightUi, viewRot);
  if (ImGui::CollapsingHeader("Normals", ImGuiTreeNodeFlags_DefaultOpen)) normalsPanel(m_settings);
  if (ImGui::CollapsingHeader("Shading and view", ImGuiTreeNodeFlags_DefaultOpen)) shadingPanel(m_settings);
  if (ImGui::CollapsingHeader("Lessons, split view, sweep", ImGuiTreeNodeFlags_DefaultOpen)) lessonsPanel();
  if (ImGui::CollapsingHeader("Pixel probe")) {
    ImGui::Checkbox("Probe the pixel under the mouse (P)", &m_windows.probe);
  }
  ImGui::EndChild();
  if (ImGui::CollapsingHeader("Accuracy & cost", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(m_accuracy.measuring || !m_scene);
    if (ImGui::Button("Measure##sidebar")) runAccuracy();
    UiMap::item("accuracy measure sidebar");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox("Show the plot", &m_windows.accuracy);
    UiMap::item("accuracy show plot");
    ImGui::SameLine();
    ImGui::Checkbox("Error map", &m_windows.errorMap);
    UiMap::item("error map");
    ImGui::TextDisabled("%s", m_accuracy.measuring   ? "measuring..."
                              : m_accuracy.hasReport ? "each option's error and cost, measured"
                                                     : "error and cost of each accuracy option");
  }
  ImGui::Separator();
  FrameStatsView stats;
  stats.frameMs = m_frameMs;
  stats.normalsMs = m_normalsMs;
  stats.triangles = m_scene ? m_scene->triangleCount() : 0;
  stats.editor = m_counters;
  stats.render = renderCounters();
  stats.glRenderer = m_glRenderer;
  statsLine(stats);
  ImGui::End();
}

void Editor::dialogs() {
  std::string path;
  if (m_openDialog.draw(&m_recent.items(), path)) loadModel(path);
  if (m_loadDialog.draw(&m_recent.items(), path)) {
    if (loadSettings(path)) m_settingsPath = path;
  }
  if (m_saveDialog.draw(&m_recent.items(), path)) {
    if (saveSettings(path)) m_settingsPath = path;
  }
  if (m_exportDialog.draw(&m_recent.items(), path)) exportModel(path);
  if (screenshotDialog(&m_windows.screenshotOptions, m_shot, m_maxShotSize, int(m_viewportW),
                       int(m_viewportH)))
    m_shotRequested = true;
}

void Editor::messageOverlay() {
  if (m_message.empty()) return;
  const double shown = secondsSince(m_messageShown);
  const double lifetime = messageLifetime(m_messageError, m_message.size());
  if (shown >= lifetime) {
    m_message.clear();
    return;
  }
  m_window.requestFrameIn(lifetime - shown);
  ImGui::SetNextWindowPos(ImVec2(10.0f, m_menuHeight + m_viewportH - 10.0f), ImGuiCond_Always,
                          ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f),
                                      ImVec2(std::max(200.0f, m_viewportW - 20.0f), 400.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##message", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(std::max(200.0f, m_viewportW - 60.0f));
  ImGui::TextColored(m_messageError ? ImVec4(1.0f, 0.5f, 0.4f, 1.0f) : ImVec4(0.6f, 0.9f, 0.6f, 1.0f), "%s",
                     m_message.c_str());
  ImGui::PopTextWrapPos();
  UiMap::value("message", m_message);
  ImGui::SameLine();
  if (ImGui::SmallButton("x")) m_message.clear();
  ImGui::End();
}

void Editor::reportFallbackNormals(std::size_t count) {
  if (count == m_fallbackNormals) return;
  m_fallbackNormals = count;
  if (count == 0) return;
  const std::string text =
      std::to_string(count) +
      " vertices have only degenerate triangles around them: drawn with the +Z fallback normal "
      "(float positions far from the origin lose their shape)";
  std::cerr << "lightlab: warning: " << text << "\n";
  setMessage(m_message.empty() ? text : m_message + "\n" + text, false);
}

void Editor::setMessage(const std::string& text, bool error) {
  // An error is one line: a file's name or strings never split it or drive the terminal. Notes may
  // list warnings on lines of their own.
  m_message = error ? oneLine(text) : text;
  m_messageError = error;
  m_messageShown = std::chrono::steady_clock::now();
  if (error) std::cerr << "lightlab: error: " << m_message << "\n";
  m_window.requestFrames(2);
}

void Editor::frameScene() {
  if (!m_scene) return;
  m_orbit.frame(m_scene->bounds, m_viewportW / std::max(m_viewportH, 1.0f));
}

void Editor::undo() {
  m_edits.undo(m_settings, m_lightUi.followCamera);
  autosave();
}

void Editor::redo() {
  m_edits.redo(m_settings, m_lightUi.followCamera);
  autosave();
}

}  // namespace lightlab
