#include "default_light.hpp"

#include <cmath>

#include "quote.hpp"

namespace lightlab {

glm::vec3 keyLightDirection() {
  const double az = double(kKeyAzimuthDeg) * M_PI / 180.0, el = double(kKeyElevationDeg) * M_PI / 180.0;
  // Where the light comes from; it travels the other way.
  const glm::dvec3 from(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  return glm::vec3(-from);
}

InitialLight initialLight(const Scene& scene, const DirectionalLight& base) {
  InitialLight out{base, ""};
  const std::string pyramid = "builtin:pyramid";  // also builtin:pyramid:0, the same model
  const std::string& src = scene.source;
  if (src.compare(0, pyramid.size(), pyramid) == 0 &&
      (src.size() == pyramid.size() || src[pyramid.size()] == ':'))
    return out;  // the seed's demo, left to right
  if (scene.fileLight) {
    const FileLight& f = *scene.fileLight;
    out.light.direction = f.light.direction;
    out.light.color = f.light.color;
    out.light.diffuseIntensity = f.light.diffuseIntensity;
    if (f.exact) out.light.ambientIntensity = f.light.ambientIntensity;  // the standard has no ambient
    out.note = "light from the file: " + quote(f.name);
    return out;
  }
  out.light.direction = keyLightDirection();
  return out;
}

std::string applyInitialLight(const Scene& scene, DirectionalLight& light) {
  InitialLight chosen = initialLight(scene, light);
  light = chosen.light;
  return chosen.note;
}

}  // namespace lightlab
