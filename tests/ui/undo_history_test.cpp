#include "undo_history.hpp"

#include <gtest/gtest.h>

#include "settings.hpp"

namespace lightlab {
namespace {

TEST(UndoHistory, UndoRedoWalkTheCommits) {
  UndoHistory<int> h(0);
  EXPECT_FALSE(h.canUndo());
  EXPECT_TRUE(h.commit(1));
  EXPECT_TRUE(h.commit(2));
  EXPECT_FALSE(h.commit(2));  // unchanged: no step
  EXPECT_EQ(h.undo(), 1);
  EXPECT_EQ(h.undo(), 0);
  EXPECT_EQ(h.undo(), 0);  // nothing more
  EXPECT_EQ(h.redo(), 1);
  EXPECT_TRUE(h.canRedo());
  EXPECT_TRUE(h.commit(5));  // a new edit drops the redo branch
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.undo(), 1);
}

TEST(UndoHistory, LimitDropsTheOldest) {
  UndoHistory<int> h(0, 3);
  for (int i = 1; i <= 10; ++i) h.commit(i);
  EXPECT_EQ(h.size(), 3u);
  EXPECT_EQ(h.undo(), 9);
  EXPECT_EQ(h.undo(), 8);
  EXPECT_FALSE(h.canUndo());
}

TEST(UndoHistory, OneStepPerFinishedDragOfSettings) {
  Settings s;
  UndoHistory<Settings> h(s);
  // A drag changes the value every frame, but only its end is committed.
  for (int frame = 0; frame < 30; ++frame) s.light.ambientIntensity += 0.01f;
  h.commit(s);
  s.light.diffuseIntensity = 0.3f;
  h.commit(s);
  EXPECT_EQ(h.size(), 3u);
  EXPECT_FLOAT_EQ(h.undo().light.diffuseIntensity, Settings{}.light.diffuseIntensity);
  EXPECT_FLOAT_EQ(h.undo().light.ambientIntensity, Settings{}.light.ambientIntensity);
}

}  // namespace
}  // namespace lightlab
