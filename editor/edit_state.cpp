#include "edit_state.hpp"

#include "arcball.hpp"

namespace lightlab {

bool EditState::operator==(const EditState& o) const {
  Settings a = settings, b = o.settings;
  a.camera = b.camera;
  if (followCamera && o.followCamera) {
    // Following, the world direction moves with every orbit; the edit is the view-space one.
    a.light.direction = b.light.direction;
    if (lightInView != o.lightInView) return false;
  }
  return followCamera == o.followCamera && a == b;
}

void EditSession::followCamera(bool following, const glm::mat3& viewRot, glm::vec3& direction) {
  if (!following) {
    m_wasFollowing = false;
    return;
  }
  const bool edited = !m_wasFollowing || direction != m_lastFollowDir;
  if (edited && !m_followRestored) m_lightInView = viewRot * direction;
  m_followRestored = false;
  glm::vec3 dir;
  if (normalizedDirection(glm::transpose(viewRot) * m_lightInView, dir)) direction = dir;
  m_lastFollowDir = direction;
  m_wasFollowing = true;
}

void EditSession::apply(const EditState& s, Settings& settings, bool& following) {
  const CameraSettings camera = settings.camera;
  settings = s.settings;
  settings.camera = camera;
  following = s.followCamera;
  m_lightInView = s.lightInView;
  m_followRestored = s.followCamera;
  m_wasFollowing = s.followCamera;
}

void EditSession::undo(Settings& settings, bool& following) {
  if (m_history.canUndo()) apply(m_history.undo(), settings, following);
}

void EditSession::redo(Settings& settings, bool& following) {
  if (m_history.canRedo()) apply(m_history.redo(), settings, following);
}

}  // namespace lightlab
