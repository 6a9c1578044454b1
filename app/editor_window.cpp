#include "editor_window.hpp"

// GLFW must not pull in its own GL header: render/gl/gl.hpp provides the core-profile prototypes.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <csignal>
#include <iostream>

#include "atomic_file.hpp"
#include "gl.hpp"
#include "ui_map.hpp"

namespace lightlab {

// The queue passes GLFW's codes through as ui/input_event.hpp's.
static_assert(kKeyA == GLFW_KEY_A && kKeyZ == GLFW_KEY_Z && kKey1 == GLFW_KEY_1 && kKey5 == GLFW_KEY_5);
static_assert(kKey0 == GLFW_KEY_0 && kKeyEqual == GLFW_KEY_EQUAL && kKeyMinus == GLFW_KEY_MINUS &&
              kKeyKp0 == GLFW_KEY_KP_0 && kKeyKp1 == GLFW_KEY_KP_1 && kKeyKp3 == GLFW_KEY_KP_3 &&
              kKeyKp7 == GLFW_KEY_KP_7 && kKeyKpAdd == GLFW_KEY_KP_ADD &&
              kKeyKpSubtract == GLFW_KEY_KP_SUBTRACT);
static_assert(kKeyEscape == GLFW_KEY_ESCAPE && kKeyRight == GLFW_KEY_RIGHT && kKeyLeft == GLFW_KEY_LEFT &&
              kKeyDown == GLFW_KEY_DOWN && kKeyUp == GLFW_KEY_UP && kKeyF1 == GLFW_KEY_F1 &&
              kKeyF12 == GLFW_KEY_F12);
static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL);
static_assert(kMouseLeft == GLFW_MOUSE_BUTTON_LEFT && kMouseRight == GLFW_MOUSE_BUTTON_RIGHT &&
              kMouseMiddle == GLFW_MOUSE_BUTTON_MIDDLE);
static_assert(GLFW_KEY_LEFT_SHIFT == 340 && GLFW_KEY_LEFT_CONTROL == 341 && GLFW_KEY_RIGHT_SHIFT == 344 &&
              GLFW_KEY_RIGHT_CONTROL == 345);  // ui/input_trickle.cpp's modifier keys
static_assert(int(InputAction::Release) == GLFW_RELEASE && int(InputAction::Press) == GLFW_PRESS &&
              int(InputAction::Repeat) == GLFW_REPEAT);

namespace {

// SIGINT/SIGTERM end the loop normally, so imgui.ini and the recent files are still written.
volatile std::sig_atomic_t g_stopRequested = 0;
volatile std::sig_atomic_t g_glfwUp = 0;  // glfwPostEmptyEvent needs an initialised GLFW
extern "C" void requestStop(int) {
  g_stopRequested = 1;
  if (g_glfwUp) glfwPostEmptyEvent();
}

}  // namespace

// ---- set-up and teardown ------------------------------------------------------------------------

bool EditorWindow::open(int width, int height, const std::string& iniPath) {
  // First: a SIGTERM while the window and GL come up (seconds on a loaded machine) ends the loop at its
  // first turn instead of killing the process.
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  glfwSetErrorCallback(
      [](int code, const char* text) { std::cerr << "lightlab: GLFW " << code << ": " << text << "\n"; });
  if (!glfwInit()) {
    std::cerr << "lightlab: error: cannot open a window (no display?). "
                 "Without one, use lightlab-render to write a PNG.\n";
    return false;
  }
  m_glfwReady = true;
  g_glfwUp = 1;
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
  // ImGui would rewrite imgui.ini in place; it goes through writeFileAtomically instead (saveLayout).
  m_iniPath = iniPath;
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::LoadIniSettingsFromDisk(m_iniPath.c_str());
  m_fontPixels = 13.0f;  // the atlas is built by the first newFrame, as ImGui's backend would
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
  return true;
}

