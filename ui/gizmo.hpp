#pragma once
// The light gizmo of the viewport: a sun handle on the scene's bounding sphere with an arrow along
// the light's travel, dragged on an arcball. Layout and dragging are pure math; drawing uses an
// ImGui draw list (no GL).
#include <glm/glm.hpp>

#include "arcball.hpp"
#include "scene.hpp"

struct ImDrawList;

namespace lightlab {

/// Where the gizmo sits on screen this frame (pixels, top-left origin, in ImGui's coordinates).
struct GizmoLayout {
  glm::vec2 center{0.0f};  ///< the bounding sphere's centre
  float radius = 100.0f;   ///< the ring: outside the sphere's projection, at least a usable size
  glm::vec2 handle{0.0f};  ///< the sun: where the light comes from
  bool handleInFront = true;
  glm::mat3 viewRotation{1.0f};  ///< world to view
};

/// Pixels the ring keeps outside the model's projected bounding sphere: the sun's disc and rays.
inline constexpr float kSunClearance = 16.0f;

/// The largest distance, in pixels, from the projected centre of a sphere to its projected silhouette
/// (an ellipse off the view's axis); 0 when the eye is inside it or it is behind. `centrePixel` is set.
float projectedSphereRadius(const glm::mat4& view, const glm::mat4& proj, glm::vec2 size,
                            const glm::vec3& centre, float radius, glm::vec2& centrePixel);

/// Lays the gizmo out for the camera `view`/`proj` over a viewport at `origin` of `size` pixels: the
/// ring around the model's projected bounding sphere, outside it.
GizmoLayout layoutGizmo(const glm::mat4& view, const glm::mat4& proj, glm::vec2 origin, glm::vec2 size,
                        const Bounds& bounds, const glm::vec3& direction);

/// Grabbing and turning the light with the mouse.
class LightGizmo {
 public:
  static constexpr float kGrabRadius = 14.0f;  ///< pixels around the handle that grab it
  static constexpr float kSnapDeg = 15.0f;

  bool overHandle(const GizmoLayout& layout, glm::vec2 mouse) const;
  /// Starts a drag at `mouse`. onHandle: the press hit the handle (the drag keeps its hemisphere);
  /// otherwise the press grabs the sphere's near side (Ctrl-drag anywhere).
  void begin(const GizmoLayout& layout, glm::vec2 mouse, const glm::vec3& direction, bool onHandle);
  /// The travel direction for the mouse at `mouse`, snapped to 15° steps when `snap`.
  glm::vec3 drag(glm::vec2 mouse, bool snap) const;
  void end() { m_dragging = false; }
  bool dragging() const { return m_dragging; }

  /// Draws the sphere outline, the sun and the arrow; `hot` highlights the handle.
  void draw(ImDrawList* list, const GizmoLayout& layout, bool hot) const;

 private:
  glm::vec2 toDisc(glm::vec2 mouse) const;
  bool m_dragging = false;
  GizmoLayout m_layout;  ///< frozen at the press, so the drag does not chase the moving handle
  ArcballDrag m_arcball;
};

/// The colour of the sun handle (the GUI test finds the handle by it).
inline constexpr unsigned kSunHandleColor = 0xFF28C8FFu;  // ImGui ABGR: RGB (255, 200, 40)

}  // namespace lightlab
