#pragma once
// The annotated screenshot: the pinned probes' marks and a legend drawn into the saved picture on the
// CPU, with the UI's own font (ImGui's atlas as it is kept in memory; no GL), as the viewport shows them.
#include <cstdint>
#include <string>
#include <vector>

#include "probe_pins.hpp"

namespace lightlab {

/// Draws each mark (a numbered ring, its cosine beside it) and the `legend` lines in a box at the
/// top left into `rgba` (`width` x `height`, rows top first), scaled by `scale` (whole pixels).
void annotateImage(std::vector<std::uint8_t>& rgba, int width, int height, const std::vector<PinMark>& marks,
                   const std::vector<std::string>& legend, int scale);

/// The legend of an annotated screenshot: a title line, then pinLegend of each pin.
std::vector<std::string> pinLegendLines(const ProbePins& pins);

}  // namespace lightlab
