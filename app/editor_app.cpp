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
#include "dialogs.hpp"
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
#include "undo_history.hpp"

namespace lightlab {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// One undoable step: the settings minus the camera (views are not edits), plus the light's
/// attachment to the camera.
struct EditState {
  Settings settings;
  bool followCamera = false;
  glm::vec3 lightInView{0.0f, 0.0f, -1.0f};
  bool operator==(const EditState& o) const {
    Settings a = settings, b = o.settings;
    a.camera = b.camera;
    if (followCamera && o.followCamera) {
      // Following, the world direction moves with every orbit; the edit is the view-space one.
      a.light.direction = b.light.direction;
      if (lightInView != o.lightInView) return false;
    }
    return followCamera == o.followCamera && a == b;
  }
};

/// Input as it arrived, replayed after ImGui's NewFrame so its capture flags are current.
struct InputEvent {
  enum Kind { Button, Move, Scroll, Key } kind;
  int button = 0, action = 0, mods = 0, key = 0, scancode = 0;
  double x = 0.0, y = 0.0;
};

enum class DragMode { None, Orbit, Pan, Light };

/// The viewport's multisampled framebuffer and the single-sample one it resolves into before the
/// blit to the window (a resolve blit between buffers of different formats is not allowed everywhere).
struct ViewportMsaa {
  ViewportMsaa(int w, int h, int s) : width(w), height(h), samples(s) {
    glBindRenderbuffer(GL_RENDERBUFFER, color.id());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, depth.id());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT24, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, resolveColor.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
    complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor.id());
    complete = complete && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  int width, height, samples;
  bool complete = false;
  gl::Framebuffer fbo, resolveFbo;
  gl::Renderbuffer color, depth, resolveColor;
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

class Editor {
 public:
  explicit Editor(const EditorOptions& options) : m_options(options), m_history(EditState{}) {}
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
  void handleKey(const InputEvent& e);
  void buildUi();
  void menuBar();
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
  void undo();
  void redo();
  void setMessage(const std::string& text, bool error);
  void addRecent(const std::string& path);

  EditState editState() const { return {m_settings, m_lightUi.followCamera, m_lightInView}; }
  void applyEditState(const EditState& s);
  glm::vec2 viewportSize() const { return {m_viewportW, m_viewportH}; }
  glm::vec2 viewportOrigin() const { return {0.0f, m_menuHeight}; }
  bool inViewport(glm::vec2 p) const {
    return p.x >= 0.0f && p.y >= m_menuHeight && p.x < m_viewportW && p.y < m_menuHeight + m_viewportH;
  }
  CameraMatrices camera() const;
  ShadedMeshSource shadedSource();

  EditorOptions m_options;
  GLFWwindow* m_window = nullptr;
  bool m_imguiReady = false;
  std::string m_iniPath, m_recentPath;

  std::unique_ptr<Scene> m_scene;
  std::unique_ptr<Renderer> m_renderer;
  Settings m_settings;
  OrbitCamera m_orbit;
  UndoHistory<EditState> m_history;
  LightPanelState m_lightUi;
  glm::vec3 m_lightInView{0.0f, 0.0f, -1.0f};
  glm::vec3 m_lastFollowDir{0.0f};
  bool m_wasFollowing = false;
  bool m_followRestored = false;

  LightGizmo m_gizmo;
  GizmoLayout m_layout;
  DragMode m_drag = DragMode::None;
  glm::vec2 m_mouse{-1.0f}, m_lastPress{-100.0f};
  double m_lastPressTime = -1.0;
  std::vector<InputEvent> m_events;
  std::vector<int> m_pressedSinceFrame;
  std::vector<InputEvent> m_deferredReleases;
  std::vector<std::string> m_drops;
  int m_framesToDraw = 3;

  float m_menuHeight = 19.0f, m_panelWidth = 360.0f;
  float m_viewportW = 1.0f, m_viewportH = 1.0f;

  bool m_showHelp = false, m_showProbe = false, m_showScreenshot = false, m_quit = false;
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
  bool m_showAccuracy = false;
  AccuracyPanelState m_accuracy;
  int m_accuracyWaitFrames = 0;
  Settings m_accuracySettings;
  std::string m_accuracySource;

