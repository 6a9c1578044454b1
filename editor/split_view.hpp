#pragma once
// The split view's logic: which two settings it compares (A, the current, and B, one chosen difference),
// where each shows in the viewport (side by side, under an A/B wipe, or as their difference), and the
// wipe divider's drag. Pure: no ImGui, no GL.
#include <string>

#include "input_event.hpp"
#include "settings.hpp"

namespace lightlab {

enum class SplitMode { Off, SideBySide, Wipe, Difference };
/// The one setting B changes against A.
enum class SplitDifference { FaceVertex, UniformAngle, VertexFragment, NormalMatrix, Msaa };

inline constexpr int kSplitModes = 4;
inline constexpr int kSplitDifferences = 5;
/// The tables (enum_names.hpp): names as the lesson presets write them, labels as the editor shows them.
EnumTable<SplitMode> enumNames(SplitMode);
EnumTable<SplitDifference> enumNames(SplitDifference);
const char* splitModeLabel(SplitMode mode);
const char* splitDifferenceLabel(SplitDifference difference);

/// The two settings compared and what each is called ("A: face", "B: vertex").
struct SplitPair {
  Settings a, b;
  std::string labelA, labelB;
};

/// A is `current` with what the comparison needs to mean anything (vertex normals to compare
/// weightings, a weighting other than the one B takes); B is A with the one setting on its other value.
SplitPair splitPair(const Settings& current, SplitDifference difference);

/// Where A and B are drawn in a viewport `width` pixels wide: each rendered at its own width and
/// shown over [x, x + shownWidth). Side by side they are halves with their own aspect; under the
/// wipe and in the difference both are rendered whole (the same camera), A left of the divider.
struct SplitLayout {
  int aRenderWidth = 0, bRenderWidth = 0;
  int aX = 0, aShownWidth = 0;  ///< where A's picture lands, and how much of it shows
  int bX = 0, bShownWidth = 0;  ///< where B lands (its pixels [bSourceX, ...) show from bX)
  int bSourceX = 0;
  int dividerX = 0;  ///< the wipe's or the halves' boundary, in pixels
};

SplitLayout splitLayout(SplitMode mode, float wipe, int width);

/// How much farther the camera stands for the side-by-side halves, so a model framed in the whole
/// viewport (aspect `fullAspect`) still fits each half (`halfAspect`): the ratio of the sines of the
/// half-angles of the narrower field of view, vertical `fovDeg` or horizontal, before and after; 1 when
/// the vertical field still limits.
float sideBySideDistanceScale(float fovDeg, float fullAspect, float halfAspect);

/// The wipe's position (0..1 across the viewport) for a mouse at `mouseX`, clamped.
float wipeFromMouse(float mouseX, float left, float width);

/// Grabs and drags the wipe divider: a press within kWipeGrab window pixels of it starts a drag,
/// moves follow it, the release ends it. Returns true for the events it takes (the viewport's orbit
/// must not see them).
class WipeDrag {
 public:
  static constexpr float kWipeGrab = 8.0f;
  bool handle(const InputEvent& e, float left, float width, float& wipe);
  bool dragging() const { return m_dragging; }

 private:
  bool m_dragging = false;
};

/// What the editor keeps of the split view between frames.
struct SplitState {
  SplitMode mode = SplitMode::Off;
  SplitDifference difference = SplitDifference::FaceVertex;
  float wipe = 0.5f;
  WipeDrag drag;
  bool active() const { return mode != SplitMode::Off; }
};

}  // namespace lightlab
