#pragma once
// Which normals a draw uses, decided from the settings alone (no GL): shared by the renderer and by
// prepareStreams, which builds a draw's streams on another thread.
#include "scene.hpp"
#include "settings.hpp"

namespace lightlab::detail {

/// The normal settings that actually decide a mesh's streams: File mode ignores weighting, weld and
/// crease (so changing them there recomputes nothing), and a mesh without normals smooths instead.
NormalSettings effectiveNormalSettings(const Mesh& mesh, NormalSettings s);

/// Views that read no normal: the ambient view, and combined or diffuse with no diffuse light.
bool readsNoNormals(const Settings& settings);

/// Flat shading from the screen-space derivatives of the position (no face streams needed).
inline bool derivativeFaces(const Settings& settings) {
  return settings.normals.mode == NormalMode::Face && settings.shading == Shading::Fragment;
}

}  // namespace lightlab::detail
