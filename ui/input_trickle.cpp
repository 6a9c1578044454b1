#include "input_trickle.hpp"

namespace lightlab {

namespace {

// GLFW's modifier key codes (the window static_asserts the values it passes through).
constexpr int kLeftShift = 340, kLeftCtrl = 341, kRightShift = 344, kRightCtrl = 345;
bool isModifier(int rawKey) {
  return rawKey >= 340 && rawKey <= 347;  // Shift, Ctrl, Alt, Super; left and right
}

// Whether a key or button event leaves it down (a repeat keeps it down).
bool wantsDown(const InputEvent& e) {
  return e.action == InputAction::Press || e.action == InputAction::Repeat;
}

}  // namespace

std::vector<InputEvent> InputTrickle::nextFrame() {
  std::vector<InputEvent> frame;
  std::set<int> keysChanged, buttonsChanged;
  bool keyPressed = false;  // a key that is no modifier went down (a shortcut's key)
  std::size_t unsplit = m_queue.size() > kMaxBacklog ? m_queue.size() - kMaxBacklog : 0;
  while (!m_queue.empty()) {
    InputEvent e = m_queue.front();
    if (unsplit > 0) {
      --unsplit;
      keysChanged.clear();  // the flood's events do not split the frame
      buttonsChanged.clear();
      keyPressed = false;
    }
    if (e.kind == InputEvent::Key || e.kind == InputEvent::Button) {
      const bool key = e.kind == InputEvent::Key;
      const int id = key ? e.rawKey : e.button;
      std::set<int>& down = key ? m_keysDown : m_buttonsDown;
      std::set<int>& changed = key ? keysChanged : buttonsChanged;
      const bool isDown = down.count(id) != 0;
      if (wantsDown(e) != isDown) {
        if (changed.count(id)) break;  // its second change this frame: the next frame's
        // Ctrl let go in the frame A went down would turn Ctrl+A into a plain A: ImGui reads the
        // modifiers once a frame, so a modifier change after another key's press waits too.
        if (key && isModifier(id) && keyPressed) break;
        if (key && !isModifier(id) && !isDown) keyPressed = true;
        changed.insert(id);
        if (isDown)
          down.erase(id);
        else
          down.insert(id);
      }
    } else if (e.kind == InputEvent::Move) {
      if (keyDown(kLeftShift) || keyDown(kRightShift)) e.mods |= kModShift;
      if (keyDown(kLeftCtrl) || keyDown(kRightCtrl)) e.mods |= kModCtrl;
    }
    frame.push_back(e);
    m_queue.pop_front();
  }
  return frame;
}

void InputTrickle::releaseAll() {
  m_keysDown.clear();
  m_buttonsDown.clear();
}

}  // namespace lightlab
