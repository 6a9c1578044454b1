#include "gizmo.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "probe.hpp"

namespace lightlab {

float projectedSphereRadius(const glm::mat4& view, const glm::mat4& proj, glm::vec2 size,
                            const glm::vec3& centre, float radius, glm::vec2& centrePixel) {
  const glm::vec3 cView = glm::vec3(view * glm::vec4(centre, 1.0f));
  const float d = glm::length(cView);
  if (!(d > radius * 1.01f) || !projectToPixel(view, proj, centre, size, centrePixel)) return 0.0f;
  // The silhouette is where the cone from the eye touches the sphere: tangent points at angle
  // asin(r / d) off the line to the centre, a tangent's length from the eye. Off the axis of a
  // perspective view it projects to an ellipse, larger than r over the distance suggests.
  const glm::vec3 w = cView / d;
  const glm::vec3 a = std::abs(w.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 u = glm::normalize(glm::cross(w, a)), v = glm::cross(w, u);
  const float sinA = radius / d, cosA = std::sqrt(1.0f - sinA * sinA), tangent = d * cosA;
  const glm::mat4 inverseView = glm::inverse(view);
  float extent = 0.0f;
  constexpr int kPoints = 48;
  for (int i = 0; i < kPoints; ++i) {
    const float phi = 6.2831853f * float(i) / float(kPoints);
    const glm::vec3 p = tangent * (cosA * w + sinA * (std::cos(phi) * u + std::sin(phi) * v));
    glm::vec2 px;
    // A tangent point behind the eye (a very wide view): the ring cannot enclose it anyway.
    if (!projectToPixel(view, proj, glm::vec3(inverseView * glm::vec4(p, 1.0f)), size, px)) continue;
    extent = std::max(extent, glm::length(px - centrePixel));
  }
  return extent;
}

GizmoLayout layoutGizmo(const glm::mat4& view, const glm::mat4& proj, glm::vec2 origin, glm::vec2 size,
                        const Bounds& bounds, const glm::vec3& direction) {
  GizmoLayout g;
  g.viewRotation = glm::mat3(view);
  const float shortSide = std::max(1.0f, std::min(size.x, size.y));
  const float r = bounds.empty() ? 1.0f : bounds.radius();
  g.center = origin + 0.5f * size;
  g.radius = 0.35f * shortSide;
  glm::vec2 pc;
  const float extent = projectedSphereRadius(view, proj, size, bounds.center(), r, pc);
  if (extent > 0.0f) {
    g.center = origin + glm::clamp(pc, glm::vec2(0.0f), size);
    // Outside the projected bounding sphere, by the sun's own size, so the ring (and a sun on it)
    // never lies on the model.
    g.radius = extent * 1.02f + kSunClearance;
  }
  // Far away the sphere is a dot: keep the gizmo grabbable. Close up, the sun must stay on screen: a
  // model zoomed past the viewport's edges has the ring on it again, as no ring could be outside it.
  const float maxRadius = 0.5f * shortSide;  // at worst the sun's centre on the edge: half shown, grabbable
  g.radius = std::clamp(std::isfinite(g.radius) ? g.radius : 0.0f, 0.12f * shortSide, maxRadius);
  glm::vec3 sun;
  if (!normalizedDirection(-(g.viewRotation * direction), sun)) sun = {0.0f, 0.0f, 1.0f};
  g.handle = g.center + g.radius * glm::vec2(sun.x, -sun.y);
  g.handleInFront = sun.z >= 0.0f;
  return g;
}

bool LightGizmo::overHandle(const GizmoLayout& layout, glm::vec2 mouse) const {
  return glm::length(mouse - layout.handle) <= kGrabRadius;
}

glm::vec2 LightGizmo::toDisc(glm::vec2 mouse) const {
  const glm::vec2 d = (mouse - m_layout.center) / std::max(m_layout.radius, 1.0f);
  return {d.x, -d.y};
}

void LightGizmo::begin(const GizmoLayout& layout, glm::vec2 mouse, const glm::vec3& direction,
                       bool onHandle) {
  m_layout = layout;
  m_dragging = true;
  const glm::vec3 sunView = -(layout.viewRotation * direction);
  const float side = onHandle && !layout.handleInFront ? -1.0f : 1.0f;
  m_arcball.begin(toDisc(mouse), sunView, side);
}

glm::vec3 LightGizmo::drag(glm::vec2 mouse, bool snap) const {
  const glm::vec3 sunView = m_arcball.update(toDisc(mouse));
  // View to world is the transpose of the (orthonormal) view rotation.
  glm::vec3 dir;
  if (!normalizedDirection(-(glm::transpose(m_layout.viewRotation) * sunView), dir))
    dir = {0.0f, 0.0f, -1.0f};
  return snap ? snapDirection(dir, kSnapDeg) : dir;
}

void LightGizmo::draw(ImDrawList* list, const GizmoLayout& g, bool hot) const {
  if (!list) return;
  const ImVec2 c(g.center.x, g.center.y), h(g.handle.x, g.handle.y);
  const bool active = hot || m_dragging;
  list->AddCircle(c, g.radius, active ? IM_COL32(255, 220, 120, 110) : IM_COL32(255, 255, 255, 45), 96,
                  active ? 1.5f : 1.0f);
  // The arrow: from the sun toward the centre, the way the light travels.
  const glm::vec2 toC = g.center - g.handle;
  const float len = glm::length(toC);
  const ImU32 arrowCol = g.handleInFront ? IM_COL32(255, 210, 80, 230) : IM_COL32(255, 210, 80, 110);
  if (len > 24.0f) {
    const glm::vec2 u = toC / len, n(-u.y, u.x);
    const glm::vec2 a = g.handle + u * 14.0f, b = g.handle + u * std::max(len * 0.75f, 20.0f);
    if (g.handleInFront) {
      list->AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), arrowCol, 2.5f);
    } else {
      // Dashed when the sun is behind the scene.
      for (float s = 0.0f; s < 1.0f; s += 0.12f) {
        const glm::vec2 p = a + (b - a) * s, q = a + (b - a) * std::min(1.0f, s + 0.06f);
        list->AddLine(ImVec2(p.x, p.y), ImVec2(q.x, q.y), arrowCol, 2.0f);
      }
    }
    const glm::vec2 tip = b + u * 12.0f, l = b + n * 6.0f, r = b - n * 6.0f;
    list->AddTriangleFilled(ImVec2(tip.x, tip.y), ImVec2(l.x, l.y), ImVec2(r.x, r.y), arrowCol);
  }
  // The sun: a disc with rays, hollow when it is behind.
  const float rad = active ? 10.0f : 8.5f;
  const ImU32 sunCol = g.handleInFront ? kSunHandleColor : IM_COL32(255, 200, 40, 150);
  for (int i = 0; i < 8; ++i) {
    const float t = static_cast<float>(i) * 0.785398f;
    const ImVec2 p0(h.x + std::cos(t) * (rad + 3.0f), h.y + std::sin(t) * (rad + 3.0f));
    const ImVec2 p1(h.x + std::cos(t) * (rad + 7.0f), h.y + std::sin(t) * (rad + 7.0f));
    list->AddLine(p0, p1, sunCol, 2.0f);
  }
  if (g.handleInFront) {
    list->AddCircleFilled(h, rad, sunCol, 24);
    list->AddCircle(h, rad, IM_COL32(90, 60, 0, 255), 24, 1.5f);
  } else {
    list->AddCircle(h, rad, sunCol, 24, 2.5f);
  }
  if (active) list->AddCircle(h, rad + 10.0f, IM_COL32(255, 255, 255, 160), 32, 1.5f);
}

}  // namespace lightlab
