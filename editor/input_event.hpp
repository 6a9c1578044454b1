#pragma once
// The editor's input as plain data: what the window's event queue hands to the commands and the
// viewport, with no GLFW type in sight (so both are testable without a window).
namespace lightlab {

// Key, modifier, button and action codes. The values are GLFW's (the window static_asserts so), so
// the queue passes codes through unchanged; ui/ itself never includes GLFW.
enum Key : int {
  kKeyMinus = 45,
  kKey0 = 48,
  kKey1 = 49,
  kKey2 = 50,
  kKey3 = 51,
  kKey4 = 52,
  kKey5 = 53,
  kKeyEqual = 61,
  kKeyA = 65,
  kKeyE = 69,
  kKeyF = 70,
  kKeyG = 71,
  kKeyH = 72,
  kKeyL = 76,
  kKeyN = 78,
  kKeyO = 79,
  kKeyP = 80,
  kKeyQ = 81,
  kKeyS = 83,
  kKeyV = 86,
  kKeyW = 87,
  kKeyX = 88,
  kKeyY = 89,
  kKeyZ = 90,
  kKeyEscape = 256,
  kKeyRight = 262,
  kKeyLeft = 263,
  kKeyDown = 264,
  kKeyUp = 265,
  kKeyF1 = 290,
  kKeyF12 = 301,
  kKeyKp0 = 320,
  kKeyKp1 = 321,
  kKeyKp3 = 323,
  kKeyKp7 = 327,
  kKeyKpSubtract = 333,
  kKeyKpAdd = 334,
};
inline constexpr int kModShift = 0x1;
inline constexpr int kModCtrl = 0x2;
inline constexpr int kMouseLeft = 0;
inline constexpr int kMouseRight = 1;
inline constexpr int kMouseMiddle = 2;
enum class InputAction : int { Release = 0, Press = 1, Repeat = 2 };

/// One input event as it arrived. The window hands each to ImGui before the NewFrame of the frame that
/// takes it (ui/input_trickle.hpp) and to the editor after, so ImGui's capture flags are current.
struct InputEvent {
  enum Kind { Button, Move, Scroll, Key, Char } kind = Move;
  int button = 0;
  InputAction action = InputAction::Press;
  int mods = 0;            ///< kModShift | kModCtrl; on Move, whether Shift is held
  int key = 0;             ///< a Key code; letters as the keyboard layout prints them
  int rawKey = 0;          ///< Key: the code as the window reported it (what ImGui's key state is indexed by)
  unsigned codepoint = 0;  ///< Char: the Unicode character typed
  double x = 0.0;          ///< window pixels (Button, Move), or the wheel offsets (Scroll)
  double y = 0.0;
  double time = 0.0;  ///< seconds, for double clicks
};

}  // namespace lightlab
