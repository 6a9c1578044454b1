// The input queue's frame split: each frame takes events in order up to the first that would change a
// key or mouse button a second time, so ImGui (which samples once a frame) sees every tap.
#include "input_trickle.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lightlab {
namespace {

constexpr int kShift = 340, kCtrl = 341;

InputEvent key(int code, InputAction action) {
  InputEvent e{InputEvent::Key};
  e.rawKey = e.key = code;
  e.action = action;
  return e;
}
InputEvent press(int code) {
  return key(code, InputAction::Press);
}
InputEvent release(int code) {
  return key(code, InputAction::Release);
}
InputEvent text(char c) {
  InputEvent e{InputEvent::Char};
  e.codepoint = unsigned(c);
  return e;
}
InputEvent button(int b, InputAction action) {
  InputEvent e{InputEvent::Button};
  e.button = b;
  e.action = action;
  return e;
}
InputEvent move(double x) {
  InputEvent e{InputEvent::Move};
  e.x = x;
  return e;
}

// A frame as a short string: "+A" press, "-A" release, "*A" repeat, "'a'" text, "m" move, "B+0" button.
std::string describe(const std::vector<InputEvent>& frame) {
  std::string s;
  for (const InputEvent& e : frame) {
    if (!s.empty()) s += ' ';
    const char* sign = e.action == InputAction::Press ? "+" : e.action == InputAction::Release ? "-" : "*";
    if (e.kind == InputEvent::Key) {
      s += sign;
      s += e.rawKey == kShift ? "Shift" : e.rawKey == kCtrl ? "Ctrl" : std::string(1, char(e.rawKey));
    } else if (e.kind == InputEvent::Char) {
      s += "'" + std::string(1, char(e.codepoint)) + "'";
    } else if (e.kind == InputEvent::Button) {
      s += std::string("B") + sign + std::to_string(e.button);
    } else {
      s += "m";
    }
  }
  return s;
}

std::vector<std::string> frames(InputTrickle& q) {
  std::vector<std::string> out;
  while (q.pending()) out.push_back(describe(q.nextFrame()));
  return out;
}

// What xdotool sends for "Ab" at full speed: Shift down, a down, 'A', a up, Shift up, b down, 'b', b up.
TEST(InputTrickle, ShiftATapThenBTapSpanOneFrameEachRelease) {
  InputTrickle q;
  for (const InputEvent& e : {press(kShift), press('A'), text('A'), release('A'), release(kShift), press('B'),
                              text('b'), release('B')})
    q.push(e);
  // A's release would change A twice: it and all after it wait. Shift then changes once in frame 2.
  EXPECT_EQ(frames(q), (std::vector<std::string>{"+Shift +A 'A'", "-A -Shift +B 'b'", "-B"}));
  EXPECT_FALSE(q.keyDown(kShift));
  EXPECT_FALSE(q.keyDown('B'));
}

TEST(InputTrickle, CtrlStaysHeldWhileAIsPressedInTheFirstFrame) {
  InputTrickle q;
  for (const InputEvent& e : {press(kCtrl), press('A'), release('A'), release(kCtrl), text('x')}) q.push(e);
  std::vector<InputEvent> first = q.nextFrame();
  EXPECT_EQ(describe(first), "+Ctrl +A");
  // What ImGui samples at the first frame's NewFrame: Ctrl and A both down, so Ctrl+A selects all.
  EXPECT_TRUE(q.keyDown(kCtrl));
  EXPECT_TRUE(q.keyDown('A'));
  EXPECT_EQ(describe(q.nextFrame()), "-A -Ctrl 'x'");
  EXPECT_FALSE(q.pending());
}

// xdotool's `key ctrl+a` may let Ctrl go before A: A's frame must still see Ctrl down.
TEST(InputTrickle, CtrlLetGoInTheFrameAWentDownWaitsForTheNext) {
  InputTrickle q;
  for (const InputEvent& e :
       {press(kCtrl), press('A'), release(kCtrl), release('A'), press('B'), press(kShift)})
    q.push(e);
  EXPECT_EQ(frames(q), (std::vector<std::string>{"+Ctrl +A", "-Ctrl -A +B", "+Shift"}));
  // A modifier before the key is the key's own: Shift then A go together.
  q.push(press(kShift));
  q.push(press('A'));
  EXPECT_EQ(frames(q), (std::vector<std::string>{"+Shift +A"}));
}

TEST(InputTrickle, CtrlHeldAcrossTheSplitOfTwoCtrlATaps) {
  InputTrickle q;
  for (const InputEvent& e :
       {press(kCtrl), press('A'), release('A'), press('A'), release('A'), release(kCtrl)})
    q.push(e);
  EXPECT_EQ(frames(q), (std::vector<std::string>{"+Ctrl +A", "-A", "+A", "-A -Ctrl"}));
}

TEST(InputTrickle, RepeatsKeepAKeyDownAndDoNotSplit) {
  InputTrickle q;
  for (const InputEvent& e :
       {press('X'), key('X', InputAction::Repeat), key('X', InputAction::Repeat), text('x'), release('X')})
    q.push(e);
  EXPECT_EQ(frames(q), (std::vector<std::string>{"+X *X *X 'x'", "-X"}));
}

TEST(InputTrickle, AMouseClickWithinOneFrameSpansTwo) {
  InputTrickle q;
  for (const InputEvent& e : {move(10), button(0, InputAction::Press), move(11), move(12),
                              button(0, InputAction::Release), button(1, InputAction::Press)})
    q.push(e);
  std::vector<InputEvent> first = q.nextFrame();
  EXPECT_EQ(describe(first), "m B+0 m m");
  EXPECT_TRUE(q.buttonDown(0));
  EXPECT_EQ(describe(q.nextFrame()), "B-0 B+1");
  EXPECT_FALSE(q.buttonDown(0));
  EXPECT_TRUE(q.buttonDown(1));
}

TEST(InputTrickle, AReleaseOfAKeyNotDownChangesNothingAndNeverSplits) {
  InputTrickle q;
  for (const InputEvent& e : {release('Q'), release('Q'), press('Q')}) q.push(e);
  EXPECT_EQ(frames(q), (std::vector<std::string>{"-Q -Q +Q"}));
}

TEST(InputTrickle, MovesCarryTheModifiersHeldAtTheirTurn) {
  InputTrickle q;
  for (const InputEvent& e : {move(1), press(kShift), move(2), press(kCtrl), move(3)}) q.push(e);
  const std::vector<InputEvent> f = q.nextFrame();
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0].mods, 0);
  EXPECT_EQ(f[2].mods, kModShift);
  EXPECT_EQ(f[4].mods, kModShift | kModCtrl);
}

TEST(InputTrickle, AFloodIsTakenUnsplitDownToTheBacklogLimit) {
  InputTrickle q;
  const std::size_t taps = InputTrickle::kMaxBacklog;  // 2 events each: twice the limit
  for (std::size_t i = 0; i < taps; ++i) {
    q.push(press('A'));
    q.push(release('A'));
  }
  // The excess goes at once; what is left is split as usual, one change of A per frame.
  const std::vector<InputEvent> first = q.nextFrame();
  EXPECT_EQ(first.size(), 2 * taps - InputTrickle::kMaxBacklog);
  EXPECT_EQ(q.queued(), InputTrickle::kMaxBacklog);
  EXPECT_FALSE(q.keyDown('A'));
  EXPECT_EQ(q.nextFrame().size(), 1u);
}

TEST(InputTrickle, ReleaseAllForgetsWhatIsDown) {
  InputTrickle q;
  q.push(press(kCtrl));
  q.push(button(0, InputAction::Press));
  q.nextFrame();
  q.releaseAll();
  EXPECT_FALSE(q.keyDown(kCtrl));
  EXPECT_FALSE(q.buttonDown(0));
}

}  // namespace
}  // namespace lightlab
