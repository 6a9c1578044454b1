#pragma once
// Private to render/reference_surfaces*: the surfaces' dimensions and the functions both the meshes
// (reference_surfaces.cpp) and the ray tests (reference_surfaces_hit.cpp) evaluate.
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

namespace lightlab::surface_detail {

inline constexpr double kPi = glm::pi<double>();
inline constexpr double kTorusR = 1.0, kTorusTube = 0.4;
inline const glm::dvec3 kEllipsoidAxes{1.2, 0.8, 0.6};
inline constexpr double kCylinderRadius = 0.6, kCylinderHalfHeight = 0.8;
// The cylinder's axis is tilted 60 degrees towards the default camera so a cap and the side both show.
inline constexpr double kCylinderTilt = -kPi / 3.0;

inline double heightF(double x, double y) {
  return 0.25 * std::sin(3.0 * x) * std::cos(2.0 * y) + 0.2 * std::exp(-3.0 * (x * x + y * y));
}
inline glm::dvec3 heightNormal(double x, double y) {
  const double g = 0.2 * std::exp(-3.0 * (x * x + y * y));
  const double fx = 0.75 * std::cos(3.0 * x) * std::cos(2.0 * y) - 6.0 * x * g;
  const double fy = -0.5 * std::sin(3.0 * x) * std::sin(2.0 * y) - 6.0 * y * g;
  return glm::normalize(glm::dvec3(-fx, -fy, 1.0));
}

// The cylinder's frame: local z is its axis.
inline glm::dmat3 cylinderFrame() {
  const double c = std::cos(kCylinderTilt), s = std::sin(kCylinderTilt);
  return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c));
}

}  // namespace lightlab::surface_detail
