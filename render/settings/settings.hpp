#pragma once
// Settings: everything that decides a picture, as plain structs with defaults and a defaulted
// (memberwise) operator==, and their JSON form (the --settings file, the PNG metadata, the editor's
// saved setups).
#include <glm/glm.hpp>
#include <string>

#include "enum_names.hpp"
#include "load_budget.hpp"
#include "normal_settings.hpp"
#include "samples.hpp"

namespace lightlab {

/// The seed's light: `direction` is the way the light travels, in world space.
struct DirectionalLight {
  glm::vec3 color{1.0f};
  float ambientIntensity = 0.1f;          // the seed uses 0; a little ambient lets the dark side read
  glm::vec3 direction{1.0f, 0.0f, 0.0f};  // the seed's demo: left to right
  float diffuseIntensity = 0.8f;
  bool operator==(const DirectionalLight&) const = default;
};

enum class Shading { Fragment, Vertex };
enum class NormalMatrixMode { InverseTranspose, World };
/// What the fragment colour shows: the seed's sum, one of its terms, the cosine, the normal, or the
/// cosine in bands of 0.1 with the terminator drawn (band_colors.hpp).
enum class ViewMode { Combined, Ambient, Diffuse, Cosine, Normals, Bands };

/// The normal arrows: how long, how many, how wide.
struct ArrowSettings {
  bool show = false;
  /// A fraction of the scene's bounding radius; 0 = automatic: kArrowEdgeLengths (1.5) mean edge lengths
  /// between the drawn arrows' feet (the mesh's mean edge x sqrt of the thinning), at most a quarter of
  /// the bounding radius.
  float length = 0.0f;
  int maxArrows = 1000;  ///< density limit: every k-th vertex or face so at most this many; 0 = all
  float widthPx = 2.0f;  ///< the shaft's width in pixels; 1 without heads is the plain 1-pixel line
  bool heads = true;
  glm::vec3 color{1.0f, 0.85f, 0.1f};
  bool operator==(const ArrowSettings&) const = default;
};

/// A look-at camera; `automatic` frames the scene's bounding sphere from +Z instead.
struct CameraSettings {
  bool automatic = true;
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovDeg = 45.0f;  ///< vertical
  bool operator==(const CameraSettings&) const = default;
};

struct OutputSettings {
  int width = 1280;
  int height = 720;
  int msaa = 0;  ///< samples; 0 or 1 = off (the seed has none; 4x costs ~15 ms a 720p frame on llvmpipe)
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};  ///< alpha 0 = transparent
  bool srgb = false;       ///< decode sRGB textures and encode the output (the seed has no gamma)
  int pngCompression = 1;  ///< zlib level 0-9: 1 is fast and only a little larger
  bool operator==(const OutputSettings&) const = default;
};

/// The output's sample count: 0 when it does not multisample (msaa 0 or 1), otherwise msaa, at most
/// `maxSamples` (samples.hpp).
inline int outputSamples(const OutputSettings& output, int maxSamples = 1 << 30) {
  return effectiveSamples(output.msaa, maxSamples);
}
/// Whether the output multisamples (msaa 2 or more).
inline bool multisampled(const OutputSettings& output) {
  return outputSamples(output) != 0;
}

/// Everything that decides a picture. The app owns it, the UI edits it, the renderer reads it.
struct Settings {
  DirectionalLight light;
  NormalSettings normals;
  Shading shading = Shading::Fragment;
  NormalMatrixMode normalMatrix = NormalMatrixMode::InverseTranspose;
  ViewMode view = ViewMode::Combined;
  ArrowSettings arrows;
  bool wireframe = false;  ///< the triangles' edges drawn over the picture
  CameraSettings camera;
  OutputSettings output;
  LoadBudget load;  ///< not part of the picture: written to JSON only where it differs from the default
  bool operator==(const Settings&) const = default;
};

/// The largest output side the settings accept: llvmpipe's GL_MAX_RENDERBUFFER_SIZE, beyond which no
/// picture rendered before tiling; about a minute of rendering and a 1 GiB PNG body. lightlab-render
/// renders large outputs in tiles (tiled_output.hpp), so its memory stays bounded at any size.
constexpr int kMaxOutputSide = 16384;

/// The settings as pretty-printed JSON; every field is written (settings_schema.hpp lists them).
std::string settingsToJson(const Settings& settings);

/// Reads settings JSON over `base` (missing fields keep base's values). Throws Error naming `source`
/// on malformed JSON, unknown enum names, wrong types or out-of-range values.
Settings settingsFromJson(const std::string& json, const std::string& source, const Settings& base = {});

/// Reads a settings file: a .json file, or a PNG written by LightLab (its settings tEXt chunk).
Settings loadSettingsFile(const std::string& path, const Settings& base = {});

/// Throws Error(source, ...) if the light direction is zero or non-finite, or a value is out of range.
void validateSettings(const Settings& settings, const std::string& source);

/// The settings' enum tables (enum_names.hpp), defined with the schema (settings_schema.cpp): names as
/// in JSON and on the command line, labels as the editor shows them.
EnumTable<NormalMode> enumNames(NormalMode);
EnumTable<Weighting> enumNames(Weighting);
EnumTable<Shading> enumNames(Shading);
EnumTable<NormalMatrixMode> enumNames(NormalMatrixMode);
EnumTable<ViewMode> enumNames(ViewMode);

/// Enum names as used in JSON and on the command line ("fragment", "inverse-transpose", ...): the
/// tables' names.
const char* toString(NormalMode v);
const char* toString(Weighting v);
const char* toString(Shading v);
const char* toString(NormalMatrixMode v);
const char* toString(ViewMode v);
/// Parses an enum name; returns false if `name` is not one of them.
bool fromString(const std::string& name, NormalMode& out);
bool fromString(const std::string& name, Weighting& out);
bool fromString(const std::string& name, Shading& out);
bool fromString(const std::string& name, NormalMatrixMode& out);
bool fromString(const std::string& name, ViewMode& out);

}  // namespace lightlab
