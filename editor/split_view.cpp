#include "split_view.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace lightlab {

namespace {

// The names are the lesson presets' ("split": {"mode": "wipe", "difference": "msaa"}).
constexpr EnumName<SplitMode> kModes[] = {{SplitMode::Off, "off", "off"},
                                          {SplitMode::SideBySide, "side-by-side", "side by side"},
                                          {SplitMode::Wipe, "wipe", "A/B wipe"},
                                          {SplitMode::Difference, "difference", "difference |A - B|"}};
constexpr EnumName<SplitDifference> kDifferences[] = {
    {SplitDifference::FaceVertex, "face-vertex", "face vs vertex normals"},
    {SplitDifference::UniformAngle, "uniform-angle", "uniform vs angle weighting"},
    {SplitDifference::VertexFragment, "vertex-fragment", "per-vertex vs per-fragment"},
    {SplitDifference::NormalMatrix, "normal-matrix", "world vs inverse-transpose"},
    {SplitDifference::Msaa, "msaa", "MSAA off vs 4x"}};
static_assert(std::size(kModes) == kSplitModes && std::size(kDifferences) == kSplitDifferences);

}  // namespace

EnumTable<SplitMode> enumNames(SplitMode) {
  return enumTable(kModes);
}
EnumTable<SplitDifference> enumNames(SplitDifference) {
  return enumTable(kDifferences);
}

const char* splitModeLabel(SplitMode mode) {
  return enumLabel(mode);
}

const char* splitDifferenceLabel(SplitDifference difference) {
  return enumLabel(difference);
}

SplitPair splitPair(const Settings& current, SplitDifference difference) {
  SplitPair p;
  p.a = current;
  switch (difference) {
    case SplitDifference::FaceVertex:
      if (p.a.normals.mode == NormalMode::File) p.a.normals.mode = NormalMode::Vertex;
      p.b = p.a;
      p.b.normals.mode = p.a.normals.mode == NormalMode::Face ? NormalMode::Vertex : NormalMode::Face;
      break;
    case SplitDifference::UniformAngle:
      // Weights only matter to computed vertex normals.
      p.a.normals.mode = NormalMode::Vertex;
      if (p.a.normals.weighting != Weighting::Angle) p.a.normals.weighting = Weighting::Uniform;
      p.b = p.a;
      p.b.normals.weighting =
          p.a.normals.weighting == Weighting::Angle ? Weighting::Uniform : Weighting::Angle;
      break;
    case SplitDifference::VertexFragment:
      p.b = p.a;
      p.b.shading = p.a.shading == Shading::Fragment ? Shading::Vertex : Shading::Fragment;
      break;
    case SplitDifference::NormalMatrix:
      p.b = p.a;
      p.b.normalMatrix = p.a.normalMatrix == NormalMatrixMode::World ? NormalMatrixMode::InverseTranspose
                                                                     : NormalMatrixMode::World;
      break;
    case SplitDifference::Msaa:
      p.b = p.a;
      p.b.output.msaa = multisampled(p.a.output) ? 0 : 4;
      break;
  }
  auto describe = [difference](const Settings& s) -> std::string {
    switch (difference) {
      case SplitDifference::FaceVertex:
        return toString(s.normals.mode);
      case SplitDifference::UniformAngle:
        return toString(s.normals.weighting);
      case SplitDifference::VertexFragment:
        return toString(s.shading);
      case SplitDifference::NormalMatrix:
        return toString(s.normalMatrix);
      case SplitDifference::Msaa:
        return multisampled(s.output) ? std::to_string(outputSamples(s.output)) + "x MSAA" : "no MSAA";
    }
    return "";
  };
  p.labelA = "A: " + describe(p.a);
  p.labelB = "B: " + describe(p.b);
  return p;
}

SplitLayout splitLayout(SplitMode mode, float wipe, int width) {
  SplitLayout l;
  width = std::max(width, 1);
  if (mode == SplitMode::SideBySide) {
    l.aRenderWidth = std::max(1, width / 2);
    l.bRenderWidth = std::max(1, width - width / 2);
    l.aShownWidth = l.aRenderWidth;
    l.bX = l.aRenderWidth;
    l.bShownWidth = l.bRenderWidth;
    l.dividerX = l.aRenderWidth;
    return l;
  }
  l.aRenderWidth = l.bRenderWidth = width;
  if (mode == SplitMode::Off || mode == SplitMode::Difference) {
    l.aShownWidth = width;
    l.dividerX = width;
    return l;
  }
  const int split = int(std::lround(double(std::clamp(wipe, 0.0f, 1.0f)) * width));
  l.aShownWidth = split;
  l.bX = l.bSourceX = split;
  l.bShownWidth = width - split;
  l.dividerX = split;
  return l;
}

float sideBySideDistanceScale(float fovDeg, float fullAspect, float halfAspect) {
  const double v = double(fovDeg) * 3.14159265358979 / 180.0;
  auto limiting = [v](double aspect) {
    const double h = 2.0 * std::atan(std::max(aspect, 1e-6) * std::tan(v / 2.0));
    return std::min(v, h);
  };
  const double scale = std::sin(limiting(fullAspect) / 2.0) / std::sin(limiting(halfAspect) / 2.0);
  return float(std::max(scale, 1.0));
}

float wipeFromMouse(float mouseX, float left, float width) {
  if (!(width > 0.0f)) return 0.5f;
  return std::clamp((mouseX - left) / width, 0.0f, 1.0f);
}

bool WipeDrag::handle(const InputEvent& e, float left, float width, float& wipe) {
  if (e.kind == InputEvent::Button && e.button == kMouseLeft) {
    if (e.action == InputAction::Press) {
      const float divider = left + wipe * width;
      if (std::fabs(float(e.x) - divider) <= kWipeGrab && float(e.x) >= left && float(e.x) <= left + width) {
        m_dragging = true;
        return true;
      }
      return false;
    }
    if (e.action == InputAction::Release && m_dragging) {
      m_dragging = false;
      wipe = wipeFromMouse(float(e.x), left, width);
      return true;
    }
  }
  if (e.kind == InputEvent::Move && m_dragging) {
    wipe = wipeFromMouse(float(e.x), left, width);
    return true;
  }
  return false;
}

}  // namespace lightlab
