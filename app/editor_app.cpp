#include "editor_app.hpp"

// GLFW must not pull in its own GL header: render/gl.hpp provides the core-profile prototypes.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "accuracy.hpp"
#include "accuracy_panel.hpp"
#include "arcball.hpp"
#include "camera.hpp"
#include "commands.hpp"
#include "dialogs.hpp"
#include "edit_state.hpp"
#include "editor_files.hpp"
#include "error.hpp"
#include "gizmo.hpp"
#include "gl.hpp"
#include "gl_objects.hpp"
#include "gltf_export.hpp"
#include "gltf_loader.hpp"
#include "offscreen.hpp"
#include "orbit_camera.hpp"
#include "panels.hpp"
#include "png_io.hpp"
#include "probe.hpp"
#include "renderer.hpp"
#include "settings.hpp"
#include "viewport_input.hpp"

namespace lightlab {

namespace {

namespace fs = std::filesystem;

// The queue passes GLFW's codes through as ui/input_event.hpp's.
static_assert(kKeyA == GLFW_KEY_A && kKeyZ == GLFW_KEY_Z && kKey1 == GLFW_KEY_1 && kKey5 == GLFW_KEY_5);
static_assert(kKeyEscape == GLFW_KEY_ESCAPE && kKeyRight == GLFW_KEY_RIGHT && kKeyLeft == GLFW_KEY_LEFT &&
              kKeyDown == GLFW_KEY_DOWN && kKeyUp == GLFW_KEY_UP && kKeyF1 == GLFW_KEY_F1 &&
              kKeyF12 == GLFW_KEY_F12);
static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL);
static_assert(kMouseLeft == GLFW_MOUSE_BUTTON_LEFT && kMouseRight == GLFW_MOUSE_BUTTON_RIGHT &&
              kMouseMiddle == GLFW_MOUSE_BUTTON_MIDDLE);
static_assert(int(InputAction::Release) == GLFW_RELEASE && int(InputAction::Press) == GLFW_PRESS &&
              int(InputAction::Repeat) == GLFW_REPEAT);

using Clock = std::chrono::steady_clock;

/// A key release held back for ImGui until after the next NewFrame.
struct HeldRelease {
  int key = 0, scancode = 0, mods = 0;
};

// SIGINT/SIGTERM end the loop normally, so imgui.ini and the recent files are still written.
volatile std::sig_atomic_t g_stopRequested = 0;
extern "C" void requestStop(int) {
  g_stopRequested = 1;
  glfwPostEmptyEvent();
}

bool isModelPath(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext != ".json" && ext != ".png";
}

class Editor : public CommandHost {
 public:
  explicit Editor(const EditorOptions& options) : m_options(options) {}
  ~Editor();
  bool init();
  void run();

 private:
  // GLFW callbacks forward to ImGui's backend, then queue the event for the viewport.
  static Editor* self(GLFWwindow* w) { return static_cast<Editor*>(glfwGetWindowUserPointer(w)); }
  static void onMouseButton(GLFWwindow* w, int button, int action, int mods);
  static void onCursorPos(GLFWwindow* w, double x, double y);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onChar(GLFWwindow* w, unsigned int c);
  static void onFocus(GLFWwindow* w, int focused);
  static void onCursorEnter(GLFWwindow* w, int entered);
  static void onDrop(GLFWwindow* w, int count, const char** paths);
  static void onRefresh(GLFWwindow* w);
  static void onFramebufferSize(GLFWwindow* w, int, int);

  void frame();
  void processInput();
  void buildUi();
  void menuBar();

