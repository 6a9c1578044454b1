#pragma once
// What the editor's panes share, owned by the Editor: the document, the window, the viewport's place in
// it and the message line. A pane keeps its own state; this is how it reaches the rest.
#include <chrono>
#include <glm/glm.hpp>
#include <string>

#include "camera.hpp"
#include "document.hpp"
#include "viewport_input.hpp"

namespace lightlab {

class EditorWindow;

/// The line at the viewport's bottom: the last note or error, gone after messageLifetime().
struct MessageLine {
  std::string text;
  bool error = false;
  std::chrono::steady_clock::time_point shown;
};

/// The viewport is the window less the menu bar and the sidebar; sizes in window units.
struct EditorLayout {
  float menuHeight = 19.0f, panelWidth = 360.0f;
  float viewportW = 1.0f, viewportH = 1.0f;
  ViewportRect rect() const { return {{0.0f, menuHeight}, {viewportW, viewportH}}; }
};

struct EditorContext {
  Document& doc;
  EditorWindow& window;
  EditorLayout& layout;
  MessageLine& message;
  ViewportInput& input;

  /// A note or an error for the user (errors also on stderr, as one line).
  void say(const std::string& text, bool error) const;
  /// The viewport's size in framebuffer pixels (more than window units on a HiDPI screen).
  glm::ivec2 viewportPixels() const;
  CameraMatrices camera() const;
};

}  // namespace lightlab