EditorWindow::~EditorWindow() {
  if (m_imguiReady) {
    saveLayout();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (m_window) glfwDestroyWindow(m_window);
  if (m_glfwReady) {
    g_glfwUp = 0;
    glfwTerminate();
  }
}

// ---- the frame ----------------------------------------------------------------------------------

bool EditorWindow::shouldClose() const {
  return glfwWindowShouldClose(m_window) || g_stopRequested;
}

bool EditorWindow::waitForFrame() {
  if (m_framesToDraw > 0 || m_queue.pending()) {
    glfwPollEvents();
  } else if (ImGui::GetIO().WantTextInput) {
    // A text field is being edited: wake twice a second for its cursor blink (or sooner for a timed
    // frame), nothing more.
    glfwWaitEventsTimeout(m_wakeAt > 0.0 ? std::clamp(m_wakeAt - glfwGetTime(), 0.0, 0.5) : 0.5);
    m_framesToDraw = std::max(m_framesToDraw, 1);
  } else if (m_wakeAt > 0.0) {
    glfwWaitEventsTimeout(std::max(0.0, m_wakeAt - glfwGetTime()));  // idle until input or the timed frame
  } else {
    glfwWaitEvents();  // idle: sleep until input
  }
  if (m_wakeAt > 0.0 && glfwGetTime() >= m_wakeAt) {
    m_wakeAt = 0.0;
    requestFrames(1);
  }
  if (m_queue.pending()) requestFrames(1);  // events still wait for their frame
  if (m_woken.exchange(false)) requestFrames(1);
  if (m_framesToDraw <= 0) return false;
  --m_framesToDraw;
  return true;
}

// The font is rasterized at the size asked for (a scaled-up 13-pixel atlas would blur), and the
// style's sizes scaled from their defaults, so repeated changes do not compound rounding.
void EditorWindow::applyUiScale() {
  m_builtFontPixels = m_fontPixels;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;
  font.SizePixels = m_fontPixels;
  io.Fonts->AddFontDefault(&font);
  io.Fonts->Build();
  if (m_imguiReady) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.ScaleAllSizes(m_uiScale);
}

void EditorWindow::setUiScale(float fontPixels, float scale) {
  m_fontPixels = fontPixels;
  m_uiScale = scale;
  requestFrames(3);
}

float EditorWindow::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(m_window, &x, &y);
  return std::isfinite(y) && y > 0.0f ? y : 1.0f;
}

void EditorWindow::newFrame() {
  if (m_fontPixels != m_builtFontPixels) applyUiScale();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();  // display size, time, cursor shape; the input is ours, below
  feedImGui();
  ImGui::NewFrame();
}

// Everything ImGui learns of keys, text, buttons and the wheel reaches it here, before NewFrame, one
// frame's share at a time: nothing changes its input state within a frame (ImGui 1.86 asserts on a
// modifier changing after NewFrame), and a tap shorter than a frame still spans one.
void EditorWindow::feedImGui() {
  m_frameEvents = m_queue.nextFrame();
  for (const InputEvent& e : m_frameEvents) {
    switch (e.kind) {
      case InputEvent::Key:
        ImGui_ImplGlfw_KeyCallback(m_window, e.rawKey, 0, int(e.action), e.mods);
        break;
      case InputEvent::Char:
        ImGui_ImplGlfw_CharCallback(m_window, e.codepoint);
        break;
      case InputEvent::Scroll:
        ImGui_ImplGlfw_ScrollCallback(m_window, e.x, e.y);
        break;
      case InputEvent::Button:
      case InputEvent::Move:
        m_mouseX = e.x;
        m_mouseY = e.y;
        break;
    }
  }
  // The backend read the buttons and the cursor live from GLFW; ImGui gets the queue's instead.
  ImGuiIO& io = ImGui::GetIO();
  for (int i = 0; i < IM_ARRAYSIZE(io.MouseDown); ++i) io.MouseDown[i] = m_queue.buttonDown(i);
  if (io.MousePos.x != -FLT_MAX && m_mouseX >= 0.0) io.MousePos = ImVec2(float(m_mouseX), float(m_mouseY));
  if (m_queue.pending()) requestFrames(1);
  UiMap::value("inputQueued", std::to_string(m_queue.queued()));  // the GUI tests wait for 0
}

void EditorWindow::present() {
  ImGui::Render();
  const glm::ivec2 fb = framebufferSize();
  glViewport(0, 0, fb.x, fb.y);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(m_window);
  if (ImGui::GetIO().WantSaveIniSettings) saveLayout();  // ImGui asks at most every io.IniSavingRate
}