  // CommandHost: what the command table asks of the editor.
  void undo() override;
  void redo() override;
  bool canUndo() const override { return m_edits.canUndo(); }
  bool canRedo() const override { return m_edits.canRedo(); }
  void openModelDialog() override { m_openDialog.open("Open model", "Open", m_scene ? m_scene->source : ""); }
  void openModel(const std::string& source) override { loadModel(source); }
  std::vector<std::string> recentFiles() const override { return m_recent.items(); }
  void saveSetup() override;
  void saveSetupAs() override;
  void loadSetupDialog() override { m_loadDialog.open("Load light setup", "Load", m_settingsPath); }
  void exportDialog() override;
  void screenshot() override { m_shotRequested = true; }
  void frameModel() override { frameScene(); }
  void resetCamera() override;
  void closeDialogs() override;
  void quit() override { m_quit = true; }
  void sidebar();
  void dialogs();
  void messageOverlay();
  void updateFollowCamera();
  void updateProbe();
  void drawViewport();
  void accuracyWindow();
  void runAccuracy();

  // Actions; failures become a message and leave the editor as it was.
  bool loadModel(const std::string& source);
  bool loadSettings(const std::string& path);
  bool saveSettings(const std::string& path);
  void exportModel(const std::string& path);
  void takeScreenshot();
  void frameScene();
  void setMessage(const std::string& text, bool error);
  void addRecent(const std::string& path);

  ViewportRect viewportRect() const { return {{0.0f, m_menuHeight}, {m_viewportW, m_viewportH}}; }
  CameraMatrices camera() const;
  /// The viewport's size in framebuffer pixels (more than window pixels on a HiDPI screen).
  glm::ivec2 viewportPixels() const;
  ShadedMeshSource shadedSource();

  EditorOptions m_options;
  GLFWwindow* m_window = nullptr;
  bool m_imguiReady = false;
  std::string m_iniPath, m_recentPath;

  std::unique_ptr<Scene> m_scene;
  std::unique_ptr<Renderer> m_renderer;
  Settings m_settings;
  OrbitCamera m_orbit;
  EditSession m_edits;
  LightPanelState m_lightUi;
  ViewportInput m_input;
  std::vector<InputEvent> m_events;
  std::vector<int> m_pressedSinceFrame;
  std::vector<HeldRelease> m_deferredReleases;
  std::vector<std::string> m_drops;
  int m_framesToDraw = 3;

  float m_menuHeight = 19.0f, m_panelWidth = 360.0f;
  float m_viewportW = 1.0f, m_viewportH = 1.0f;

  EditorWindows m_windows;
  bool m_quit = false;
  PathDialog m_openDialog, m_loadDialog, m_saveDialog, m_exportDialog;
  ScreenshotOptions m_shot;
  bool m_shotRequested = false;
  RecentFiles m_recent;
  std::string m_settingsPath;
  std::string m_message;
  bool m_messageError = false;

  SurfaceHit m_hit;
  ProbeSample m_probe;
  glm::vec2 m_probeMouse{-1.0f};
  CameraSettings m_probeCamera;
  NormalSettings m_probeNormals;
  const Scene* m_probeScene = nullptr;

  // Accuracy & cost: measured on request, after the frame that shows "measuring..." is on screen.
  AccuracyPanelState m_accuracy;
  int m_accuracyWaitFrames = 0;
  Settings m_accuracySettings;
  std::string m_accuracySource;

  std::unique_ptr<OffscreenTarget> m_msaa;  ///< only while the settings ask for MSAA
  int m_maxSamples = 0;

