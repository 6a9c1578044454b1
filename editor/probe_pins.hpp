#pragma once
// Pinned probes: up to eight surface points kept while the mouse moves on, each with a number that
// stays its own, re-evaluated when the light or the settings change. Pure bookkeeping (no ImGui).
#include <functional>
#include <string>
#include <vector>

#include "probe.hpp"

namespace lightlab {

/// One pinned probe: where it is on the surface and what the lighting gives there now.
struct ProbePin {
  int number = 0;  ///< 1..kMaxPins, kept until the pin is removed
  SurfaceHit hit;
  ProbeSample sample;
};

/// The pinned probes, in number order.
class ProbePins {
 public:
  static constexpr int kMaxPins = 8;

  /// Pins `hit` under the lowest free number and returns it; 0 when all eight are taken or nothing was hit.
  int add(const SurfaceHit& hit, const ProbeSample& sample);
  /// Removes the pin numbered `number`; the others keep theirs. False if there is none.
  bool remove(int number);
  void clear() { m_pins.clear(); }
  const std::vector<ProbePin>& pins() const { return m_pins; }
  bool full() const { return int(m_pins.size()) >= kMaxPins; }
  /// Evaluates every pin again (the light moved, the normals changed).
  void update(const std::function<ProbeSample(const SurfaceHit&)>& probe);

 private:
  std::vector<ProbePin> m_pins;
};

/// A pin's mark where the image shows it: its number and cosine at a pixel (top-left origin).
struct PinMark {
  int number = 0;
  glm::vec2 pixel{0.0f};
  std::string label;  ///< "1  cos 0.532"
};

/// The marks of the pins in front of the camera, for an image of `size` pixels.
std::vector<PinMark> pinMarks(const ProbePins& pins, const glm::mat4& view, const glm::mat4& proj,
                              glm::vec2 size);
/// The legend's line for a pin: "1  cos = 0.532  (57.9 deg)", the signed cosine where it faces away.
std::string pinLegend(const ProbePin& pin);

}  // namespace lightlab
