// The editor's view: the numpad views, the UI scale, the pinned probes and their marks.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "annotate.hpp"
#include "editor_app.hpp"
#include "editor_window.hpp"
#include "gizmo.hpp"
#include "probe_panel.hpp"
#include "ui_map.hpp"
#include "ui_scale.hpp"

namespace lightlab {

void Editor::viewFrom(float yawDeg, float pitchDeg) {
  m_orbit.yawDeg = yawDeg;
  m_orbit.pitchDeg = pitchDeg;
  frameScene();
}

void Editor::stepUiScale(int step) {
  m_userUiScale = lightlab::stepUiScale(m_userUiScale, step);
  saveUiScale(m_uiScalePath, m_userUiScale);
  m_contentScale = 0.0f;  // re-apply
  updateUiScale();
  m_sidebarRescaled = true;
  char text[64];
  std::snprintf(text, sizeof text, "UI scale %.0f%% (Ctrl+= / Ctrl+- / Ctrl+0)", m_userUiScale * 100.0f);
  setMessage(text, false);
}

void Editor::updateUiScale() {
  const float content = m_window.contentScale();
  if (content != m_contentScale) {
    m_sidebarRescaled = m_contentScale != 0.0f;  // at start the saved layout's width stands
    m_contentScale = content;
    m_uiScale = content * m_userUiScale;
    m_window.setUiScale(uiFontPixels(content, m_userUiScale), m_uiScale);
  }
  UiMap::value("uiScale", std::to_string(m_uiScale));
}

// Shift+click on the model while the probe is shown pins the point under the mouse.
bool Editor::pinClick(const InputEvent& e) {
  if (e.kind != InputEvent::Button || e.action != InputAction::Press || e.button != kMouseLeft ||
      !(e.mods & kModShift) || (e.mods & kModCtrl) || !m_windows.probe || !m_scene ||
      ImGui::GetIO().WantCaptureMouse)
    return false;
  const glm::vec2 mouse(float(e.x), float(e.y));
  if (!viewportRect().contains(mouse)) return false;
  const CameraMatrices cam = camera();
  // On the sun, Shift+drag turns the light in 15-degree steps, as without the probe.
  const GizmoLayout layout = layoutGizmo(cam.view, cam.proj, viewportRect().origin, viewportRect().size,
                                         m_scene->bounds, m_settings.light.direction);
  if (m_input.gizmo().overHandle(layout, mouse)) return false;
  const Ray ray =
      pixelRay(cam.view, cam.proj, mouse - viewportRect().origin + glm::vec2(0.5f), viewportRect().size);
  const SurfaceHit hit = pickSurface(ray, *m_scene, shadedSource());
  if (!hit.hit) return true;  // a pin click on the background does nothing, and does not orbit
  const int number = m_pins.add(hit, probeAt(hit));
  if (number == 0)
    setMessage("Eight probes are pinned: remove one in the probe window to pin another", false);
  m_window.requestFrames(2);
  return true;
}

ProbeSample Editor::probeAt(const SurfaceHit& hit) {
  if (!m_scene || !hit.hit || hit.instance < 0 || std::size_t(hit.instance) >= m_scene->instances.size())
    return {};
  return probeSurface(hit, *m_scene,
                      m_renderer->shadedMesh(m_scene->instances[hit.instance].mesh, m_settings.normals),
                      m_settings);
}

void Editor::updatePins() {
  m_pins.update([this](const SurfaceHit& hit) { return probeAt(hit); });
}

void Editor::annotateShot(std::vector<std::uint8_t>& pixels, int width, int height, const Settings& s) {
  if (!m_scene || m_pins.pins().empty()) return;
  const CameraMatrices cam =
      cameraMatrices(s.camera, m_scene->bounds, float(width) / float(std::max(height, 1)));
  // A shot larger than the viewport gets its marks larger too, so they read the same.
  const int scale = std::max(1, int(std::lround(float(height) / float(std::max(1, viewportPixels().y)))));
  annotateImage(pixels, width, height, pinMarks(m_pins, cam.view, cam.proj, glm::vec2(width, height)),
                pinLegendLines(m_pins), scale);
}

void Editor::probeWindowFrame() {
  const ProbeWindowAction action =
      probeWindow(&m_windows.probe, m_probe, m_settings, m_pins, {12.0f, m_menuHeight + 12.0f});
  if (action.removePin) m_pins.remove(action.removePin);
  if (action.clearPins) m_pins.clear();
}

}  // namespace lightlab