  double m_frameMs = 0.0, m_normalsMs = 0.0;
  int m_maxShotSize = 4096;
  std::string m_glRenderer;
};

Editor::~Editor() {
  if (m_imguiReady) {
    m_recent.save(m_recentPath);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();  // also writes imgui.ini
  }
  m_renderer.reset();  // GL objects go while the context is alive
  m_msaa.reset();
  if (m_window) glfwDestroyWindow(m_window);
  glfwTerminate();
}

bool Editor::init() {
  glfwSetErrorCallback(
      [](int code, const char* text) { std::cerr << "lightlab: GLFW " << code << ": " << text << "\n"; });
  if (!glfwInit()) {
    std::cerr << "lightlab: error: cannot open a window (no display?). "
                 "Without one, use lightlab-render to write a PNG.\n";
    return false;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  // No multisampling of the window's own: the viewport's is the MSAA setting's (a multisampled
  // framebuffer, only while it asks for one), so "off" is off and costs what the Accuracy table says.
  glfwWindowHint(GLFW_SAMPLES, 0);
  m_window = glfwCreateWindow(m_options.width, m_options.height, "LightLab", nullptr, nullptr);
  if (!m_window) {
    std::cerr << "lightlab: error: cannot create an OpenGL 3.3 core window\n";
    return false;
  }
  glfwMakeContextCurrent(m_window);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(m_window, this);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  const fs::path config = editorConfigDir();
  m_iniPath = (config / "imgui.ini").string();
  m_recentPath = (config / "recent.txt").string();
  io.IniFilename = m_iniPath.c_str();
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  // We install our callbacks and forward to the backend ourselves, so the order is ours.
  ImGui_ImplGlfw_InitForOpenGL(m_window, false);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  m_imguiReady = true;
  glfwSetMouseButtonCallback(m_window, onMouseButton);
  glfwSetCursorPosCallback(m_window, onCursorPos);
  glfwSetScrollCallback(m_window, onScroll);
  glfwSetKeyCallback(m_window, onKey);
  glfwSetCharCallback(m_window, onChar);
  glfwSetWindowFocusCallback(m_window, onFocus);
  glfwSetCursorEnterCallback(m_window, onCursorEnter);
  glfwSetDropCallback(m_window, onDrop);
  glfwSetWindowRefreshCallback(m_window, onRefresh);
  glfwSetFramebufferSizeCallback(m_window, onFramebufferSize);
  glfwSetMonitorCallback(ImGui_ImplGlfw_MonitorCallback);

  m_recent.load(m_recentPath);
  m_renderer = std::make_unique<Renderer>();
  m_glRenderer = Renderer::glRendererName();
  m_maxShotSize = OffscreenTarget::maxSize();
  glGetIntegerv(GL_MAX_SAMPLES, &m_maxSamples);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  m_shot.folder = m_options.screenshotDir;

  if (!loadModel(m_options.model) && !m_scene) {
    const std::string failed = m_message;
    loadModel("builtin:pyramid");
    m_message = failed + " (showing the built-in pyramid)";  // already on stderr
    m_messageError = true;
  }
  if (!m_options.settingsFile.empty()) {
    if (loadSettings(m_options.settingsFile)) m_settingsPath = m_options.settingsFile;
  }
  m_edits.reset(m_settings, m_lightUi.followCamera);
  return true;
}

// ---- callbacks --------------------------------------------------------------------------------

void Editor::onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
  Editor* e = self(w);
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  InputEvent ev{InputEvent::Button};
  ev.button = button;
  ev.action = InputAction(action);
  ev.mods = mods;
  ev.x = x;
  ev.y = y;
  ev.time = glfwGetTime();
  e->m_events.push_back(ev);
  e->m_framesToDraw = 3;
}

void Editor::onCursorPos(GLFWwindow* w, double x, double y) {
  Editor* e = self(w);
  InputEvent ev{InputEvent::Move};
  ev.x = x;
  ev.y = y;
  if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
    ev.mods = kModShift;
  e->m_events.push_back(ev);
  e->m_framesToDraw = 3;
}

void Editor::onScroll(GLFWwindow* w, double dx, double dy) {
  ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
  InputEvent ev{InputEvent::Scroll};
  ev.x = dx;
  ev.y = dy;
  self(w)->m_events.push_back(ev);
  self(w)->m_framesToDraw = 3;
}

void Editor::onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  Editor* e = self(w);
  // ImGui 1.86 samples key state once per frame, so a tap that goes down and up between two frames
  // (fast typists, xdotool) would never reach it: hold such a release until after the next NewFrame.
  auto& pressed = e->m_pressedSinceFrame;
  if (action == GLFW_RELEASE && std::find(pressed.begin(), pressed.end(), key) != pressed.end()) {
    e->m_deferredReleases.push_back({key, scancode, mods});
  } else {
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  }
  if (action == GLFW_PRESS) pressed.push_back(key);
  InputEvent ev{InputEvent::Key};
  ev.key = key;
  // Letters by what the layout prints on the key, so Z is Z on a German keyboard too.
  if (const char* name = glfwGetKeyName(key, scancode)) {
    if (name[0] >= 'a' && name[0] <= 'z' && name[1] == '\0') ev.key = GLFW_KEY_A + (name[0] - 'a');
  }
  ev.action = InputAction(action);
  ev.mods = mods;
  self(w)->m_events.push_back(ev);
  self(w)->m_framesToDraw = 3;
}