void EditorWindow::saveLayout() {
  ImGui::GetIO().WantSaveIniSettings = false;
  std::size_t size = 0;
  const char* ini = ImGui::SaveIniSettingsToMemory(&size);
  try {
    writeFileAtomically(m_iniPath, std::string_view(ini, size));
  } catch (const std::exception& e) {
    std::cerr << "lightlab: warning: the window layout is not saved: " << e.what() << "\n";
  }
}

void EditorWindow::abandonFrame() {
  if (ImGui::GetCurrentContext() && ImGui::GetFrameCount() > 0) ImGui::EndFrame();
}

void EditorWindow::requestFrames(int frames) {
  m_framesToDraw = std::max(m_framesToDraw, frames);
}

void EditorWindow::wake() {
  m_woken = true;
  glfwPostEmptyEvent();
}

void EditorWindow::requestFrameIn(double seconds) {
  const double at = glfwGetTime() + std::max(0.0, seconds);
  m_wakeAt = m_wakeAt > 0.0 ? std::min(m_wakeAt, at) : at;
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
// Every GLFW input callback lands here and only queues a plain InputEvent: ImGui's backend (whose own
// callbacks are not installed) and the editor both get it from the queue, in the same frame.

std::vector<InputEvent> EditorWindow::takeEvents() {
  return std::move(m_frameEvents);
}

void EditorWindow::queue(const InputEvent& event) {
  m_queue.push(event);
  // A move needs one frame (hover follows in it; moves that pile up before it share it). A click, key or
  // wheel gets a few, for what ImGui settles a frame later (popups, auto-sized windows). None of them
  // redraws the scene unless it changed what the viewport shows (ViewportView).
  requestFrames(event.kind == InputEvent::Move ? 1 : 3);
}

std::vector<std::string> EditorWindow::takeDrops() {
  std::vector<std::string> drops = std::move(m_drops);
  m_drops.clear();
  return drops;
}

EditorWindow* EditorWindow::self(GLFWwindow* w) {
  return static_cast<EditorWindow*>(glfwGetWindowUserPointer(w));
}

// The press where the pointer was when the button went down: the last cursor event before it, in the
// events' order. glfwGetCursorPos asks the X server where the pointer is now, which for a press read a
// frame late (a slow frame, the 10 a second of a measurement, a sanitizer build) is wherever a drag has
// moved it since: off the light's handle, a press there started an orbit instead of the light's drag.
void EditorWindow::onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  EditorWindow* window = self(w);
  double x = 0.0, y = 0.0;
  if (window->m_cursor) {
    x = window->m_cursor->x;
    y = window->m_cursor->y;
  } else {
    glfwGetCursorPos(w, &x, &y);  // no cursor event yet
  }
  InputEvent ev{InputEvent::Button};
  ev.button = button;
  ev.action = InputAction(action);
  ev.mods = mods;
  ev.x = x;
  ev.y = y;
  ev.time = glfwGetTime();
  window->queue(ev);
}

void EditorWindow::onCursorPos(GLFWwindow* w, double x, double y) {
  InputEvent ev{InputEvent::Move};  // its modifiers are the queue's, as held at its turn
  ev.x = x;
  ev.y = y;
  self(w)->m_cursor = glm::dvec2(x, y);
  self(w)->queue(ev);
}

void EditorWindow::onScroll(GLFWwindow* w, double dx, double dy) {
  InputEvent ev{InputEvent::Scroll};
  ev.x = dx;
  ev.y = dy;
  self(w)->queue(ev);
}

void EditorWindow::onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  InputEvent ev{InputEvent::Key};
  ev.rawKey = key;
  ev.key = key;
  // Letters by what the layout prints on the key, so Z is Z on a German keyboard too.
  if (const char* name = glfwGetKeyName(key, scancode)) {
    if (name[0] >= 'a' && name[0] <= 'z' && name[1] == '\0') ev.key = GLFW_KEY_A + (name[0] - 'a');
  }
  ev.action = InputAction(action);
  ev.mods = mods;
  self(w)->queue(ev);
}

void EditorWindow::onChar(GLFWwindow* w, unsigned int c) {
  InputEvent ev{InputEvent::Char};
  ev.codepoint = c;
  self(w)->queue(ev);
}

void EditorWindow::onFocus(GLFWwindow* w, int focused) {
  ImGui_ImplGlfw_WindowFocusCallback(w, focused);  // acted on in NewFrame: it releases every key
  if (!focused) self(w)->m_queue.releaseAll();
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
