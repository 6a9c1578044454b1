#pragma once
// Vertex streams built ahead of the draw that uploads them, off the GL thread: a loader's worker builds
// them while the GL thread makes its context, targets and shaders, and the first draw only uploads.
#include <vector>

#include "normals.hpp"
#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

struct PreparedStreams {
  NormalSettings normals;          ///< the settings they were built for
  std::vector<ShadedMesh> meshes;  ///< one per scene mesh, or none
};

/// The streams a first draw of `scene` with `settings` would build: none when that draw reads no
/// normal stream (the views without normals, flat shading from derivatives), which uploads positions.
PreparedStreams prepareStreams(const Scene& scene, const Settings& settings);

}  // namespace lightlab
