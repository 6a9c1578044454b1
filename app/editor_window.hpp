#pragma once
// The editor's window: GLFW, its OpenGL context and Dear ImGui's backends, set up and torn down in
// one place, and the queue that hands input to the editor as plain events.
#include <atomic>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "input_event.hpp"
#include "input_trickle.hpp"

struct GLFWwindow;

namespace lightlab {

/// One GLFW window with ImGui over it. Input is queued; each newFrame() feeds ImGui's backend the
/// events its frame takes (InputTrickle) before ImGui::NewFrame, and takeEvents() hands the same
/// events to the editor after it, so ImGui's capture flags are current when they are handled.
class EditorWindow {
 public:
  EditorWindow() = default;
  EditorWindow(const EditorWindow&) = delete;
  EditorWindow& operator=(const EditorWindow&) = delete;
  ~EditorWindow();  ///< saves the layout (imgui.ini), shuts ImGui down, then the window

  /// Opens the window and ImGui, the layout kept in `iniPath`. False (said on stderr) without a display.
  bool open(int width, int height, const std::string& iniPath);
  /// The window was closed, or SIGINT/SIGTERM asked the program to end.
  bool shouldClose() const;
  /// Polls while frames are due or input waits, else sleeps until input. True when a frame is due.
  bool waitForFrame();
  /// Feeds ImGui this frame's share of the queued input, then starts an ImGui frame.
  void newFrame();
  /// Draws ImGui over what the frame rendered and shows it.
  void present();
  /// Ends a frame that an exception cut short, so the next one starts clean.
  void abandonFrame();

  /// The events the current frame took, in order (each frame's once).
  std::vector<InputEvent> takeEvents();
  /// Paths dropped on the window since the last call.
  std::vector<std::string> takeDrops();
  /// Draw at least `frames` more frames before sleeping (something changed or is animating).
  void requestFrames(int frames);
  /// From any thread: wakes the loop for one frame (a worker has news for the UI). The one way a
  /// thread other than the loop's asks for a frame.
  void wake();
  /// Wake and draw a frame `seconds` from now even without input (a message that dismisses itself, a
  /// clock on screen asking again each frame); the soonest of the requests wins.
  void requestFrameIn(double seconds);

  glm::ivec2 windowSize() const;  ///< in window (ImGui) units
  glm::ivec2 framebufferSize() const;
  /// Framebuffer pixels per window unit (above 1 on a HiDPI screen).
  glm::vec2 pixelScale() const;
  void setTitle(const std::string& title);
  /// The monitor's content scale (glfwGetWindowContentScale; 1 where the system says nothing).
  float contentScale() const;
  /// Rebuilds the font at `fontPixels` and scales the style by `scale` before the next frame (the
  /// atlas cannot change inside one).
  void setUiScale(float fontPixels, float scale);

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

  void feedImGui();
  void applyUiScale();
  void saveLayout();  ///< imgui.ini, atomically
  void queue(const InputEvent& event);

  GLFWwindow* m_window = nullptr;
  bool m_glfwReady = false, m_imguiReady = false;
  std::string m_iniPath;  ///< the layout file, read at open and written by saveLayout
  InputTrickle m_queue;
  std::vector<InputEvent> m_frameEvents;
  double m_mouseX = -1.0, m_mouseY = -1.0;  ///< where the events fed so far left the mouse
  /// Where the last cursor event GLFW delivered put the pointer (none before the first): where a button
  /// that follows it went down, whatever the pointer did since.
  std::optional<glm::dvec2> m_cursor;
  std::vector<std::string> m_drops;
  int m_framesToDraw = 3;
  std::atomic<bool> m_woken{false};
  double m_wakeAt = 0.0;                        ///< glfwGetTime() of a timed frame, 0 for none
  float m_fontPixels = 0.0f, m_uiScale = 1.0f;  ///< asked for
  float m_builtFontPixels = 0.0f;               ///< in the atlas
};

}  // namespace lightlab
