#include "probe_pins.hpp"

#include <algorithm>
#include <cstdio>

namespace lightlab {

int ProbePins::add(const SurfaceHit& hit, const ProbeSample& sample) {
  if (!hit.hit || full()) return 0;
  int number = 1;  // the lowest free one: numbers on screen never change under the user
  for (const ProbePin& p : m_pins) {
    if (p.number != number) break;
    ++number;
  }
  const auto at =
      std::find_if(m_pins.begin(), m_pins.end(), [&](const ProbePin& p) { return p.number > number; });
  m_pins.insert(at, ProbePin{number, hit, sample});
  return number;
}

bool ProbePins::remove(int number) {
  const auto at =
      std::find_if(m_pins.begin(), m_pins.end(), [&](const ProbePin& p) { return p.number == number; });
  if (at == m_pins.end()) return false;
  m_pins.erase(at);
  return true;
}

void ProbePins::update(const std::function<ProbeSample(const SurfaceHit&)>& probe) {
  for (ProbePin& p : m_pins) p.sample = probe(p.hit);
}

std::vector<PinMark> pinMarks(const ProbePins& pins, const glm::mat4& view, const glm::mat4& proj,
                              glm::vec2 size) {
  std::vector<PinMark> marks;
  for (const ProbePin& p : pins.pins()) {
    PinMark m;
    if (!projectToPixel(view, proj, p.hit.position, size, m.pixel)) continue;
    m.number = p.number;
    char text[48];
    std::snprintf(text, sizeof text, "%d  cos %.3f", p.number,
                  (p.sample.signedCos < 0.0f ? p.sample.signedCos : p.sample.cosTheta) + 0.0f);
    m.label = text;
    marks.push_back(m);
  }
  return marks;
}

std::string pinLegend(const ProbePin& p) {
  char text[96];
  if (!p.sample.valid) {
    std::snprintf(text, sizeof text, "%d  (not on the surface any more)", p.number);
  } else if (p.sample.signedCos < 0.0f) {
    std::snprintf(text, sizeof text, "%d  cos = %.3f, clamped to 0  (%.1f deg)", p.number, p.sample.signedCos,
                  p.sample.angleDeg);
  } else {
    std::snprintf(text, sizeof text, "%d  cos = %.3f  (%.1f deg)", p.number, p.sample.cosTheta + 0.0f,
                  p.sample.angleDeg);
  }
  return text;
}

}  // namespace lightlab
