#pragma once
// The editor's ImGui panels: each takes the Settings it edits and returns whether it changed them.
// Their controls take labels, ranges and steps from the settings schema (setting_controls.hpp). They
// draw with ImGui only and issue no GL calls.
#include <glm/glm.hpp>
#include <string>

#include "probe.hpp"
#include "settings.hpp"

namespace lightlab {

/// The width the sidebar keeps right of its fields for their labels, in the current font.
float panelLabelWidth();

/// What the light panel remembers between frames: the angles (kept at the poles, where azimuth is
/// undefined) and the X, Y, Z being typed until they are committed.
struct LightPanelState {
  float azimuthDeg = 0.0f;
  float elevationDeg = 0.0f;
  glm::vec3 anglesOf{0.0f};  ///< the direction the angles were taken from
  float xyz[3] = {1.0f, 0.0f, 0.0f};
  bool xyzWasActive = false;
  bool xyzRefused = false;  ///< the buffer holds a refused vector, shown until fixed
  glm::vec3 xyzOf{0.0f};    ///< the direction the buffer was filled from
  std::string message;      ///< shown under the fields (e.g. a refused zero vector)
  bool followCamera = false;
};

/// The sidebar's light section: sphere widget, angles, raw XYZ, follow-camera, colour, intensities.
/// `viewRotation` (world to view) orients the sphere widget as the viewport sees the scene.
bool lightPanel(Settings& settings, LightPanelState& state, const glm::mat3& viewRotation);

/// A lit sphere seen from the camera with the sun on it; click or drag to place the sun (the ring
/// outside the disc is the far side). Shift snaps to 15°. Returns true while it changes `direction`.
bool lightSphereWidget(const char* id, glm::vec3& direction, const Settings& settings,
                       const glm::mat3& viewRotation, float radius);

/// Normals: mode, weighting, weld, crease; and the normal arrows.
bool normalsPanel(Settings& settings);
/// Shading per fragment or vertex, normal matrix, view mode, background.
bool shadingPanel(Settings& settings);

}  // namespace lightlab
