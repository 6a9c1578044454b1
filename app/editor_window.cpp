#include "editor_window.hpp"

// GLFW must not pull in its own GL header: render/gl.hpp provides the core-profile prototypes.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <csignal>
#include <iostream>

#include "gl.hpp"

namespace lightlab {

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

namespace {

// SIGINT/SIGTERM end the loop normally, so imgui.ini and the recent files are still written.
volatile std::sig_atomic_t g_stopRequested = 0;
extern "C" void requestStop(int) {
  g_stopRequested = 1;
  glfwPostEmptyEvent();
}

}  // namespace

// ---- set-up and teardown ------------------------------------------------------------------------

bool EditorWindow::open(int width, int height, const std::string& iniPath) {
  glfwSetErrorCallback(
      [](int code, const char* text) { std::cerr << "lightlab: GLFW " << code << ": " << text << "\n"; });
  if (!glfwInit()) {
    std::cerr << "lightlab: error: cannot open a window (no display?). "
                 "Without one, use lightlab-render to write a PNG.\n";
    return false;
  }
  m_glfwReady = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  // No multisampling of the window's own: the viewport's is the MSAA setting's (a multisampled
  // framebuffer, only while it asks for one), so "off" is off and costs what the Accuracy table says.
  glfwWindowHint(GLFW_SAMPLES, 0);
  m_window = glfwCreateWindow(width, height, "LightLab", nullptr, nullptr);
  if (!m_window) {
    std::cerr << "lightlab: error: cannot create an OpenGL 3.3 core window\n";
    return false;
  }
  glfwMakeContextCurrent(m_window);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(m_window, this);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  m_iniPath = iniPath;
  ImGui::GetIO().IniFilename = m_iniPath.c_str();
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
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  return true;
}

EditorWindow::~EditorWindow() {
  if (m_imguiReady) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();  // also writes imgui.ini
  }
  if (m_window) glfwDestroyWindow(m_window);
  if (m_glfwReady) glfwTerminate();
}

// ---- the frame ----------------------------------------------------------------------------------

bool EditorWindow::shouldClose() const {
  return glfwWindowShouldClose(m_window) || g_stopRequested;
}

bool EditorWindow::waitForFrame() {
  if (m_framesToDraw > 0) {
    glfwPollEvents();
  } else if (ImGui::GetIO().WantTextInput) {
    // A text field is being edited: wake twice a second for its cursor blink, nothing more.
    glfwWaitEventsTimeout(0.5);
    m_framesToDraw = std::max(m_framesToDraw, 1);
  } else {
    glfwWaitEvents();  // idle: sleep until input
  }
  if (m_framesToDraw <= 0) return false;
  --m_framesToDraw;
  return true;
}

void EditorWindow::newFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  // The releases held back by onKey reach ImGui now, a frame after their presses.
  m_pressedSinceFrame.clear();
  for (const HeldRelease& r : m_heldReleases)
    ImGui_ImplGlfw_KeyCallback(m_window, r.key, r.scancode, GLFW_RELEASE, r.mods);
  if (!m_heldReleases.empty()) requestFrames(2);
  m_heldReleases.clear();
}

void EditorWindow::present() {
  ImGui::Render();
  const glm::ivec2 fb = framebufferSize();
  glViewport(0, 0, fb.x, fb.y);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(m_window);
}

void EditorWindow::abandonFrame() {
  if (ImGui::GetCurrentContext() && ImGui::GetFrameCount() > 0) ImGui::EndFrame();
}

void EditorWindow::requestFrames(int frames) {
  m_framesToDraw = std::max(m_framesToDraw, frames);
}

glm::ivec2 EditorWindow::windowSize() const {
  int w = 0, h = 0;
  glfwGetWindowSize(m_window, &w, &h);
  return {w, h};
}

glm::ivec2 EditorWindow::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(m_window, &w, &h);
  return {w, h};
}

glm::vec2 EditorWindow::pixelScale() const {
  const glm::ivec2 win = windowSize(), fb = framebufferSize();
  return {win.x > 0 ? float(fb.x) / float(win.x) : 1.0f, win.y > 0 ? float(fb.y) / float(win.y) : 1.0f};
}

