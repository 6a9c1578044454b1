#pragma once
// The viewport's mouse gestures as a state machine over plain input events: orbit, pan, zoom, the
// double-click pivot and the light gizmo's drag. No window, no GL: testable with made-up events.
#include <functional>
#include <glm/glm.hpp>

#include "gizmo.hpp"
#include "input_event.hpp"
#include "orbit_camera.hpp"
#include "probe.hpp"
#include "scene.hpp"

namespace lightlab {

/// The viewport's rectangle in window pixels (top-left origin, as the events and ImGui count).
struct ViewportRect {
  glm::vec2 origin{0.0f};
  glm::vec2 size{1.0f};
  bool contains(glm::vec2 p) const {
    return p.x >= origin.x && p.y >= origin.y && p.x < origin.x + size.x && p.y < origin.y + size.y;
  }
  float aspect() const { return size.x / (size.y > 1.0f ? size.y : 1.0f); }
};

/// What the gestures act on, this frame.
struct ViewportTarget {
  OrbitCamera& orbit;
  glm::vec3& lightDirection;
  const Bounds& bounds;
  ViewportRect rect;
  bool mouseCaptured = false;  ///< a window is under the mouse (ImGui wants it)
  /// Where `ray` first hits the model (the double-click pivot); false for a miss. May be empty.
  std::function<bool(const Ray& ray, glm::vec3& point)> pick;
};

enum class DragMode { None, Orbit, Pan, Light };

/// Turns button, move and wheel events into camera and light changes.
class ViewportInput {
 public:
  static constexpr double kDoubleClickSeconds = 0.35;
  static constexpr float kDoubleClickPixels = 6.0f;

  /// Applies one event; key events are not its business and are ignored.
  void handle(const InputEvent& event, ViewportTarget& target);

  DragMode drag() const { return m_drag; }
  bool dragging() const { return m_drag != DragMode::None; }
  glm::vec2 mouse() const { return m_mouse; }
  const LightGizmo& gizmo() const { return m_gizmo; }

 private:
  void press(const InputEvent& event, glm::vec2 p, ViewportTarget& target);

  LightGizmo m_gizmo;
  DragMode m_drag = DragMode::None;
  glm::vec2 m_mouse{-1.0f}, m_lastPress{-100.0f};
  double m_lastPressTime = -1.0;
};

}  // namespace lightlab
