#pragma once
// A test hook: where the editor's named widgets are on screen, and what a few of them hold, written
// each frame to the file $LIGHTLAB_UI_MAP names. The GUI tests drive the real editor with xdotool and
// find fields and combos through it instead of by guessed pixel positions, which break whenever the
// layout moves. Off (and free: one branch a call) unless the variable is set.
#include <string>

namespace lightlab {

/// The map of this frame's named widgets; a no-op unless LIGHTLAB_UI_MAP is set.
class UiMap {
 public:
  static bool enabled();
  /// Records ImGui's last item under `name`: its rectangle, whether it is active, whether its combo
  /// popup is open, and while a text field is being edited, its text.
  static void item(const char* name);
  /// Records a value under `name` (a field's text, a message on screen, an open modal).
  static void value(const char* name, const std::string& text);
  /// Writes this frame's map (atomically, and only when it differs from the last one) and starts the next.
  static void endFrame();
};

}  // namespace lightlab