  std::unique_ptr<ViewportMsaa> m_msaa;  ///< only while the settings ask for MSAA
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
  m_history.reset(editState());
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
  ev.action = action;
  ev.mods = mods;
  ev.x = x;
  ev.y = y;
  e->m_events.push_back(ev);
  e->m_framesToDraw = 3;
}

void Editor::onCursorPos(GLFWwindow* w, double x, double y) {
  Editor* e = self(w);
  InputEvent ev{InputEvent::Move};
  ev.x = x;
  ev.y = y;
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
    InputEvent release{InputEvent::Key};
    release.key = key;
    release.scancode = scancode;
    release.action = action;
    release.mods = mods;
    e->m_deferredReleases.push_back(release);
  } else {
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  }
  if (action == GLFW_PRESS) pressed.push_back(key);
  InputEvent ev{InputEvent::Key};
  ev.key = key;
  ev.scancode = scancode;
  ev.action = action;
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
  for (const InputEvent& r : m_deferredReleases)
    ImGui_ImplGlfw_KeyCallback(m_window, r.key, r.scancode, r.action, r.mods);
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
  if (!ImGui::IsAnyItemActive() && !m_gizmo.dragging() && !m_lightUi.xyzWasActive)
    m_history.commit(editState());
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
  const float radius = m_scene ? m_scene->bounds.radius() : 1.0f;
  for (const InputEvent& e : events) {
    const glm::vec2 p(float(e.x), float(e.y));
    switch (e.kind) {
      case InputEvent::Button: {
        if (e.action == GLFW_PRESS) {
          if (m_drag != DragMode::None || io.WantCaptureMouse || !inViewport(p)) break;
          m_mouse = p;
          if (e.button == GLFW_MOUSE_BUTTON_LEFT) {
            const CameraMatrices cam = camera();
            m_layout = layoutGizmo(cam.view, cam.proj, viewportOrigin(), viewportSize(),
                                   m_scene ? m_scene->bounds : Bounds{}, m_settings.light.direction);
            const bool onHandle = m_gizmo.overHandle(m_layout, p);
            if (onHandle || (e.mods & GLFW_MOD_CONTROL)) {
              m_gizmo.begin(m_layout, p, m_settings.light.direction, onHandle);
              m_drag = DragMode::Light;
              break;
            }
            const double now = glfwGetTime();
            const bool doubleClick = now - m_lastPressTime < 0.35 && glm::length(p - m_lastPress) < 6.0f;
            m_lastPressTime = doubleClick ? -1.0 : now;
            m_lastPress = p;
            if (doubleClick && m_scene) {
              const Ray ray = pixelRay(cam.view, cam.proj, p - viewportOrigin(), viewportSize());
              const SurfaceHit hit = pickSurface(ray, *m_scene, shadedSource());
              if (hit.hit) m_orbit.retarget(hit.position);
              break;
            }
            m_drag = DragMode::Orbit;
          } else if (e.button == GLFW_MOUSE_BUTTON_RIGHT || e.button == GLFW_MOUSE_BUTTON_MIDDLE) {
            m_drag = DragMode::Pan;
          }
        } else if (e.action == GLFW_RELEASE) {
          if (m_drag == DragMode::Light) m_gizmo.end();
          m_drag = DragMode::None;
        }
        break;
      }
      case InputEvent::Move: {
        const glm::vec2 d = p - m_mouse;
        if (m_drag == DragMode::Orbit) {
          m_orbit.orbit(d.x, d.y);
        } else if (m_drag == DragMode::Pan) {
          m_orbit.pan(d.x, d.y, m_viewportH);
        } else if (m_drag == DragMode::Light) {
          const bool snap = glfwGetKey(m_window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                            glfwGetKey(m_window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
          m_settings.light.direction = m_gizmo.drag(p, snap);
        }
        m_mouse = p;
        break;
      }
      case InputEvent::Scroll:
        if (!io.WantCaptureMouse && inViewport(m_mouse))
          m_orbit.zoom(float(e.y), minOrbitDistance(radius), maxOrbitDistance(radius));
        break;
      case InputEvent::Key:
        if (e.action != GLFW_RELEASE && !io.WantCaptureKeyboard) {
          handleKey(e);
          // Each key press is its own undo step, even when several arrive within one frame.
          if (m_drag == DragMode::None && !ImGui::IsAnyItemActive()) m_history.commit(editState());
        }
        break;
    }
  }
}

void Editor::handleKey(const InputEvent& e) {
  const bool ctrl = e.mods & GLFW_MOD_CONTROL, shift = e.mods & GLFW_MOD_SHIFT;
  const bool repeat = e.action == GLFW_REPEAT;
  // Letters by what the layout prints on the key, so Z is Z on a German keyboard too.
  int key = e.key;
  if (const char* name = glfwGetKeyName(e.key, e.scancode)) {
    if (name[0] >= 'a' && name[0] <= 'z' && name[1] == '\0') key = GLFW_KEY_A + (name[0] - 'a');
  }
  DirectionalLight& light = m_settings.light;
  if (ctrl) {
    if (key == GLFW_KEY_Z && !shift)
      undo();
    else if ((key == GLFW_KEY_Z && shift) || key == GLFW_KEY_Y)
      redo();
    else if (repeat)
      return;
    else if (key == GLFW_KEY_O)
      m_openDialog.open("Open model", "Open", m_scene ? m_scene->source : "");
    else if (key == GLFW_KEY_S && (shift || m_settingsPath.empty()))
      m_saveDialog.open("Save light setup", "Save", m_settingsPath.empty() ? "light.json" : m_settingsPath);
    else if (key == GLFW_KEY_S)
      saveSettings(m_settingsPath);
    else if (key == GLFW_KEY_L)
      m_loadDialog.open("Load light setup", "Load", m_settingsPath);
    else if (key == GLFW_KEY_E)
      m_exportDialog.open("Export glTF", "Export", modelStem(m_scene ? m_scene->source : "") + "_lit.glb");
    else if (key == GLFW_KEY_F12)
      m_showScreenshot = true;
    else if (key == GLFW_KEY_Q)
      m_quit = true;
    return;
  }
  const float step = 15.0f;
  switch (key) {
    case GLFW_KEY_A:
      light.ambientIntensity = stepIntensity(light.ambientIntensity, kIntensityStep, kAmbientMax);
      break;
    case GLFW_KEY_S:
      light.ambientIntensity = stepIntensity(light.ambientIntensity, -kIntensityStep, kAmbientMax);
      break;
    case GLFW_KEY_Z:
      light.diffuseIntensity = stepIntensity(light.diffuseIntensity, kIntensityStep, kDiffuseMax);
      break;
    case GLFW_KEY_X:
      light.diffuseIntensity = stepIntensity(light.diffuseIntensity, -kIntensityStep, kDiffuseMax);
      break;
    case GLFW_KEY_LEFT:
    case GLFW_KEY_RIGHT:
    case GLFW_KEY_UP:
    case GLFW_KEY_DOWN: {
      AzimuthElevation a = toAzimuthElevation(light.direction, m_lightUi.azimuthDeg);
      const float s = shift ? 1.0f : step;
      if (key == GLFW_KEY_LEFT) a.azimuthDeg -= s;
      if (key == GLFW_KEY_RIGHT) a.azimuthDeg += s;
      if (key == GLFW_KEY_UP) a.elevationDeg = std::min(90.0f, a.elevationDeg + s);
      if (key == GLFW_KEY_DOWN) a.elevationDeg = std::max(-90.0f, a.elevationDeg - s);
      light.direction = fromAzimuthElevation(a);
      m_lightUi.azimuthDeg = a.azimuthDeg;
      break;
    }
    default:
      if (repeat) return;
      switch (key) {
        case GLFW_KEY_F:
          frameScene();
          break;
        case GLFW_KEY_N:
          m_settings.normals.mode =
              m_settings.normals.mode == NormalMode::Face ? NormalMode::Vertex : NormalMode::Face;
          break;
        case GLFW_KEY_G:
          m_settings.shading = m_settings.shading == Shading::Fragment ? Shading::Vertex : Shading::Fragment;
          break;
        case GLFW_KEY_W:
          m_settings.arrows.show = !m_settings.arrows.show;
          break;
        case GLFW_KEY_V:
          m_settings.view = ViewMode((int(m_settings.view) + 1) % 5);
          break;
        case GLFW_KEY_1:
          m_settings.view = ViewMode::Combined;
          break;
        case GLFW_KEY_2:
          m_settings.view = ViewMode::Ambient;
          break;
        case GLFW_KEY_3:
          m_settings.view = ViewMode::Diffuse;
          break;
        case GLFW_KEY_4:
          m_settings.view = ViewMode::Cosine;
          break;
        case GLFW_KEY_5:
          m_settings.view = ViewMode::Normals;
          break;
        case GLFW_KEY_L:
          m_lightUi.followCamera = !m_lightUi.followCamera;
          break;
        case GLFW_KEY_P:
          m_showProbe = !m_showProbe;
          break;
        case GLFW_KEY_H:
        case GLFW_KEY_F1:
          m_showHelp = !m_showHelp;
          break;
        case GLFW_KEY_F12:
          m_shotRequested = true;
          break;
        case GLFW_KEY_ESCAPE:
          m_openDialog.close();
          m_loadDialog.close();
          m_saveDialog.close();
          m_exportDialog.close();
          m_showScreenshot = false;
          break;
        default:
          break;
      }
  }
}

void Editor::updateFollowCamera() {
  const glm::mat3 viewRot = glm::mat3(camera().view);
  if (!m_lightUi.followCamera) {
    m_wasFollowing = false;
    return;
  }
  // A direction edited since the last frame (or the toggle itself) sets the view-space light;
  // after that the world direction is derived from the camera.
  const bool edited = !m_wasFollowing || m_settings.light.direction != m_lastFollowDir;
  if (edited && !m_followRestored) m_lightInView = viewRot * m_settings.light.direction;
  m_followRestored = false;
  glm::vec3 dir;
  if (normalizedDirection(glm::transpose(viewRot) * m_lightInView, dir)) m_settings.light.direction = dir;
  m_lastFollowDir = m_settings.light.direction;
  m_wasFollowing = true;
}

void Editor::updateProbe() {
  if (!m_showProbe || !m_scene || m_drag != DragMode::None) return;
  const bool over = inViewport(m_mouse) && !ImGui::GetIO().WantCaptureMouse;
  if (!over) {
    m_hit = {};
    m_probe = {};
    return;
  }
  // Cast only when what decides the hit changed; the light alone only re-evaluates the shading.
  if (m_mouse != m_probeMouse || !(m_settings.camera == m_probeCamera) ||
      m_settings.normals != m_probeNormals || m_probeScene != m_scene.get()) {
    const CameraMatrices cam = camera();
    const Ray ray =
        pixelRay(cam.view, cam.proj, m_mouse - viewportOrigin() + glm::vec2(0.5f), viewportSize());
    m_hit = pickSurface(ray, *m_scene, shadedSource());
    m_probeMouse = m_mouse;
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

void Editor::drawViewport() {
  int fbW = 0, fbH = 0, winW = 0, winH = 0;
  glfwGetFramebufferSize(m_window, &fbW, &fbH);
  glfwGetWindowSize(m_window, &winW, &winH);
  const float sx = winW > 0 ? float(fbW) / float(winW) : 1.0f,
              sy = winH > 0 ? float(fbH) / float(winH) : 1.0f;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbW, fbH);
  glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The viewport is the window's bottom-left part left of the sidebar and under the menu bar,
  // which is exactly where the renderer's glViewport(0, 0, w, h) puts it.
  const int w = std::max(1, int(std::lround(m_viewportW * sx))),
            h = std::max(1, int(std::lround(m_viewportH * sy)));
  const int samples = m_settings.output.msaa <= 1 ? 0 : std::min(m_settings.output.msaa, m_maxSamples);
  if (samples <= 1) {
    m_msaa.reset();
  } else if (!m_msaa || m_msaa->width != w || m_msaa->height != h || m_msaa->samples != samples) {
    m_msaa = std::make_unique<ViewportMsaa>(w, h, samples);
    if (!m_msaa->complete) {
      m_msaa.reset();
      setMessage("MSAA " + std::to_string(samples) + "x: the framebuffer is incomplete; drawing without it",
                 true);
    }
  }
  try {
    Settings s = m_settings;
    s.output.background.a = 1.0f;
    if (m_msaa) glBindFramebuffer(GL_FRAMEBUFFER, m_msaa->fbo.id());
    m_renderer->draw(s, w, h);
    if (m_msaa) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, m_msaa->fbo.id());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_msaa->resolveFbo.id());
      glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, m_msaa->resolveFbo.id());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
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
    const GizmoLayout layout = m_gizmo.dragging()
                                   ? layoutGizmo(cam.view, cam.proj, viewportOrigin(), viewportSize(),
                                                 m_scene->bounds, m_settings.light.direction)
                                   : layoutGizmo(cam.view, cam.proj, viewportOrigin(), viewportSize(),
                                                 m_scene->bounds, m_settings.light.direction);
    const bool hot =
        m_drag == DragMode::None && !ImGui::GetIO().WantCaptureMouse && m_gizmo.overHandle(layout, m_mouse);
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    m_gizmo.draw(dl, layout, hot);
    if (m_gizmo.dragging()) {
      const AzimuthElevation a = toAzimuthElevation(m_settings.light.direction, m_lightUi.azimuthDeg);
      char buf[64];
      std::snprintf(buf, sizeof buf, "az %.0f  el %.0f", a.azimuthDeg, a.elevationDeg);
      dl->AddText(ImVec2(layout.handle.x + 16.0f, layout.handle.y - 20.0f), IM_COL32(255, 240, 200, 255),
                  buf);
    }
    if (m_showProbe && m_probe.valid) {
      const ImVec2 m(m_mouse.x, m_mouse.y);
      dl->AddCircle(m, 6.0f, IM_COL32(255, 255, 255, 200), 16, 1.5f);
      dl->AddCircle(m, 7.5f, IM_COL32(0, 0, 0, 160), 16, 1.0f);
    }
  }
  dialogs();
  helpWindow(&m_showHelp);
  accuracyWindow();
  if (m_showProbe) {
    ImGui::SetNextWindowPos(ImVec2(12.0f, m_menuHeight + 12.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(360.0f, 0.0f), ImVec2(360.0f, 1e6f));
    if (ImGui::Begin("Pixel probe", &m_showProbe, ImGuiWindowFlags_AlwaysAutoResize))
      probeContents(m_probe, m_settings);
    ImGui::End();
  }
  messageOverlay();
}

void Editor::accuracyWindow() {
  if (!m_showAccuracy) return;
  m_accuracy.stale = m_accuracy.hasReport &&
                     (!m_scene || m_scene->source != m_accuracySource || m_settings != m_accuracySettings);
  ImGui::SetNextWindowPos(ImVec2(12.0f, m_menuHeight + 12.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Accuracy & cost", &m_showAccuracy, ImGuiWindowFlags_AlwaysAutoResize)) {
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
    int fbW = 0, fbH = 0, winW = 0, winH = 0;
    glfwGetFramebufferSize(m_window, &fbW, &fbH);
    glfwGetWindowSize(m_window, &winW, &winH);
    const float sx = winW > 0 ? float(fbW) / float(winW) : 1.0f,
                sy = winH > 0 ? float(fbH) / float(winH) : 1.0f;
    AccuracyOptions options;
    const glm::ivec2 size =
        accuracyRenderSize(int(std::lround(m_viewportW * sx)), int(std::lround(m_viewportH * sy)));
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
  if (!ImGui::BeginMainMenuBar()) return;
  m_menuHeight = ImGui::GetWindowSize().y;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open model...", "Ctrl+O"))
      m_openDialog.open("Open model", "Open", m_scene ? m_scene->source : "");
    if (ImGui::BeginMenu("Open recent", !m_recent.items().empty())) {
      for (const std::string& r : std::vector<std::string>(m_recent.items()))
        if (ImGui::MenuItem(r.c_str())) loadModel(r);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Built-in")) {
      for (const char* name : {"pyramid", "cube", "sphere", "torus", "plane"})
        if (ImGui::MenuItem(name)) loadModel(std::string("builtin:") + name);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Load light setup...", "Ctrl+L"))
      m_loadDialog.open("Load light setup", "Load", m_settingsPath);
    if (ImGui::MenuItem("Save light setup", "Ctrl+S")) {
      if (m_settingsPath.empty())
        m_saveDialog.open("Save light setup", "Save", "light.json");
      else
        saveSettings(m_settingsPath);
    }
    if (ImGui::MenuItem("Save light setup as...", "Ctrl+Shift+S"))
      m_saveDialog.open("Save light setup", "Save", m_settingsPath.empty() ? "light.json" : m_settingsPath);
    if (ImGui::MenuItem("Export glTF...", "Ctrl+E"))
      m_exportDialog.open("Export glTF", "Export", modelStem(m_scene ? m_scene->source : "") + "_lit.glb");
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) m_shotRequested = true;
    if (ImGui::MenuItem("Screenshot options...", "Ctrl+F12")) m_showScreenshot = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) m_quit = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, m_history.canUndo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, m_history.canRedo())) redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Reset light")) m_settings.light = DirectionalLight{};
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame model", "F")) frameScene();
    if (ImGui::MenuItem("Reset camera")) {
      m_orbit.yawDeg = 0.0f;
      m_orbit.pitchDeg = 0.0f;
      frameScene();
    }
    ImGui::MenuItem("Pixel probe", "P", &m_showProbe);
    ImGui::MenuItem("Accuracy & cost", nullptr, &m_showAccuracy);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Keys and mouse", "H", &m_showHelp);
    ImGui::EndMenu();
  }
  if (m_scene) {
    const std::string label = m_scene->source + (m_settingsPath.empty() ? "" : "   |   " + m_settingsPath);
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(label.c_str()).x - 12.0f);
    ImGui::TextDisabled("%s", label.c_str());
  }
  ImGui::EndMainMenuBar();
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
    ImGui::Checkbox("Probe the pixel under the mouse (P)", &m_showProbe);
  }
  if (ImGui::CollapsingHeader("Accuracy & cost", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(m_accuracy.measuring || !m_scene);
    if (ImGui::Button("Measure##sidebar")) {
      m_accuracy.measuring = true;
      m_accuracyWaitFrames = 1;
      m_showAccuracy = true;
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox("Show the table", &m_showAccuracy);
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
  if (screenshotDialog(&m_showScreenshot, m_shot, m_maxShotSize, int(m_viewportW), int(m_viewportH)))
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
    int fbW = 0, fbH = 0, winW = 0, winH = 0;
    glfwGetFramebufferSize(m_window, &fbW, &fbH);
    glfwGetWindowSize(m_window, &winW, &winH);
    const int maxSize = OffscreenTarget::maxSize();
    Settings s = m_settings;
    s.camera = m_orbit.toSettings();
    if (m_shot.viewportSize) {
      s.output.width = std::max(1, int(std::lround(m_viewportW * (winW > 0 ? float(fbW) / winW : 1.0f))));
      s.output.height = std::max(1, int(std::lround(m_viewportH * (winH > 0 ? float(fbH) / winH : 1.0f))));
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

void Editor::applyEditState(const EditState& s) {
  const CameraSettings cam = m_settings.camera;
  m_settings = s.settings;
  m_settings.camera = cam;
  m_lightUi.followCamera = s.followCamera;
  m_lightInView = s.lightInView;
  m_followRestored = s.followCamera;
  m_wasFollowing = s.followCamera;
}

void Editor::undo() {
  if (m_history.canUndo()) applyEditState(m_history.undo());
}

void Editor::redo() {
  if (m_history.canRedo()) applyEditState(m_history.redo());
}

}  // namespace

int runEditor(const EditorOptions& options) {
  Editor editor(options);
  if (!editor.init()) return 1;
  editor.run();
  return 0;
}

}  // namespace lightlab
