// The split view's logic: the A/B pairs (one setting differs, and it matters), where A and B land in the
// viewport, the wipe's drag, the side-by-side camera distance, and the heat legend's ticks.
#include "split_view.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "legends.hpp"
#include "light_sweep.hpp"

namespace lightlab {
namespace {

// Everything but the compared field must be equal between A and B.
void expectOnlyDifference(const SplitPair& p, SplitDifference d) {
  Settings b = p.b;
  switch (d) {
    case SplitDifference::FaceVertex:
      b.normals.mode = p.a.normals.mode;
      break;
    case SplitDifference::UniformAngle:
      b.normals.weighting = p.a.normals.weighting;
      break;
    case SplitDifference::VertexFragment:
      b.shading = p.a.shading;
      break;
    case SplitDifference::NormalMatrix:
      b.normalMatrix = p.a.normalMatrix;
      break;
    case SplitDifference::Msaa:
      b.output.msaa = p.a.output.msaa;
      break;
  }
  EXPECT_TRUE(b == p.a) << splitDifferenceLabel(d);
  EXPECT_FALSE(p.b == p.a) << splitDifferenceLabel(d);
}

TEST(SplitPair, EachDifferenceChangesOneSetting) {
  Settings current;
  current.light.direction = {0.3f, -0.5f, -0.8f};
  for (int i = 0; i < kSplitDifferences; ++i)
    expectOnlyDifference(splitPair(current, SplitDifference(i)), SplitDifference(i));
}

TEST(SplitPair, BTakesTheOtherSideOfWhatAHas) {
  Settings s;
  s.normals.mode = NormalMode::Face;
  SplitPair p = splitPair(s, SplitDifference::FaceVertex);
  EXPECT_EQ(p.a.normals.mode, NormalMode::Face);
  EXPECT_EQ(p.b.normals.mode, NormalMode::Vertex);
  EXPECT_EQ(p.labelA, "A: face");
  EXPECT_EQ(p.labelB, "B: vertex");
  // File normals cannot be compared with face ones as "vertex": A becomes computed vertex normals.
  s.normals.mode = NormalMode::File;
  p = splitPair(s, SplitDifference::FaceVertex);
  EXPECT_EQ(p.a.normals.mode, NormalMode::Vertex);
  EXPECT_EQ(p.b.normals.mode, NormalMode::Face);

  s.shading = Shading::Vertex;
  p = splitPair(s, SplitDifference::VertexFragment);
  EXPECT_EQ(p.b.shading, Shading::Fragment);
  s.normalMatrix = NormalMatrixMode::InverseTranspose;
  p = splitPair(s, SplitDifference::NormalMatrix);
  EXPECT_EQ(p.b.normalMatrix, NormalMatrixMode::World);
  s.output.msaa = 8;
  p = splitPair(s, SplitDifference::Msaa);
  EXPECT_EQ(p.b.output.msaa, 0);
  EXPECT_EQ(p.labelA, "A: 8x MSAA");
  s.output.msaa = 0;
  EXPECT_EQ(splitPair(s, SplitDifference::Msaa).b.output.msaa, 4);
}

TEST(SplitPair, WeightingIsComparedOnVertexNormals) {
  Settings s;  // file normals by default: weighting would change nothing
  s.normals.weighting = Weighting::Max;
  const SplitPair p = splitPair(s, SplitDifference::UniformAngle);
  EXPECT_EQ(p.a.normals.mode, NormalMode::Vertex);
  EXPECT_EQ(p.b.normals.mode, NormalMode::Vertex);
  EXPECT_EQ(p.a.normals.weighting, Weighting::Uniform);
  EXPECT_EQ(p.b.normals.weighting, Weighting::Angle);
  s.normals.weighting = Weighting::Angle;
  EXPECT_EQ(splitPair(s, SplitDifference::UniformAngle).b.normals.weighting, Weighting::Uniform);
}

TEST(SplitLayout, SideBySideHalvesCoverTheViewportOnce) {
  for (int w : {2, 7, 1280, 1281}) {
    const SplitLayout l = splitLayout(SplitMode::SideBySide, 0.9f, w);
    EXPECT_EQ(l.aX, 0);
    EXPECT_EQ(l.aShownWidth + l.bShownWidth, w) << w;
    EXPECT_EQ(l.bX, l.aShownWidth);
    EXPECT_EQ(l.bSourceX, 0);  // each half is its own picture
    EXPECT_EQ(l.aRenderWidth, l.aShownWidth);
    EXPECT_EQ(l.bRenderWidth, l.bShownWidth);
  }
  const SplitLayout l = splitLayout(SplitMode::SideBySide, 0.5f, 1281);
  EXPECT_EQ(l.aRenderWidth, 640);
  EXPECT_EQ(l.bRenderWidth, 641);
}

TEST(SplitLayout, WipeShowsALeftOfTheDividerAndBRightOfIt) {
  const SplitLayout l = splitLayout(SplitMode::Wipe, 0.25f, 1000);
  EXPECT_EQ(l.aRenderWidth, 1000);
  EXPECT_EQ(l.bRenderWidth, 1000);  // both whole, the same camera: the wipe only chooses pixels
  EXPECT_EQ(l.dividerX, 250);
  EXPECT_EQ(l.aShownWidth, 250);
  EXPECT_EQ(l.bX, 250);
  EXPECT_EQ(l.bSourceX, 250);  // B's own pixel 250 lands at 250: no shift across the divider
  EXPECT_EQ(l.bShownWidth, 750);
  EXPECT_EQ(splitLayout(SplitMode::Wipe, -3.0f, 1000).dividerX, 0);
  EXPECT_EQ(splitLayout(SplitMode::Wipe, 7.0f, 1000).bShownWidth, 0);
  const SplitLayout d = splitLayout(SplitMode::Difference, 0.25f, 640);
  EXPECT_EQ(d.aShownWidth, 640);
  EXPECT_EQ(d.bShownWidth, 0);
}

TEST(WipeDrag, GrabsNearTheDividerOnlyAndFollowsTheMouse) {
  WipeDrag drag;
  float wipe = 0.5f;  // divider at 100 + 0.5 * 800 = 500
  InputEvent press;
  press.kind = InputEvent::Button;
  press.button = kMouseLeft;
  press.action = InputAction::Press;
  press.x = 500.0 + WipeDrag::kWipeGrab + 2.0;
  EXPECT_FALSE(drag.handle(press, 100.0f, 800.0f, wipe)) << "too far: the orbit gets it";
  EXPECT_FALSE(drag.dragging());
  press.x = 505.0;
  EXPECT_TRUE(drag.handle(press, 100.0f, 800.0f, wipe));
  EXPECT_TRUE(drag.dragging());
  EXPECT_FLOAT_EQ(wipe, 0.5f);  // grabbing does not jump
  InputEvent move;
  move.kind = InputEvent::Move;
  move.x = 300.0;
  EXPECT_TRUE(drag.handle(move, 100.0f, 800.0f, wipe));
  EXPECT_FLOAT_EQ(wipe, 0.25f);
  move.x = -50.0;
  drag.handle(move, 100.0f, 800.0f, wipe);
  EXPECT_FLOAT_EQ(wipe, 0.0f);  // clamped at the viewport's edge
  InputEvent release = press;
  release.action = InputAction::Release;
  release.x = 900.0;
  EXPECT_TRUE(drag.handle(release, 100.0f, 800.0f, wipe));
  EXPECT_FLOAT_EQ(wipe, 1.0f);
  EXPECT_FALSE(drag.dragging());
  move.x = 500.0;
  EXPECT_FALSE(drag.handle(move, 100.0f, 800.0f, wipe)) << "moves after the release are the viewport's";
  EXPECT_FLOAT_EQ(wipe, 1.0f);
}

TEST(SideBySide, CameraStepsBackOnlyWhenTheHalfIsNarrower) {
  // A square half of a 2:1 viewport at a 45 degree vertical field: the limiting field stays vertical.
  EXPECT_FLOAT_EQ(sideBySideDistanceScale(45.0f, 2.0f, 1.0f), 1.0f);
  // 16:9 halved to 8:9: the horizontal field now limits. Expected from the field angles by hand.
  const double v = 45.0 * M_PI / 180.0;
  const double h = 2.0 * std::atan(8.0 / 9.0 * std::tan(v / 2.0));
  EXPECT_NEAR(sideBySideDistanceScale(45.0f, 16.0f / 9.0f, 8.0f / 9.0f),
              std::sin(v / 2.0) / std::sin(h / 2.0), 1e-5);
  EXPECT_GT(sideBySideDistanceScale(45.0f, 1.0f, 0.5f), 1.8f);
}

TEST(HeatLegend, EveryStepWhenFewEvenlySpacedWhenMany) {
  EXPECT_EQ(heatLegendTicks(0), (std::vector<int>{0, 1}));
  EXPECT_EQ(heatLegendTicks(3), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(heatLegendTicks(kHeatEveryStep).size(), std::size_t(kHeatEveryStep + 1));
  const std::vector<int> t = heatLegendTicks(255);
  EXPECT_EQ(t.front(), 0);
  EXPECT_EQ(t[1], 1);
  EXPECT_EQ(t.back(), 255);
  EXPECT_LE(t.size(), 8u);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]);
}

TEST(BandsLegend, TenthsFromZeroToOne) {
  const std::vector<float> e = bandEdges();
  ASSERT_EQ(e.size(), 11u);
  for (int k = 0; k <= 10; ++k) EXPECT_FLOAT_EQ(e[std::size_t(k)], float(k) / 10.0f);
}

TEST(SweepPlayer, PlaysAlongTheArcAndTurnsAtTheEnds) {
  SweepPlayer p;
  p.fromDeg = -90.0f;
  p.toDeg = 90.0f;
  p.speedDegPerSec = 60.0f;
  EXPECT_EQ(p.advance(1.0), p.azimuthDeg()) << "paused: no motion";
  p.play(-90.0f);
  EXPECT_TRUE(p.playing());
  EXPECT_FLOAT_EQ(p.advance(1.0), -30.0f);
  EXPECT_FLOAT_EQ(p.advance(2.0), 90.0f);
  EXPECT_FLOAT_EQ(p.advance(0.5), 60.0f) << "turned back at TO";
  EXPECT_FLOAT_EQ(p.advance(3.0), -90.0f + 30.0f) << "past FROM it turns again";
  p.pause();
  EXPECT_FLOAT_EQ(p.advance(1.0), -60.0f);
  // Starting outside the arc clamps onto it; at TO it heads back.
  p.play(170.0f);
  EXPECT_FLOAT_EQ(p.azimuthDeg(), 90.0f);
  EXPECT_FLOAT_EQ(p.advance(0.5), 60.0f);
  // A descending arc plays from FROM towards TO as well.
  SweepPlayer d;
  d.fromDeg = 90.0f;
  d.toDeg = -90.0f;
  d.speedDegPerSec = 90.0f;
  d.play(90.0f);
  EXPECT_FLOAT_EQ(d.advance(1.0), 0.0f);
  // A stalled frame moves at most a lap, never loops forever.
  EXPECT_TRUE(std::isfinite(d.advance(1e9)));
}

}  // namespace
}  // namespace lightlab
