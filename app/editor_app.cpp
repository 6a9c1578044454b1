#include "editor_app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "editor_window.hpp"
#include "gl.hpp"
#include "quote.hpp"
#include "timing.hpp"
#include "ui_map.hpp"
#include "ui_scale.hpp"

namespace lightlab {

// ---- what the panes share ----------------------------------------------------------------------

void EditorContext::say(const std::string& text, bool error) const {
  // An error is one line: a file's name or strings never split it or drive the terminal. Notes may
  // list warnings on lines of their own.
  message.text = error ? oneLine(text) : text;
  message.error = error;
  message.shown = std::chrono::steady_clock::now();
  if (error) std::cerr << "lightlab: error: " << message.text << "\n";
  window.requestFrames(2);
}

glm::ivec2 EditorContext::viewportPixels() const {
  const glm::vec2 scale = window.pixelScale();
  return {std::max(1, int(std::lround(layout.viewportW * scale.x))),
          std::max(1, int(std::lround(layout.viewportH * scale.y)))};
}

CameraMatrices EditorContext::camera() const {
  return cameraMatrices(doc.camera().toSettings(), doc.bounds(),
                        layout.viewportW / std::max(layout.viewportH, 1.0f));
}

// ---- the editor ---------------------------------------------------------------------------------

Editor::Editor(const EditorOptions& options, EditorWindow& window)
    : m_options(options),
      m_window(window),
      m_doc(DocumentHost{[this](const std::string& text, bool error) { m_ctx.say(text, error); },
                         [this] { m_window.wake(); }},
            editorConfigDir()),
      m_ctx{m_doc, window, m_layout, m_message, m_input},
      m_viewport(m_ctx),
      m_split(m_ctx),
      m_accuracy(m_ctx),
      m_lessons(m_ctx, m_split, m_viewport) {
  m_scale.path = (editorConfigDir() / "ui.json").string();
  m_scale.user = loadUiScale(m_scale.path);
  updateUiScale();
  m_viewport.shotOptions().folder = m_options.screenshotDir;
  // The model loads on a worker while the window shows its progress; a failure falls back to the
  // built-in pyramid (Document::poll).
  openSource(m_options.model);
  if (!m_options.settingsFile.empty()) m_doc.loadSetup(m_options.settingsFile, Document::SetupUse::Startup);
  m_doc.resetHistory(m_lightUi.followCamera);
  m_doc.offerRestore();
}

Editor::~Editor() = default;

bool Editor::openSource(const std::string& source) {
  if (!m_doc.open(source)) return false;
  m_window.requestFrames(1);
  return true;
}

void Editor::frame() {
  m_frameStart = std::chrono::steady_clock::now();
  // Before the UI is built, from the last frame's panel and menu (or their defaults): a load that ends
  // now prepares its renderer at the size the viewport will have.
  layoutViewport();
  LoadNews news = m_doc.poll();
  m_viewport.onLoad(news);
  handleDrops();
  updateUiScale();
  const Settings before = m_doc.current();
  processInput();
  m_lessons.advance();
  buildUi();
  m_doc.followCamera(m_lightUi.followCamera, glm::mat3(m_ctx.camera().view));
  m_viewport.updateProbe(m_windows.probe);
  if (m_doc.current() != before) m_window.requestFrames(2);
  if (m_shotRequested) {
    m_shotRequested = false;
    m_viewport.takeScreenshot(m_split);
  }
  m_viewport.draw(m_split);
  onNewScene();
}

// The window's title names the scene; the light panel re-derives its angles from settings replaced whole.
void Editor::onNewScene() {
  if (m_sceneGeneration != m_doc.generation() && m_doc.scene()) {
    m_sceneGeneration = m_doc.generation();
    m_window.setTitle("LightLab - " + m_doc.scene()->source);
  }
}

void Editor::afterPresent() {
  m_viewport.afterPresent();
  const bool interacting = m_input.dragging() || ImGui::IsAnyItemActive();
  m_accuracy.poll(m_frameStart, interacting);
  // One undo step per finished edit: commit only once no widget or gizmo drag is in progress.
  m_doc.endFrame(m_lightUi.followCamera, ImGui::IsAnyItemActive() || m_input.gizmo().dragging() ||
                                             m_lightUi.xyzWasActive || m_lessons.playing() ||
                                             m_split.state().drag.dragging());
  UiMap::endFrame();
  m_frameMs = msSince(m_frameStart);
}

void Editor::processInput() {
  const ImGuiIO& io = ImGui::GetIO();
  const std::vector<InputEvent> events = m_window.takeEvents();
  CommandContext commands{m_doc.settings(), m_lightUi, m_windows, *this};
  ViewportTarget viewport{m_doc.camera(),      m_doc.settings().light.direction,
                          m_doc.bounds(),      m_layout.rect(),
                          io.WantCaptureMouse, nullptr};
  if (const Scene* scene = m_doc.scene()) {
    viewport.pick = [this, scene](const Ray& ray, glm::vec3& point) {
      // The pivot's pixel is where the ray comes from: one pixel of the last image, not a cast.
      const CameraMatrices cam = m_ctx.camera();
      const ViewportRect rect = m_layout.rect();
      glm::vec2 pixel;
      const bool onScreen = projectToPixel(cam.view, cam.proj, ray.origin + ray.direction, rect.size, pixel);
      const SurfaceHit hit = onScreen ? m_viewport.pickAt(pixel + rect.origin, false)
                                      : pickSurface(ray, *scene, m_viewport.shadedSource());
      point = hit.position;
      return hit.hit;
    };
  }
  for (const InputEvent& e : events) {
    if (m_viewport.pinClick(e, m_windows.probe)) continue;
    if (e.kind != InputEvent::Key) {
      if (!m_split.takesEvent(e)) m_input.handle(e, viewport);
    } else if (!io.WantCaptureKeyboard && dispatchKey(commands, e)) {
      // Each key press is its own undo step, even when several arrive within one frame.
      if (!m_input.dragging() && !ImGui::IsAnyItemActive()) m_doc.commitEdit(m_lightUi.followCamera);
    }
  }
}

void Editor::layoutViewport() {
  const glm::ivec2 window = m_window.windowSize();
  m_layout.viewportW = std::max(1.0f, float(window.x) - m_layout.panelWidth);
  m_layout.viewportH = std::max(1.0f, float(window.y) - m_layout.menuHeight);
  m_doc.setAspect(m_layout.viewportW / std::max(m_layout.viewportH, 1.0f));
}

// ---- UI ---------------------------------------------------------------------------------------

void Editor::buildUi() {
  if (m_settingsEpoch != m_doc.settingsEpoch()) {
    m_settingsEpoch = m_doc.settingsEpoch();
    m_lightUi.anglesOf = glm::vec3(0.0f);  // re-derive the panel's angles
  }
  menuBar();
  sidebar();
  layoutViewport();  // the panel's width as the sidebar just laid it out

  m_accuracy.errorMapOverlay(&m_windows.errorMap, m_viewport.renderer());
  m_viewport.overlay(m_windows.probe, m_split.state().mode == SplitMode::SideBySide, m_lightUi.azimuthDeg);
  m_lessons.overlay();
  m_split.overlay();
  dialogs();
  helpWindow(&m_windows.help);
  m_accuracy.window(&m_windows.accuracy, m_lightUi.followCamera);
  m_viewport.probeWindowFrame(&m_windows.probe);
  messageOverlay();
  loadProgressWindow();
  restoreDialogFrame();
}

void Editor::menuBar() {
  CommandContext context{m_doc.settings(), m_lightUi, m_windows, *this};
  const std::string& setup = m_doc.setupPath();
  const std::string label =
      m_doc.scene() ? m_doc.scene()->source + (setup.empty() ? "" : "   |   " + setup) : "";
  const float height = commandMenuBar(context, label);
  if (height > 0.0f) m_layout.menuHeight = height;
}

void Editor::sidebar() {
  const int winW = m_window.windowSize().x, winH = m_window.windowSize().y;
  const float h = std::max(100.0f, float(winH) - m_layout.menuHeight);
  // Anchored to the right edge; its width is the user's (resizable, kept in imgui.ini).
  ImGui::SetNextWindowPos(ImVec2(float(winW), m_layout.menuHeight), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  // 360 at scale 1, and after a scale change as wide for the new font; never more than 0.6 of the window.
  const float minW = std::min(280.0f * m_scale.applied, float(winW) * 0.45f);
  ImGui::SetNextWindowSize(ImVec2(std::min(360.0f * m_scale.applied, float(winW) * 0.45f), h),
                           m_scale.sidebarRescaled ? ImGuiCond_Always : ImGuiCond_FirstUseEver);
  m_scale.sidebarRescaled = false;
  ImGui::SetNextWindowSizeConstraints(ImVec2(minW, h), ImVec2(std::max(minW, float(winW) * 0.6f), h));
  ImGui::Begin("Light", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  m_layout.panelWidth = ImGui::GetWindowWidth();
  const glm::mat3 viewRot = glm::mat3(m_ctx.camera().view);
  // The sections scroll; Accuracy & cost and the stats line stay at the bottom, in view at any size.
  const float text = ImGui::GetTextLineHeightWithSpacing(), frame = ImGui::GetFrameHeightWithSpacing();
  // Two rows of Accuracy & cost and its line, then the stats: frame time, the counters (wrapping to
  // two or three lines) and the GL renderer.
  const float bottom = 2.0f * frame + 6.0f * text + 4.0f * ImGui::GetStyle().ItemSpacing.y;
  Settings& settings = m_doc.settings();
  ImGui::BeginChild("##sections", ImVec2(0.0f, -bottom));
  if (ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen))
    lightPanel(settings, m_lightUi, viewRot);
  if (ImGui::CollapsingHeader("Normals", ImGuiTreeNodeFlags_DefaultOpen)) normalsPanel(settings);
  if (ImGui::CollapsingHeader("Shading and view", ImGuiTreeNodeFlags_DefaultOpen)) shadingPanel(settings);
  if (ImGui::CollapsingHeader("Lessons, split view, sweep", ImGuiTreeNodeFlags_DefaultOpen))
    m_lessons.section(m_lightUi);
  if (ImGui::CollapsingHeader("Pixel probe")) {
    ImGui::Checkbox("Probe the pixel under the mouse (P)", &m_windows.probe);
  }
  ImGui::EndChild();
  if (ImGui::CollapsingHeader("Accuracy & cost", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(m_accuracy.measuring() || !m_doc.scene());
    if (ImGui::Button("Measure##sidebar")) m_accuracy.measure(&m_windows.accuracy);
    UiMap::item("accuracy measure sidebar");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox("Show the plot", &m_windows.accuracy);
    UiMap::item("accuracy show plot");
    ImGui::SameLine();
    ImGui::Checkbox("Error map", &m_windows.errorMap);
    UiMap::item("error map");
    ImGui::TextDisabled("%s", m_accuracy.measuring()   ? "measuring..."
                              : m_accuracy.hasReport() ? "each option's error and cost, measured"
                                                       : "error and cost of each accuracy option");
  }
  ImGui::Separator();
  FrameStatsView stats;
  stats.frameMs = m_frameMs;
  stats.normalsMs = m_viewport.normalsMs();
  stats.triangles = m_doc.scene() ? m_doc.scene()->triangleCount() : 0;
  stats.editor = m_viewport.frameCounters();
  stats.render = m_viewport.renderCounters();
  stats.glRenderer = m_viewport.glRenderer();
  statsLine(stats);
  ImGui::End();
}

void Editor::messageOverlay() {
  if (m_message.text.empty()) return;
  const double shown = secondsSince(m_message.shown);
  const double lifetime = messageLifetime(m_message.error, m_message.text.size());
  if (shown >= lifetime) {
    m_message.text.clear();
    return;
  }
  m_window.requestFrameIn(lifetime - shown);
  const float w = m_layout.viewportW;
  ImGui::SetNextWindowPos(ImVec2(10.0f, m_layout.menuHeight + m_layout.viewportH - 10.0f), ImGuiCond_Always,
                          ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(std::max(200.0f, w - 20.0f), 400.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##message", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(std::max(200.0f, w - 60.0f));
  ImGui::TextColored(m_message.error ? ImVec4(1.0f, 0.5f, 0.4f, 1.0f) : ImVec4(0.6f, 0.9f, 0.6f, 1.0f), "%s",
                     m_message.text.c_str());
  ImGui::PopTextWrapPos();
  UiMap::value("message", m_message.text);
  ImGui::SameLine();
  if (ImGui::SmallButton("x")) m_message.text.clear();
  ImGui::End();
}

}  // namespace lightlab