void Editor::onChar(GLFWwindow* w, unsigned int c) {
  ImGui_ImplGlfw_CharCallback(w, c);
  self(w)->m_framesToDraw = 3;
}

void Editor::onFocus(GLFWwindow* w, int focused) {
  ImGui_ImplGlfw_WindowFocusCallback(w, focused);
  self(w)->m_framesToDraw = 3;
}

void Editor::onCursorEnter(GLFWwindow* w, int entered) {
  ImGui_ImplGlfw_CursorEnterCallback(w, entered);
  self(w)->m_framesToDraw = 3;
}

void Editor::onDrop(GLFWwindow* w, int count, const char** paths) {
  for (int i = 0; i < count; ++i) self(w)->m_drops.emplace_back(paths[i]);
  self(w)->m_framesToDraw = 3;
}

void Editor::onRefresh(GLFWwindow* w) {
  self(w)->m_framesToDraw = std::max(self(w)->m_framesToDraw, 1);
}

void Editor::onFramebufferSize(GLFWwindow* w, int, int) {
  self(w)->m_framesToDraw = 3;
}

// ---- the loop ---------------------------------------------------------------------------------

void Editor::run() {
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  while (!glfwWindowShouldClose(m_window) && !m_quit && !g_stopRequested) {
    if (m_framesToDraw > 0) {
      glfwPollEvents();
    } else if (ImGui::GetIO().WantTextInput) {
      // A text field is being edited: wake twice a second for its cursor blink, nothing more.
      glfwWaitEventsTimeout(0.5);
      m_framesToDraw = std::max(m_framesToDraw, 1);
    } else {
      glfwWaitEvents();  // idle: sleep until input
    }
    if (m_framesToDraw <= 0) continue;
    --m_framesToDraw;
    try {
      frame();
    } catch (const std::exception& e) {
      // The editor keeps running: whatever failed is reported and the next frame starts clean.
      setMessage(e.what(), true);
      if (ImGui::GetCurrentContext() && ImGui::GetFrameCount() > 0) ImGui::EndFrame();
    }
  }
}

