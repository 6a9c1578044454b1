#pragma once
// What undo records, the rule that keeps the light fixed to the camera, and the undo history.
#include <glm/glm.hpp>

#include "settings.hpp"
#include "undo_history.hpp"

namespace lightlab {

/// One undoable step: the settings minus the camera (views are not edits), plus the light's
/// attachment to the camera.
struct EditState {
  Settings settings;
  bool followCamera = false;
  glm::vec3 lightInView{0.0f, 0.0f, -1.0f};  ///< the light's direction in view space, while following
  bool operator==(const EditState& other) const;
  bool operator!=(const EditState& other) const { return !(*this == other); }
};

/// The editor's edits: the history of EditStates and the follow-camera light.
class EditSession {
 public:
  EditSession() : m_history(EditState{}) {}

  /// Once a frame, after the UI and the input: while following, the world direction is derived
  /// from the camera so the light keeps its view-space direction; a direction edited since the last
  /// frame (or turning following on) sets that view-space direction instead.
  void followCamera(bool following, const glm::mat3& viewRotation, glm::vec3& direction);

  EditState state(const Settings& settings, bool following) const {
    return {settings, following, m_lightInView};
  }
  /// Forgets the history (a newly opened session).
  void reset(const Settings& settings, bool following) { m_history.reset(state(settings, following)); }
  /// Records a step if anything undoable changed.
  bool commit(const Settings& settings, bool following) {
    return m_history.commit(state(settings, following));
  }
  /// At the end of a frame: one step per finished edit, so nothing is recorded while `editing`
  /// (a widget or a drag in progress).
  bool endFrame(const Settings& settings, bool following, bool editing) {
    return !editing && commit(settings, following);
  }

  bool canUndo() const { return m_history.canUndo(); }
  bool canRedo() const { return m_history.canRedo(); }
  /// Steps back or forward and applies the step; `settings.camera` is kept.
  void undo(Settings& settings, bool& following);
  void redo(Settings& settings, bool& following);
  const UndoHistory<EditState>& history() const { return m_history; }

 private:
  void apply(const EditState& s, Settings& settings, bool& following);

  UndoHistory<EditState> m_history;
  glm::vec3 m_lightInView{0.0f, 0.0f, -1.0f};
  glm::vec3 m_lastFollowDir{0.0f};
  bool m_wasFollowing = false;
  bool m_followRestored = false;  ///< an undo set the view-space light: keep it
};

}  // namespace lightlab
