#include "settings_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace lightlab {
namespace {

constexpr double kMaxIntensity = 10.0;       // far past white; larger values are typos, not looks
constexpr double kMaxBudget = 2147483647.0;  // the budget's fields are ints

// Enum tables: the one place for the names used in JSON and on the command line, and for the labels the
// editor shows (enum_names.hpp).
constexpr EnumName<NormalMode> kNormalModes[] = {{NormalMode::File, "file", "file"},
                                                 {NormalMode::Face, "face", "face (flat)"},
                                                 {NormalMode::Vertex, "vertex", "vertex (smooth)"}};
constexpr EnumName<Weighting> kWeightings[] = {{Weighting::Uniform, "uniform", "uniform (seed)"},
                                               {Weighting::Area, "area", "area"},
                                               {Weighting::Angle, "angle", "angle"},
                                               {Weighting::Max, "max", "Max (1999)"}};
constexpr EnumName<Shading> kShadings[] = {{Shading::Fragment, "fragment", "per fragment"},
                                           {Shading::Vertex, "vertex", "per vertex"}};
constexpr EnumName<NormalMatrixMode> kNormalMatrixModes[] = {
    {NormalMatrixMode::InverseTranspose, "inverse-transpose", "inverse transpose"},
    {NormalMatrixMode::World, "world", "world matrix (seed)"}};
// The labels' digits are the keys that choose the view.
constexpr EnumName<ViewMode> kViewModes[] = {{ViewMode::Combined, "combined", "1 combined"},
                                             {ViewMode::Ambient, "ambient", "2 ambient term"},
                                             {ViewMode::Diffuse, "diffuse", "3 diffuse term"},
                                             {ViewMode::Cosine, "cosine", "4 max(0, N.L)"},
                                             {ViewMode::Normals, "normals", "5 normals as colours"},
                                             {ViewMode::Bands, "bands", "N.L in bands of 0.1"}};

// A member of one of Settings' groups, or of Settings itself.
template <typename G, typename T>
FieldRef<T> at(G Settings::*group, T G::*member) {
  return [group, member](Settings& s) -> T& { return (s.*group).*member; };
}
template <typename T>
FieldRef<T> at(T Settings::*member) {
  return [member](Settings& s) -> T& { return s.*member; };
}

template <typename E>
EnumRef named(FieldRef<E> ref) {
  EnumRef e;
  for (const EnumName<E>& row : enumNames(E{})) e.names.emplace_back(row.name);
  // Reading through a non-const reference only: the accessor has one signature for both uses.
  e.name = [ref](const Settings& s) { return enumName(ref(const_cast<Settings&>(s))); };
  e.set = [ref](Settings& s, const std::string& name) { return enumFromName(name, ref(s)); };
  return e;
}

void manualCamera(Settings& s) {
  s.camera.automatic = false;
}

// The rows, in the JSON's order. Width and height have no option of their own: --size sets both.
// Long function: it is the table itself, one row per setting.
std::vector<SettingField> makeSchema() {
  using S = Settings;
  using L = DirectionalLight;
  using C = CameraSettings;
  using O = OutputSettings;
  using F = SettingField;
  return {
      F("light.color", at(&S::light, &L::color))
          .checked(Check::Colour)
          .control("Colour")
          .cli("--light-color", "light colour, 0..1", "R,G,B"),
      F("light.ambientIntensity", at(&S::light, &L::ambientIntensity))
          .between(0.0, kMaxIntensity)
          .cli("--ambient", "ambient intensity")
          .slider("Ambient", 0.0, 1.0, "%.3f")  // past 1 the ambient alone saturates a white surface
          .keyStep(0.05),
      F("light.direction", at(&S::light, &L::direction))
          .checked(Check::Direction)
          .cli("--light-dir", "the way the light travels, world space", "X,Y,Z")
          .shownDefault("1,0,0: left to right"),
      F("light.diffuseIntensity", at(&S::light, &L::diffuseIntensity))
          .between(0.0, kMaxIntensity)
          .cli("--diffuse", "diffuse intensity")
          .slider("Diffuse", 0.0, 2.0, "%.3f")
          .keyStep(0.05),
      F("normals.mode", named(at(&S::normals, &NormalSettings::mode)))
          .cli("--normals", "file | face | vertex")
          .shownDefault("file, or vertex when the model has no normals")
          .control("Normals"),
      F("normals.weighting", named(at(&S::normals, &NormalSettings::weighting)))
          .cli("--weighting", "vertex normal weights: uniform (the seed's) | area | angle | max")
          .control("Weighting"),
      F("normals.weld", at(&S::normals, &NormalSettings::weld))
          .cli("--weld", "merge vertices at the same position before smoothing")
          .control("Weld"),
      F("normals.creaseDeg", at(&S::normals, &NormalSettings::creaseDeg))
          .between(0.0, 180.0)
          .cli("--crease", "keep edges sharper than this many degrees sharp")
          .shownDefault("180: off")
          .slider("Crease", 0.0, 180.0, "%.0f deg"),
      F("shading", named(at(&S::shading)))
          .cli("--shading", "fragment (per pixel, the seed's) | vertex (Gouraud)")
          .control("Shading"),
      F("normalMatrix", named(at(&S::normalMatrix)))
          .cli("--normal-matrix", "inverse-transpose (right under any scale) | world (the seed's shortcut)")
          .control("Normal matrix"),
      F("view", named(at(&S::view)))
          .cli("--view", "combined | ambient | diffuse | cosine | normals | bands (N.L in steps of 0.1)")
          .control("View"),
      F("wireframe", at(&S::wireframe))
          .omittedWhenDefault()  // older files and shots keep their text byte for byte
          .cli("--wireframe", "draw the triangles' edges over the picture")
          .control("Wireframe overlay"),
      // No option: --show-normals turns the arrows on.
      F("arrows.show", at(&S::arrows, &ArrowSettings::show)).control("Normal arrows"),
      F("arrows.length", at(&S::arrows, &ArrowSettings::length))
          .between(0.0, 100.0)
          .cli("--show-normals",
               "draw normal arrows this long, as a fraction of the scene's bounding radius (0: 1.5 mean edge "
               "lengths between the drawn arrows)")
          .shownDefault("")
          .alsoSets([](Settings& s) { s.arrows.show = true; })
          .slider("Length", 0.005, 1.0, "%.3f", true),  // 0 (automatic) has a checkbox of its own
      // Omitted at their defaults, so setups and PNG chunks written before these rows read back unchanged.
      F("arrows.maxArrows", at(&S::arrows, &ArrowSettings::maxArrows))
          .between(0.0, 100000000.0)
          .cli("--normals-max", "at most this many normal arrows, every k-th vertex or face (0: all)")
          .omittedWhenDefault()
          .slider("Max arrows", 0.0, 20000.0, "%d", true),
      F("arrows.widthPx", at(&S::arrows, &ArrowSettings::widthPx))
          .between(1.0, 32.0)
          .cli("--normals-width", "normal arrow width in pixels")
          .omittedWhenDefault()
          .slider("Arrow width", 1.0, 8.0, "%.1f px"),
      F("arrows.heads", at(&S::arrows, &ArrowSettings::heads))
          .cli("--normals-no-heads", "normal arrows without heads (with width 1: plain lines)")
          .alsoSets([](Settings& s) { s.arrows.heads = false; })
          .omittedWhenDefault()
          .control("Arrow heads"),
      F("arrows.color", at(&S::arrows, &ArrowSettings::color))
          .checked(Check::Colour)
          .cli("--normals-color", "normal arrow colour", "R,G,B")
          .control("Arrow colour"),
      // No option: giving an eye, target or up turns it off.
      F("camera.automatic", at(&S::camera, &C::automatic)),
      F("camera.eye", at(&S::camera, &C::eye))
          .checked(Check::Finite)
          .cli("--camera-eye", "camera position", "X,Y,Z")
          .shownDefault("frames the scene")
          .alsoSets(manualCamera),
      F("camera.target", at(&S::camera, &C::target))
          .checked(Check::Finite)
          .cli("--camera-target", "point looked at", "X,Y,Z")
          .shownDefault("scene centre")
          .alsoSets(manualCamera),
      F("camera.up", at(&S::camera, &C::up))
          .checked(Check::Finite)
          .cli("--camera-up", "camera up", "X,Y,Z")
          .alsoSets(manualCamera),
      F("camera.fovDeg", at(&S::camera, &C::fovDeg))
          .open(1.0, 179.0, "degrees")
          .cli("--fov", "vertical field of view"),
      F("output.width", at(&S::output, &O::width)).side(kMaxOutputSide),
      F("output.height", at(&S::output, &O::height)).side(kMaxOutputSide),
      F("output.msaa", at(&S::output, &O::msaa))
          .oneOf({0, 1, 2, 4, 8, 16})
          .cli("--msaa", "multisample count: 0 (off), 2, 4, 8 or 16")
          .listed("MSAA", {0, 2, 4, 8}),  // 16 (slow, and llvmpipe runs 4) only from a settings file
      F("output.background", at(&S::output, &O::background))
          .checked(Check::ColourAlpha)
          .cli("--background", "background colour, 0..1 (alpha 0 = transparent)", "R,G,B[,A]")
          .control("Background"),
      F("output.srgb", at(&S::output, &O::srgb)).cli("--srgb", "decode sRGB textures and encode the output"),
      F("output.pngCompression", at(&S::output, &O::pngCompression))
          .between(0, 9)
          .cli("--png-level", "PNG compression level (1: fast, 9: smallest)"),
      // The load budget does not change a picture: left out of the JSON (and every PNG's settings
      // chunk) unless raised or lowered.
      F("load.textureMB", at(&S::load, &LoadBudget::textureMB))
          .between(1, kMaxBudget)
          .cli("--max-texture-mb", "the most decoded texture memory a model may take, in MiB")
          .omittedWhenDefault(),
      F("load.vertices", at(&S::load, &LoadBudget::vertices))
          .between(1, kMaxBudget)
          .cli("--max-vertices", "the most vertices a model's meshes may have, morphed copies included")
          .omittedWhenDefault(),
      F("load.triangles", at(&S::load, &LoadBudget::triangles))
          .between(1, kMaxBudget)
          .cli("--max-triangles", "the most triangles a model's meshes may have, morphed copies included")
          .omittedWhenDefault(),
      F("load.drawnTriangles", at(&S::load, &LoadBudget::drawnTriangles))
          .between(1, kMaxBudget)
          .cli("--max-drawn-triangles", "the most triangles a model may draw a frame, every instance counted")
          .omittedWhenDefault(),
  };
}

template <int N>
std::string vecText(const glm::vec<N, float>& v) {
  std::string s;
  for (int i = 0; i < N; ++i) s += (i ? "," : "") + shortestText(v[i]);
  return s;
}

}  // namespace