void Editor::frame() {
  const auto start = Clock::now();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  m_pressedSinceFrame.clear();
  for (const HeldRelease& r : m_deferredReleases)
    ImGui_ImplGlfw_KeyCallback(m_window, r.key, r.scancode, GLFW_RELEASE, r.mods);
  if (!m_deferredReleases.empty()) m_framesToDraw = std::max(m_framesToDraw, 2);
  m_deferredReleases.clear();

  const std::vector<std::string> drops = std::move(m_drops);
  m_drops.clear();
  bool modelDropped = false;
  for (const std::string& path : drops) {
    if (isModelPath(path)) {
      if (!modelDropped) modelDropped = loadModel(path) || true;
    } else {
      loadSettings(path);
    }
  }

  const Settings before = m_settings;
  processInput();
  buildUi();
  updateFollowCamera();
  m_settings.camera = m_orbit.toSettings();
  updateProbe();
  if (m_settings != before) m_framesToDraw = std::max(m_framesToDraw, 2);

  if (m_shotRequested) {
    m_shotRequested = false;
    takeScreenshot();
  }
  drawViewport();
  ImGui::Render();
  int fbW = 0, fbH = 0;
  glfwGetFramebufferSize(m_window, &fbW, &fbH);
  glViewport(0, 0, fbW, fbH);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(m_window);
  if (m_accuracy.measuring) {
    // Synchronous (about half a second on llvmpipe), once "measuring..." has been presented.
    if (m_accuracyWaitFrames > 0) {
      --m_accuracyWaitFrames;
    } else {
      runAccuracy();
    }
    m_framesToDraw = std::max(m_framesToDraw, 2);
  }

  // One undo step per finished edit: commit only once no widget or gizmo drag is in progress.
  m_edits.endFrame(m_settings, m_lightUi.followCamera,
                   ImGui::IsAnyItemActive() || m_input.gizmo().dragging() || m_lightUi.xyzWasActive);
  m_frameMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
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
  const std::vector<InputEvent> events = std::move(m_events);
  m_events.clear();
  CommandContext commands{m_settings, m_lightUi, m_windows, *this};
  ViewportTarget viewport{m_orbit,        m_settings.light.direction, m_scene ? m_scene->bounds : Bounds{},
                          viewportRect(), io.WantCaptureMouse,        nullptr};
  if (m_scene) {
    viewport.pick = [this](const Ray& ray, glm::vec3& point) {
      const SurfaceHit hit = pickSurface(ray, *m_scene, shadedSource());
      point = hit.position;
      return hit.hit;
    };
  }
  for (const InputEvent& e : events) {
    if (e.kind != InputEvent::Key) {
      m_input.handle(e, viewport);
    } else if (!io.WantCaptureKeyboard && dispatchKey(commands, e)) {
      // Each key press is its own undo step, even when several arrive within one frame.
      if (!m_input.dragging() && !ImGui::IsAnyItemActive())
        m_edits.commit(m_settings, m_lightUi.followCamera);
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
    const CameraMatrices cam = camera();
    const Ray ray =
        pixelRay(cam.view, cam.proj, mouse - viewportRect().origin + glm::vec2(0.5f), viewportRect().size);
    m_hit = pickSurface(ray, *m_scene, shadedSource());
    m_probeMouse = mouse;
    m_probeCamera = m_settings.camera;
    m_probeNormals = m_settings.normals;
    m_probeScene = m_scene.get();
  }
  m_probe =
      m_hit.hit
          ? probeSurface(m_hit, *m_scene,
                         m_renderer->shadedMesh(m_scene->instances[m_hit.instance].mesh, m_settings.normals),
                         m_settings)
          : ProbeSample{};
}

glm::ivec2 Editor::viewportPixels() const {
  int fbW = 0, fbH = 0, winW = 0, winH = 0;
  glfwGetFramebufferSize(m_window, &fbW, &fbH);
  glfwGetWindowSize(m_window, &winW, &winH);
  const float sx = winW > 0 ? float(fbW) / float(winW) : 1.0f,
              sy = winH > 0 ? float(fbH) / float(winH) : 1.0f;
  return {std::max(1, int(std::lround(m_viewportW * sx))), std::max(1, int(std::lround(m_viewportH * sy)))};
}

void Editor::drawViewport() {
  int fbW = 0, fbH = 0;
  glfwGetFramebufferSize(m_window, &fbW, &fbH);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbW, fbH);
  glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The viewport is the window's bottom-left part left of the sidebar and under the menu bar,
  // which is exactly where the renderer's glViewport(0, 0, w, h) puts it.
  const glm::ivec2 size = viewportPixels();
  const int samples = m_settings.output.msaa <= 1 ? 0 : std::min(m_settings.output.msaa, m_maxSamples);
  if (samples <= 1) {
    m_msaa.reset();
  } else if (!m_msaa || m_msaa->width() != size.x || m_msaa->height() != size.y ||
             m_msaa->samples() != samples) {
    try {
      m_msaa.reset();
      m_msaa = std::make_unique<OffscreenTarget>(size.x, size.y, samples);
    } catch (const std::exception& e) {
      setMessage("MSAA " + std::to_string(samples) + "x: " + e.what() + "; drawing without it", true);
    }
  }
  try {
    Settings s = m_settings;
    s.output.background.a = 1.0f;
    if (m_msaa) m_msaa->bind();
    m_renderer->draw(s, size.x, size.y);
    if (m_msaa) m_msaa->blitTo(0);
    if (m_renderer->stats().normalsRecomputed) m_normalsMs = m_renderer->stats().normalsMs;
  } catch (const std::exception& e) {
    setMessage(e.what(), true);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// ---- UI ---------------------------------------------------------------------------------------

void Editor::buildUi() {
  menuBar();
  int winW = 0, winH = 0;
  glfwGetWindowSize(m_window, &winW, &winH);
  sidebar();
  m_viewportW = std::max(1.0f, float(winW) - m_panelWidth);
  m_viewportH = std::max(1.0f, float(winH) - m_menuHeight);

  // The gizmo over the scene, under every window.
  if (m_scene) {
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
      std::snprintf(buf, sizeof buf, "az %.0f  el %.0f", a.azimuthDeg, a.elevationDeg);
      dl->AddText(ImVec2(layout.handle.x + 16.0f, layout.handle.y - 20.0f), IM_COL32(255, 240, 200, 255),
                  buf);
    }
    if (m_windows.probe && m_probe.valid) {
      const ImVec2 m(m_input.mouse().x, m_input.mouse().y);
      dl->AddCircle(m, 6.0f, IM_COL32(255, 255, 255, 200), 16, 1.5f);
      dl->AddCircle(m, 7.5f, IM_COL32(0, 0, 0, 160), 16, 1.0f);
    }
  }
  dialogs();
  helpWindow(&m_windows.help);
  accuracyWindow();
  if (m_windows.probe) {
    ImGui::SetNextWindowPos(ImVec2(12.0f, m_menuHeight + 12.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(360.0f, 0.0f), ImVec2(360.0f, 1e6f));
    if (ImGui::Begin("Pixel probe", &m_windows.probe, ImGuiWindowFlags_AlwaysAutoResize))
      probeContents(m_probe, m_settings);
    ImGui::End();
  }
  messageOverlay();
}

void Editor::accuracyWindow() {
  if (!m_windows.accuracy) return;
  m_accuracy.stale = m_accuracy.hasReport &&
                     (!m_scene || m_scene->source != m_accuracySource || m_settings != m_accuracySettings);
  ImGui::SetNextWindowPos(ImVec2(12.0f, m_menuHeight + 12.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Accuracy & cost", &m_windows.accuracy, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (accuracyContents(m_accuracy, m_settings) && m_scene) {
      m_accuracy.measuring = true;
      m_accuracyWaitFrames = 1;
    }
  }
  ImGui::End();
}

void Editor::runAccuracy() {
  m_accuracy.measuring = false;
  if (!m_scene) return;
  try {
    AccuracyOptions options;
    const glm::ivec2 pixels = viewportPixels();
    const glm::ivec2 size = accuracyRenderSize(pixels.x, pixels.y);
    options.width = size.x;
    options.height = size.y;
    m_accuracy.report = measureAccuracy(*m_scene, m_settings, options);
    m_accuracy.hasReport = true;
    m_accuracy.stale = false;
    m_accuracySettings = m_settings;
    m_accuracySource = m_scene->source;
  } catch (const std::exception& e) {
    setMessage(std::string("Accuracy & cost: ") + e.what(), true);
  }
}

void Editor::menuBar() {
  CommandContext context{m_settings, m_lightUi, m_windows, *this};
  const std::string label =
      m_scene ? m_scene->source + (m_settingsPath.empty() ? "" : "   |   " + m_settingsPath) : "";
  const float height = commandMenuBar(context, label);
  if (height > 0.0f) m_menuHeight = height;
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
  int winW = 0, winH = 0;
  glfwGetWindowSize(m_window, &winW, &winH);
  const float h = std::max(100.0f, float(winH) - m_menuHeight);
  // Anchored to the right edge; its width is the user's (resizable, kept in imgui.ini).
  ImGui::SetNextWindowPos(ImVec2(float(winW), m_menuHeight), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(360.0f, h), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(280.0f, h), ImVec2(std::max(280.0f, float(winW) * 0.6f), h));
  ImGui::Begin("Light", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  m_panelWidth = ImGui::GetWindowWidth();
  const glm::mat3 viewRot = glm::mat3(camera().view);
  if (ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen))
    lightPanel(m_settings, m_lightUi, viewRot);
  if (ImGui::CollapsingHeader("Normals", ImGuiTreeNodeFlags_DefaultOpen)) normalsPanel(m_settings);
  if (ImGui::CollapsingHeader("Shading and view", ImGuiTreeNodeFlags_DefaultOpen)) shadingPanel(m_settings);
  if (ImGui::CollapsingHeader("Pixel probe")) {
    ImGui::Checkbox("Probe the pixel under the mouse (P)", &m_windows.probe);
  }
  if (ImGui::CollapsingHeader("Accuracy & cost", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(m_accuracy.measuring || !m_scene);
    if (ImGui::Button("Measure##sidebar")) {
      m_accuracy.measuring = true;
      m_accuracyWaitFrames = 1;
      m_windows.accuracy = true;
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox("Show the table", &m_windows.accuracy);
    ImGui::TextDisabled("%s", m_accuracy.measuring   ? "measuring..."
                              : m_accuracy.hasReport ? "each option's error and cost, measured"
                                                     : "error and cost of each accuracy option");
  }
  // The stats line sits at the bottom of the panel.
  const float lineH = ImGui::GetTextLineHeightWithSpacing() * 2.0f + 8.0f;
  if (ImGui::GetCursorPosY() < ImGui::GetWindowHeight() - lineH)
    ImGui::SetCursorPosY(ImGui::GetWindowHeight() - lineH);
  ImGui::Separator();
  const std::size_t tris = m_scene ? m_scene->triangleCount() : 0;
  ImGui::TextDisabled("frame %.1f ms | %zu tris | normals %.2f ms", m_frameMs, tris, m_normalsMs);
  ImGui::TextDisabled("%s", m_glRenderer.c_str());
  ImGui::End();
}

void Editor::dialogs() {
  std::string path;
  if (m_openDialog.draw(&m_recent.items(), path)) loadModel(path);
  if (m_loadDialog.draw(nullptr, path)) {
    if (loadSettings(path)) m_settingsPath = path;
  }
  if (m_saveDialog.draw(nullptr, path)) {
    if (saveSettings(path)) m_settingsPath = path;
  }
  if (m_exportDialog.draw(nullptr, path)) exportModel(path);
  if (screenshotDialog(&m_windows.screenshotOptions, m_shot, m_maxShotSize, int(m_viewportW),
                       int(m_viewportH)))
    m_shotRequested = true;
}

void Editor::messageOverlay() {
  if (m_message.empty()) return;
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
  ImGui::SameLine();
  if (ImGui::SmallButton("x")) m_message.clear();
  ImGui::End();
}

// ---- actions ----------------------------------------------------------------------------------

void Editor::setMessage(const std::string& text, bool error) {
  m_message = text;
  m_messageError = error;
  if (error) std::cerr << "lightlab: error: " << text << "\n";
  m_framesToDraw = std::max(m_framesToDraw, 2);
}

void Editor::addRecent(const std::string& path) {
  m_recent.add(path);
  m_recent.save(m_recentPath);
}

bool Editor::loadModel(const std::string& source) {
  try {
    auto scene = std::make_unique<Scene>(loadScene(source));
    m_renderer->setScene(scene.get());
    m_scene = std::move(scene);
    m_hit = {};
    m_probe = {};
    m_probeScene = nullptr;
    frameScene();
    addRecent(source);
    glfwSetWindowTitle(m_window, ("LightLab - " + source).c_str());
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

void Editor::frameScene() {
  if (!m_scene) return;
  m_orbit.frame(m_scene->bounds, m_viewportW / std::max(m_viewportH, 1.0f));
}

void Editor::undo() {
  m_edits.undo(m_settings, m_lightUi.followCamera);
}

void Editor::redo() {
  m_edits.redo(m_settings, m_lightUi.followCamera);
}

}  // namespace

int runEditor(const EditorOptions& options) {
  Editor editor(options);
  if (!editor.init()) return 1;
  editor.run();
  return 0;
}

}  // namespace lightlab
