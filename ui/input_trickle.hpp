#pragma once
// Splitting queued input into frames, as ImGui 1.87+ does with io.ConfigInputTrickleEventQueue: ImGui
// 1.86 samples key and button state once per frame, so a tap that goes down and up within one frame
// would be lost, and a change fed after NewFrame trips its modifier assertion.
#include <deque>
#include <set>
#include <vector>

#include "input_event.hpp"

namespace lightlab {

/// The input queue between the window and a frame: events wait here and each frame takes, in arrival
/// order, those up to (not including) the first that would change a key or mouse button already
/// changed in this frame, or a modifier (Shift, Ctrl, Alt, Super) after another key went down in it.
/// Tracks which keys and buttons are down after the events handed out so far.
class InputTrickle {
 public:
  /// Past this many waiting events (a flood, e.g. a test tool at full speed, outruns a frame a change),
  /// a frame takes the excess unsplit, so the queue cannot fall ever further behind; taps inside it
  /// may then go unseen by ImGui, which is still fed before NewFrame only.
  static constexpr std::size_t kMaxBacklog = 512;

  void push(const InputEvent& event) { m_queue.push_back(event); }
  bool pending() const { return !m_queue.empty(); }
  std::size_t queued() const { return m_queue.size(); }

  /// Removes and returns the next frame's events (see kMaxBacklog). Move events get kModShift / kModCtrl as
  /// held at that point of the sequence (the window system's motion events carry no modifiers).
  std::vector<InputEvent> nextFrame();

  bool keyDown(int rawKey) const { return m_keysDown.count(rawKey) != 0; }
  bool buttonDown(int button) const { return m_buttonsDown.count(button) != 0; }
  /// Forgets what is down (the window lost focus: ImGui releases every key then too).
  void releaseAll();

 private:
  std::deque<InputEvent> m_queue;
  std::set<int> m_keysDown, m_buttonsDown;
};

}  // namespace lightlab