const std::vector<SettingField>& settingsSchema() {
  static const std::vector<SettingField> schema = makeSchema();
  return schema;
}

const SettingField& settingField(const std::string& path) {
  for (const SettingField& f : settingsSchema())
    if (f.path == path) return f;
  throw std::logic_error("no setting " + path);
}

double clampToRow(const SettingField& field, double v) {
  if (field.check == Check::Between) return std::clamp(v, field.min, field.max);
  if (field.check == Check::Open)
    return std::clamp(v, std::nextafter(field.min, field.max), std::nextafter(field.max, field.min));
  return v;
}

std::string shortestText(float v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string fieldText(const SettingField& field, const Settings& settings) {
  Settings& s = const_cast<Settings&>(settings);  // read only; see named()
  struct Visitor {
    Settings& s;
    std::string operator()(const FieldRef<bool>& r) const { return r(s) ? "true" : "false"; }
    std::string operator()(const FieldRef<int>& r) const { return std::to_string(r(s)); }
    std::string operator()(const FieldRef<float>& r) const { return shortestText(r(s)); }
    std::string operator()(const FieldRef<glm::vec3>& r) const { return vecText(r(s)); }
    std::string operator()(const FieldRef<glm::vec4>& r) const { return vecText(r(s)); }
    std::string operator()(const EnumRef& e) const { return e.name(s); }
  };
  return std::visit(Visitor{s}, field.value);
}

void copyField(const SettingField& field, const Settings& from, Settings& to) {
  Settings& src = const_cast<Settings&>(from);  // read only; see named()
  std::visit(
      [&](const auto& ref) {
        using R = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<R, EnumRef>)
          ref.set(to, ref.name(src));
        else
          ref(to) = ref(src);
      },
      field.value);
}

