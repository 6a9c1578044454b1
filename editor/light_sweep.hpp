#pragma once
// The editor's light sweep: the light's azimuth played along an arc (the seed's demo: from the left to
// the right) at a speed in degrees a second, back and forth, with play and pause. Pure: no ImGui, no GL.
namespace lightlab {

class SweepPlayer {
 public:
  float fromDeg = -90.0f, toDeg = 90.0f;
  float speedDegPerSec = 45.0f;
  int exportFrames = 13;  ///< frames of an exported sweep (FROM:TO:N)

  bool playing() const { return m_playing; }
  /// Starts from `azimuthDeg` (the light's now, clamped onto the arc), heading towards TO unless at TO.
  void play(float azimuthDeg);
  void pause() { m_playing = false; }
  /// Advances by `seconds` and returns the azimuth to show; at an end it turns back (a ping-pong, so
  /// the light never jumps).
  float advance(double seconds);
  float azimuthDeg() const { return m_azimuth; }

 private:
  bool m_playing = false;
  float m_azimuth = -90.0f;
  float m_heading = 1.0f;  ///< +1 towards TO, -1 towards FROM
};

}  // namespace lightlab
