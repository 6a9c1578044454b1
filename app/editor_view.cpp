// The editor's UI scale: the monitor's content scale times the user's factor, applied when either changes.
#include <cstdio>

#include "editor_app.hpp"
#include "editor_window.hpp"
#include "ui_map.hpp"
#include "ui_scale.hpp"

namespace lightlab {

void Editor::stepUiScale(int step) {
  m_scale.user = lightlab::stepUiScale(m_scale.user, step);
  saveUiScale(m_scale.path, m_scale.user);
  m_scale.content = 0.0f;  // re-apply
  updateUiScale();
  m_scale.sidebarRescaled = true;
  char text[64];
  std::snprintf(text, sizeof text, "UI scale %.0f%% (Ctrl+= / Ctrl+- / Ctrl+0)", m_scale.user * 100.0f);
  m_ctx.say(text, false);
}

void Editor::updateUiScale() {
  const float content = m_window.contentScale();
  if (content != m_scale.content) {
    m_scale.sidebarRescaled = m_scale.content != 0.0f;  // at start the saved layout's width stands
    m_scale.content = content;
    m_scale.applied = content * m_scale.user;
    m_window.setUiScale(uiFontPixels(content, m_scale.user), m_scale.applied);
  }
  UiMap::value("uiScale", std::to_string(m_scale.applied));
}

}  // namespace lightlab