EnumTable<NormalMode> enumNames(NormalMode) {
  return enumTable(kNormalModes);
}
EnumTable<Weighting> enumNames(Weighting) {
  return enumTable(kWeightings);
}
EnumTable<Shading> enumNames(Shading) {
  return enumTable(kShadings);
}
EnumTable<NormalMatrixMode> enumNames(NormalMatrixMode) {
  return enumTable(kNormalMatrixModes);
}
EnumTable<ViewMode> enumNames(ViewMode) {
  return enumTable(kViewModes);
}

const char* toString(NormalMode v) {
  return enumName(v);
}
const char* toString(Weighting v) {
  return enumName(v);
}
const char* toString(Shading v) {
  return enumName(v);
}
const char* toString(NormalMatrixMode v) {
  return enumName(v);
}
const char* toString(ViewMode v) {
  return enumName(v);
}
bool fromString(const std::string& name, NormalMode& out) {
  return enumFromName(name, out);
}
bool fromString(const std::string& name, Weighting& out) {
  return enumFromName(name, out);
}
bool fromString(const std::string& name, Shading& out) {
  return enumFromName(name, out);
}
bool fromString(const std::string& name, NormalMatrixMode& out) {
  return enumFromName(name, out);
}
bool fromString(const std::string& name, ViewMode& out) {
  return enumFromName(name, out);
}

}  // namespace lightlab
