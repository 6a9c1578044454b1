#include "normal_use.hpp"

namespace lightlab::detail {

NormalSettings effectiveNormalSettings(const Mesh& mesh, NormalSettings s) {
  if (s.mode == NormalMode::File && !mesh.hasNormals()) s.mode = NormalMode::Vertex;
  if (s.mode == NormalMode::File || s.mode == NormalMode::Face) {
    s.weighting = Weighting::Uniform;
    s.weld = false;
    s.creaseDeg = 180.0f;
  }
  return s;
}

bool readsNoNormals(const Settings& settings) {
  if (settings.view == ViewMode::Ambient) return true;
  if (settings.view != ViewMode::Combined && settings.view != ViewMode::Diffuse) return false;
  return settings.light.diffuseIntensity == 0.0f || settings.light.color == glm::vec3(0.0f);
}

}  // namespace lightlab::detail