void EditorWindow::setTitle(const std::string& title) {
  glfwSetWindowTitle(m_window, title.c_str());
}

// ---- the input queue ----------------------------------------------------------------------------
// Every GLFW callback lands here: it forwards to ImGui's backend (whose own callbacks are not
// installed) and queues a plain InputEvent for the editor. What ImGui sees of the keyboard and
// when is decided in onKey, onChar and newFrame, and nowhere else.

std::vector<InputEvent> EditorWindow::takeEvents() {
  std::vector<InputEvent> events = std::move(m_events);
  m_events.clear();
  return events;
}

std::vector<std::string> EditorWindow::takeDrops() {
  std::vector<std::string> drops = std::move(m_drops);
  m_drops.clear();
  return drops;
}

EditorWindow* EditorWindow::self(GLFWwindow* w) {
  return static_cast<EditorWindow*>(glfwGetWindowUserPointer(w));
}

void EditorWindow::onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  InputEvent ev{InputEvent::Button};
  ev.button = button;
  ev.action = InputAction(action);
  ev.mods = mods;
  ev.x = x;
  ev.y = y;
  ev.time = glfwGetTime();
  self(w)->m_events.push_back(ev);
  self(w)->requestFrames(3);
}

void EditorWindow::onCursorPos(GLFWwindow* w, double x, double y) {
  InputEvent ev{InputEvent::Move};
  ev.x = x;
  ev.y = y;
  // Shift snaps a light drag; GLFW's motion events carry no modifiers.
  if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
    ev.mods = kModShift;
  self(w)->m_events.push_back(ev);
  self(w)->requestFrames(3);
}

void EditorWindow::onScroll(GLFWwindow* w, double dx, double dy) {
  ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
  InputEvent ev{InputEvent::Scroll};
  ev.x = dx;
  ev.y = dy;
  self(w)->m_events.push_back(ev);
  self(w)->requestFrames(3);
}

void EditorWindow::onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  EditorWindow* e = self(w);
  // ImGui 1.86 samples key state once per frame, so a tap that goes down and up between two frames
  // (fast typists, xdotool) would never reach it: hold such a release until after the next NewFrame.
  std::vector<int>& pressed = e->m_pressedSinceFrame;
  if (action == GLFW_RELEASE && std::find(pressed.begin(), pressed.end(), key) != pressed.end())
    e->m_heldReleases.push_back({key, scancode, mods});
  else
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  if (action == GLFW_PRESS) pressed.push_back(key);
  InputEvent ev{InputEvent::Key};
  ev.key = key;
  // Letters by what the layout prints on the key, so Z is Z on a German keyboard too.
  if (const char* name = glfwGetKeyName(key, scancode)) {
    if (name[0] >= 'a' && name[0] <= 'z' && name[1] == '\0') ev.key = GLFW_KEY_A + (name[0] - 'a');
  }
  ev.action = InputAction(action);
  ev.mods = mods;
  e->m_events.push_back(ev);
  e->requestFrames(3);
}

void EditorWindow::onChar(GLFWwindow* w, unsigned int c) {
  ImGui_ImplGlfw_CharCallback(w, c);
  self(w)->requestFrames(3);
}

void EditorWindow::onFocus(GLFWwindow* w, int focused) {
  ImGui_ImplGlfw_WindowFocusCallback(w, focused);
  self(w)->requestFrames(3);
}

void EditorWindow::onCursorEnter(GLFWwindow* w, int entered) {
  ImGui_ImplGlfw_CursorEnterCallback(w, entered);
  self(w)->requestFrames(3);
}

void EditorWindow::onDrop(GLFWwindow* w, int count, const char** paths) {
  for (int i = 0; i < count; ++i) self(w)->m_drops.emplace_back(paths[i]);
  self(w)->requestFrames(3);
}

void EditorWindow::onRefresh(GLFWwindow* w) {
  self(w)->requestFrames(1);
}

void EditorWindow::onFramebufferSize(GLFWwindow* w, int, int) {
  self(w)->requestFrames(3);
}

}  // namespace lightlab
