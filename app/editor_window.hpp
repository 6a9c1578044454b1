#pragma once
// The editor's window: GLFW, its OpenGL context and Dear ImGui's backends, set up and torn down in
// one place, and the queue that hands input to the editor as plain events.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "input_event.hpp"

struct GLFWwindow;

namespace lightlab {

/// One GLFW window with ImGui over it. Input reaches ImGui's backend at once and the editor through
/// takeEvents(), after the next NewFrame, so ImGui's capture flags are current when it is handled.
class EditorWindow {
 public:
  EditorWindow() = default;
  EditorWindow(const EditorWindow&) = delete;
  EditorWindow& operator=(const EditorWindow&) = delete;
  ~EditorWindow();  ///< shuts ImGui down (writing imgui.ini), then the window

  /// Opens the window and ImGui, the layout kept in `iniPath`. False (said on stderr) without a display.
  bool open(int width, int height, const std::string& iniPath);
  /// The window was closed, or SIGINT/SIGTERM asked the program to end.
  bool shouldClose() const;
  /// Polls while frames are due, else sleeps until input. True when a frame should be drawn.
  bool waitForFrame();
  /// Starts an ImGui frame.
  void newFrame();
  /// Draws ImGui over what the frame rendered and shows it.
  void present();
  /// Ends a frame that an exception cut short, so the next one starts clean.
  void abandonFrame();

  /// The input since the last call, in order.
  std::vector<InputEvent> takeEvents();
  /// Paths dropped on the window since the last call.
  std::vector<std::string> takeDrops();
  /// Draw at least `frames` more frames before sleeping (something changed or is animating).
  void requestFrames(int frames);

  glm::ivec2 windowSize() const;  ///< in window (ImGui) units
  glm::ivec2 framebufferSize() const;
  /// Framebuffer pixels per window unit (above 1 on a HiDPI screen).
  glm::vec2 pixelScale() const;
  void setTitle(const std::string& title);

 private:
  static EditorWindow* self(GLFWwindow* w);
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

  /// A key release held back from ImGui until after the next NewFrame.
  struct HeldRelease {
    int key = 0, scancode = 0, mods = 0;
  };

  GLFWwindow* m_window = nullptr;
  bool m_glfwReady = false, m_imguiReady = false;
  std::string m_iniPath;  ///< ImGui keeps the pointer: it must outlive the context
  std::vector<InputEvent> m_events;
  std::vector<int> m_pressedSinceFrame;
  std::vector<HeldRelease> m_heldReleases;
  std::vector<std::string> m_drops;
  int m_framesToDraw = 3;
};

}  // namespace lightlab
