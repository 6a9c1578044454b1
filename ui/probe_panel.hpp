#pragma once
// The pixel probe's window and marks (ImGui, no GL): the probed pixel's N, L, signed cosine and colour
// split with the cosine-law drawing, the pinned probes' list, and their numbered marks on the viewport.
#include <glm/glm.hpp>
#include <vector>

#include "probe_pins.hpp"
#include "settings.hpp"

struct ImDrawList;

namespace lightlab {

/// What the user asked of the pins in the probe window this frame.
struct ProbeWindowAction {
  int removePin = 0;  ///< the number of a pin to remove, 0 for none
  bool clearPins = false;
};

/// The probe window at a fixed size (so it does not jump as the mouse moves), placed at `pos` the
/// first time. Draws nothing while `*open` is false.
ProbeWindowAction probeWindow(bool* open, const ProbeSample& sample, const Settings& settings,
                              const ProbePins& pins, glm::vec2 pos);

/// The probe window's contents: N, L, angle, signed cos θ, the light's colour and the colour split,
/// the formula with this pixel's numbers, the cosine-law drawing, then the pins.
ProbeWindowAction probeContents(const ProbeSample& sample, const Settings& settings, const ProbePins& pins);

/// A small drawing of the cosine law: the surface, N, the light at `angleDeg`, cos θ (signed).
void cosineLawDrawing(float angleDeg, float signedCos, float width);

/// Each mark as a numbered ring with its cosine beside it, `offset` added to the pixels.
void drawPinMarks(ImDrawList* list, const std::vector<PinMark>& marks, glm::vec2 offset);

}  // namespace lightlab
