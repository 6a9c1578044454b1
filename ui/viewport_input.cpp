#include "viewport_input.hpp"

#include "camera.hpp"

namespace lightlab {

void ViewportInput::handle(const InputEvent& e, ViewportTarget& t) {
  const glm::vec2 p(float(e.x), float(e.y));
  switch (e.kind) {
    case InputEvent::Button:
      if (e.action == InputAction::Press) {
        press(e, p, t);
      } else if (e.action == InputAction::Release) {
        if (m_drag == DragMode::Light) m_gizmo.end();
        m_drag = DragMode::None;
      }
      break;
    case InputEvent::Move: {
      const glm::vec2 d = p - m_mouse;
      if (m_drag == DragMode::Orbit) {
        t.orbit.orbit(d.x, d.y);
      } else if (m_drag == DragMode::Pan) {
        t.orbit.pan(d.x, d.y, t.rect.size.y);
      } else if (m_drag == DragMode::Light) {
        t.lightDirection = m_gizmo.drag(p, e.mods & kModShift);
      }
      m_mouse = p;
      break;
    }
    case InputEvent::Scroll:
      if (!t.mouseCaptured && t.rect.contains(m_mouse)) {
        const float radius = t.bounds.radius();
        t.orbit.zoom(float(e.y), minOrbitDistance(radius), maxOrbitDistance(radius));
      }
      break;
    case InputEvent::Key:
    case InputEvent::Char:
      break;
  }
}

void ViewportInput::press(const InputEvent& e, glm::vec2 p, ViewportTarget& t) {
  if (m_drag != DragMode::None || t.mouseCaptured || !t.rect.contains(p)) return;
  m_mouse = p;
  if (e.button == kMouseRight || e.button == kMouseMiddle) {
    m_drag = DragMode::Pan;
    return;
  }
  if (e.button != kMouseLeft) return;
  const CameraMatrices cam = cameraMatrices(t.orbit.toSettings(), t.bounds, t.rect.aspect());
  const GizmoLayout layout =
      layoutGizmo(cam.view, cam.proj, t.rect.origin, t.rect.size, t.bounds, t.lightDirection);
  const bool onHandle = m_gizmo.overHandle(layout, p);
  if (onHandle || (e.mods & kModCtrl)) {  // Ctrl grabs the light from anywhere
    m_gizmo.begin(layout, p, t.lightDirection, onHandle);
    m_drag = DragMode::Light;
    return;
  }
  const bool doubleClick =
      e.time - m_lastPressTime < kDoubleClickSeconds && glm::length(p - m_lastPress) < kDoubleClickPixels;
  m_lastPressTime = doubleClick ? -1.0 : e.time;  // a third click starts a new pair
  m_lastPress = p;
  if (doubleClick && t.pick) {
    const Ray ray = pixelRay(cam.view, cam.proj, p - t.rect.origin, t.rect.size);
    glm::vec3 hit;
    if (t.pick(ray, hit)) t.orbit.retarget(hit);
    return;
  }
  m_drag = DragMode::Orbit;
}

}  // namespace lightlab
