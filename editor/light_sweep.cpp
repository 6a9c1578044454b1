#include "light_sweep.hpp"

#include <algorithm>
#include <cmath>

namespace lightlab {

void SweepPlayer::play(float azimuthDeg) {
  const float lo = std::min(fromDeg, toDeg), hi = std::max(fromDeg, toDeg);
  m_azimuth = std::clamp(azimuthDeg, lo, hi);
  m_heading = m_azimuth == toDeg ? -1.0f : 1.0f;
  m_playing = true;
}

float SweepPlayer::advance(double seconds) {
  if (!m_playing || !(seconds > 0.0) || fromDeg == toDeg) return m_azimuth;
  // In arc units: 0 at FROM, `span` at TO, so a descending arc plays the same way.
  const double span = std::fabs(double(toDeg) - double(fromDeg));
  const double sign = toDeg > fromDeg ? 1.0 : -1.0;
  double t = (double(m_azimuth) - double(fromDeg)) * sign;
  // Frames of a second or more (a stalled window) still move at most a lap.
  double step = std::min(double(std::max(speedDegPerSec, 0.0f)) * seconds, 2.0 * span);
  while (step > 0.0) {
    const double room = m_heading > 0.0f ? span - t : t;
    if (step < room) {
      t += m_heading * step;
      step = 0.0;
    } else {
      t = m_heading > 0.0f ? span : 0.0;
      step -= room;
      m_heading = -m_heading;
    }
  }
  m_azimuth = float(double(fromDeg) + sign * t);
  return m_azimuth;
}

}  // namespace lightlab
