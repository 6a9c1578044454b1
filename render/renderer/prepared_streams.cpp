#include "prepared_streams.hpp"

#include "normal_use.hpp"

namespace lightlab {

PreparedStreams prepareStreams(const Scene& scene, const Settings& settings) {
  PreparedStreams prepared;
  prepared.normals = settings.normals;
  if (detail::readsNoNormals(settings) || detail::derivativeFaces(settings)) return prepared;
  prepared.meshes.reserve(scene.meshes.size());
  for (const Mesh& mesh : scene.meshes)
    prepared.meshes.push_back(buildShadedMesh(mesh, detail::effectiveNormalSettings(mesh, settings.normals)));
  return prepared;
}

}  // namespace lightlab
